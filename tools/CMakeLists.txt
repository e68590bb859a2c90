# lucid-render and the library it is made of (the tests call the library).
add_library(lucid_render_lib STATIC
  lucid_render/text_render_job.cpp
  lucid_render/command_line.cpp
  lucid_render/scene_file.cpp)
target_link_libraries(lucid_render_lib PUBLIC lucid::lucid)
target_include_directories(lucid_render_lib SYSTEM PRIVATE ${LUCID_NLOHMANN_JSON_INCLUDE_DIR})

add_executable(lucid-render lucid_render/main.cpp)
target_link_libraries(lucid-render PRIVATE lucid_render_lib)

# flatness-report: the error table of issue #3 (curve flatness) against the
# exact reference, which is defined in tests/ (resolved at generate time).
if(LUCID_BUILD_TESTS)
  add_executable(flatness-report flatness_report/main.cpp)
  target_link_libraries(flatness-report PRIVATE lucid::lucid lucid_exact_reference)
  target_compile_definitions(flatness-report PRIVATE
    LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}" LUCID_LIBERATION_DIR="${LUCID_LIBERATION_DIR}")
endif()

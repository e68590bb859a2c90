# lucid-render and the library it is made of (the tests call the library).
# Programs and tests here include their own files from the source root
# ("tools/...", "tests/...") and Lucid's private headers.
include_directories(${PROJECT_SOURCE_DIR})
add_library(lucid_render_lib STATIC
  lucid_render/text_render_job.cpp
  lucid_render/command_line.cpp
  lucid_render/scene_parser.cpp
  lucid_render/scene_file.cpp)
target_link_libraries(lucid_render_lib PUBLIC Lucid::lucid)
target_include_directories(lucid_render_lib SYSTEM PRIVATE ${LUCID_NLOHMANN_JSON_INCLUDE_DIR})

add_executable(lucid-render lucid_render/main.cpp)
target_link_libraries(lucid-render PRIVATE lucid_render_lib)

add_subdirectory(make_harbour)

# lucid-report: docs/ACCURACY.md and docs/PERFORMANCE.md, measured and
# written in one run (tools/make_docs.sh). It measures against the exact
# reference, which is defined in tests/ (resolved at generate time).
if(LUCID_BUILD_TESTS)
  # The accuracy instrument, shared with tests/test_accuracy.cpp.
  add_library(lucid_line_error STATIC lucid_report/line_error.cpp)
  target_link_libraries(lucid_line_error PUBLIC Lucid::lucid lucid_exact_reference)

  # Sections register themselves statically, so every file is compiled into
  # the executable itself (a static library would drop unreferenced ones).
  file(GLOB LUCID_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lucid_report/*.cpp)
  list(REMOVE_ITEM LUCID_REPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lucid_report/line_error.cpp)
  add_executable(lucid-report ${LUCID_REPORT_SOURCES})
  target_link_libraries(lucid-report PRIVATE lucid_line_error)
  target_include_directories(lucid-report SYSTEM PRIVATE ${LUCID_NLOHMANN_JSON_INCLUDE_DIR})
  target_compile_definitions(lucid-report PRIVATE
    LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}" LUCID_LIBERATION_DIR="${LUCID_LIBERATION_DIR}"
    LUCID_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
endif()
lucid_apply_build_flags()

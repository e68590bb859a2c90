# A consumer that builds Lucid as a subproject (LUCID_SOURCE_DIR names it).
# Lucid must build only its libraries, and leave this project's flags alone.
cmake_minimum_required(VERSION 3.22)
project(LucidSubdirectoryConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(flags_before "${CMAKE_CXX_FLAGS}")
add_compile_options(-Werror=return-type)  # the parent's own
get_directory_property(options_before COMPILE_OPTIONS)

add_subdirectory(${LUCID_SOURCE_DIR} lucid)

get_directory_property(options_after COMPILE_OPTIONS)
if(NOT CMAKE_CXX_FLAGS STREQUAL flags_before OR NOT options_after STREQUAL options_before)
  message(FATAL_ERROR "Lucid changed the parent's flags: '${CMAKE_CXX_FLAGS}' / '${options_after}'")
endif()
foreach(t test_utf8 bench_ui lucid-inspector lucid-render hello-text)
  if(TARGET ${t})
    message(FATAL_ERROR "Lucid built '${t}' as a subproject")
  endif()
endforeach()

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE Lucid::lucid)

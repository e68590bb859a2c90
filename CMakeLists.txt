# Lucid: a retained-mode UI toolkit for OpenGL 4.5 with subpixel text.
#
# Top level: builds the libraries, tools, examples, tests and benchmarks.
# As a subproject (add_subdirectory, FetchContent): the libraries alone, with
# Lucid's warnings set on Lucid's targets only (cmake/LucidTargetFlags.cmake).
cmake_minimum_required(VERSION 3.22)
project(Lucid VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_EXTENSIONS OFF)  # directory-scoped: a parent project keeps its own
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
endif()

option(BUILD_SHARED_LIBS "Build Lucid's libraries as shared libraries" OFF)
option(LUCID_SANITIZE "Build Lucid's targets with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LUCID_BUILD_TESTS "Build the test suite (needs the tools)" ${PROJECT_IS_TOP_LEVEL})
option(LUCID_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(LUCID_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(LUCID_BUILD_TOOLS "Build lucid-render and lucid-report" ${PROJECT_IS_TOP_LEVEL})
option(LUCID_INSTALL "Generate Lucid's install rules" ${PROJECT_IS_TOP_LEVEL})
# The libFuzzer targets of tests/fuzz and only what they need (clang; the
# libraries instrumented with ASan + UBSan): bash tools/dev.sh fuzz.
option(LUCID_FUZZ "Build only the fuzz targets (clang, libFuzzer + ASan + UBSan)" OFF)
if(LUCID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LUCID_FUZZ needs clang for C and C++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (bash tools/dev.sh fuzz does)")
  endif()
  if(LUCID_SANITIZE)
    message(FATAL_ERROR "LUCID_FUZZ brings its own sanitizers: leave LUCID_SANITIZE off")
  endif()
  # The tools and examples are there for the targets to link (lucid_render_lib,
  # lucid_scene_host), built only as far as those need.
  set(LUCID_BUILD_TESTS OFF)
  set(LUCID_BUILD_BENCHMARKS OFF)
  set(LUCID_INSTALL OFF)
endif()
if(LUCID_BUILD_TESTS AND NOT LUCID_BUILD_TOOLS)
  message(FATAL_ERROR "LUCID_BUILD_TESTS needs LUCID_BUILD_TOOLS (the tests drive lucid-render)")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(LucidTargetFlags)
include(LucidDependencies)
include(EmbedShaders)

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/lucid/version.hpp @ONLY)

if(LUCID_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(text)
add_subdirectory(gfx)
add_subdirectory(ui)
add_subdirectory(widgets)

# The umbrella target applications link against (the GLFW adapter is apart,
# so that headless programs link no window system).
add_library(lucid INTERFACE)
add_library(Lucid::lucid ALIAS lucid)
target_link_libraries(lucid INTERFACE lucid_text lucid_gfx lucid_ui lucid_widgets)

if(LUCID_FUZZ)
  if(LUCID_BUILD_TOOLS)
    add_subdirectory(tools EXCLUDE_FROM_ALL)
  endif()
  if(LUCID_BUILD_EXAMPLES)
    add_subdirectory(examples EXCLUDE_FROM_ALL)
  endif()
  include_directories(${PROJECT_SOURCE_DIR})
  add_subdirectory(tests/fuzz)
else()
  if(LUCID_BUILD_TOOLS)
    add_subdirectory(tools)
  endif()
  if(LUCID_BUILD_EXAMPLES)
    add_subdirectory(examples)
  endif()
  if(LUCID_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()
if(LUCID_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(LUCID_INSTALL)
  include(LucidInstall)
endif()

# Lucid: a retained-mode UI toolkit for OpenGL 4.5 with subpixel text.
cmake_minimum_required(VERSION 3.22)
project(Lucid VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LUCID_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LUCID_BUILD_TESTS "Build the test suite" ON)
option(LUCID_BUILD_BENCHMARKS "Build the benchmarks" ON)

if(LUCID_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(LucidDependencies)
include(EmbedShaders)

if(LUCID_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(text)
add_subdirectory(gfx)
add_subdirectory(ui)
add_subdirectory(widgets)

# The umbrella target applications link against.
add_library(lucid INTERFACE)
add_library(lucid::lucid ALIAS lucid)
target_link_libraries(lucid INTERFACE lucid_text lucid_gfx lucid_ui lucid_widgets)

add_subdirectory(tools)
add_subdirectory(examples)

if(LUCID_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LUCID_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Lucid's warnings and sanitizer options (LUCID_SANITIZE; LUCID_FUZZ's too), set on Lucid's own targets only, so
# that a parent project which adds Lucid with add_subdirectory keeps its flags.
#
#   lucid_apply_build_flags()   applies them to every target the calling
#                               directory defined (call it last in the file).

function(lucid_target_build_flags target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY" OR type STREQUAL "UTILITY")
    return()
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers>)
  endif()
  if(LUCID_SANITIZE)
    target_compile_options(${target} PRIVATE
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(LUCID_FUZZ)
    # Coverage for libFuzzer without its main(); the fuzz targets link it
    # (tests/fuzz/CMakeLists.txt).
    target_compile_options(${target} PRIVATE
      -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

function(lucid_apply_build_flags)
  get_property(targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    lucid_target_build_flags(${t})
  endforeach()
endfunction()

# A toolkit library: public headers under include/, private ones beside the
# sources, C++20 for every consumer, hidden symbols except LUCID_API ones.
function(lucid_library target export_name)
  add_library(${target} ${ARGN})
  add_library(Lucid::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${export_name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    INSTALL_RPATH "$ORIGIN"  # a shared Lucid finds its own libraries
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY LUCID_LIBRARIES ${target})
endfunction()

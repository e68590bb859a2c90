# One test file mirrors one source file. Everything is headless: GL tests use
# the EGL surfaceless context on Mesa llvmpipe.
include(GoogleTest)

set(LUCID_TEST_DEFINITIONS
  LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}"
  LUCID_LIBERATION_DIR="${LUCID_LIBERATION_DIR}"
  LUCID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LUCID_RENDER_EXE="$<TARGET_FILE:lucid-render>")

function(lucid_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lucid_render_lib lucid::lucid GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${LUCID_TEST_DEFINITIONS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

lucid_test(test_utf8 test_utf8.cpp)
lucid_test(test_lcd_filter test_lcd_filter.cpp)
lucid_test(test_glyph_raster test_glyph_raster.cpp)
lucid_test(test_glyph_placement test_glyph_placement.cpp)
lucid_test(test_glyph_atlas test_glyph_atlas.cpp)
lucid_test(test_line_layout test_line_layout.cpp)
lucid_test(test_color test_color.cpp)
lucid_test(test_draw_list test_draw_list.cpp)
lucid_test(test_renderer test_renderer.cpp)
lucid_test(test_command_line test_command_line.cpp)
lucid_test(test_lucid_render_exe test_lucid_render_exe.cpp)
lucid_test(test_golden test_golden.cpp)
add_dependencies(test_lucid_render_exe lucid-render)

# Capability errors on a real Mesa context whose version or extensions are
# overridden through Mesa's own environment variables.
add_executable(test_gl_capabilities test_gl_capabilities.cpp)
target_link_libraries(test_gl_capabilities PRIVATE lucid::lucid GTest::gtest GTest::gtest_main)
add_test(NAME gl_capabilities.accepts_real_context COMMAND test_gl_capabilities --expect=ok)
add_test(NAME gl_capabilities.rejects_gl_3_3 COMMAND test_gl_capabilities --expect=version)
set_tests_properties(gl_capabilities.rejects_gl_3_3 PROPERTIES ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.3")
add_test(NAME gl_capabilities.rejects_missing_dual_source COMMAND test_gl_capabilities --expect=dual_source)
set_tests_properties(gl_capabilities.rejects_missing_dual_source PROPERTIES
  ENVIRONMENT "MESA_EXTENSION_OVERRIDE=-GL_ARB_blend_func_extended")

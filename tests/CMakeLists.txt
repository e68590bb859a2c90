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
  if(LUCID_SANITIZE)
    # One process per binary: under the sanitizers, starting a process per
    # test case (a GL context each) would dominate CI time.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

# The exact reference renderer (tests/reference): shares nothing with
# Lucid's text path but stb_truetype's table parsing.
add_library(lucid_exact_reference STATIC
  reference/exact_coverage.cpp reference/exact_outline.cpp reference/exact_text_reference.cpp)
target_include_directories(lucid_exact_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${LUCID_STB_INCLUDE_DIR})
target_link_libraries(lucid_exact_reference PUBLIC lucid_text)  # for the stb_truetype implementation

lucid_test(test_utf8 test_utf8.cpp)
lucid_test(test_lcd_filter test_lcd_filter.cpp)
lucid_test(test_glyph_raster test_glyph_raster.cpp)
lucid_test(test_glyph_placement test_glyph_placement.cpp)
lucid_test(test_atlas_allocator test_atlas_allocator.cpp)
lucid_test(test_glyph_atlas test_glyph_atlas.cpp)
lucid_test(test_glyph_cache test_glyph_cache.cpp support/allocation_counter.cpp)
lucid_test(test_line_layout test_line_layout.cpp)
lucid_test(test_color test_color.cpp)
lucid_test(test_draw_list test_draw_list.cpp)
lucid_test(test_renderer test_renderer.cpp)
lucid_test(test_renderer_primitives test_renderer_primitives.cpp)
lucid_test(test_image_atlas test_image_atlas.cpp)
lucid_test(test_stb_build test_stb_build.cpp)
target_link_libraries(test_stb_build PRIVATE ${CMAKE_DL_LIBS})
lucid_test(test_renderer_steady_state test_renderer_steady_state.cpp support/allocation_counter.cpp)
lucid_test(test_command_line test_command_line.cpp)
lucid_test(test_lucid_render_exe test_lucid_render_exe.cpp)
lucid_test(test_golden test_golden.cpp)
lucid_test(test_font_validation test_font_validation.cpp broken_fonts.cpp)
# HarfBuzz is the oracle for kerning values, linked into this test only.
lucid_test(test_kerning test_kerning.cpp broken_fonts.cpp support/allocation_counter.cpp)
target_link_libraries(test_kerning PRIVATE PkgConfig::HARFBUZZ)
lucid_test(test_kerning_pixels test_kerning_pixels.cpp)
target_link_libraries(test_kerning_pixels PRIVATE PkgConfig::HARFBUZZ)
lucid_test(test_exact_reference test_exact_reference.cpp)
target_link_libraries(test_exact_reference PRIVATE lucid_exact_reference)
lucid_test(test_accuracy test_accuracy.cpp)
target_link_libraries(test_accuracy PRIVATE lucid_exact_reference)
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
lucid_test(test_font_fallback test_font_fallback.cpp)
lucid_test(test_text_layout test_text_layout.cpp)
lucid_test(test_text_hit_test test_text_hit_test.cpp)
lucid_test(test_extremes_position test_extremes_position.cpp)
lucid_test(test_extremes_shift test_extremes_shift.cpp)
lucid_test(test_extremes_coverage test_extremes_coverage.cpp)
lucid_test(test_extremes_font_size test_extremes_font_size.cpp)
lucid_test(test_ui_tree test_ui_tree.cpp)
lucid_test(test_ui_layout test_ui_layout.cpp)
lucid_test(test_ui_eviction test_ui_eviction.cpp)
lucid_test(test_ui_paint test_ui_paint.cpp support/allocation_counter.cpp)
lucid_test(test_extremes_input test_extremes_input.cpp)
lucid_test(test_extremes_million test_extremes_million.cpp)
lucid_test(test_ui_hit_test test_ui_hit_test.cpp)
lucid_test(test_ui_paint_layers test_ui_paint_layers.cpp)
lucid_test(test_ui_input_router test_ui_input_router.cpp)
lucid_test(test_widget_context test_widget_context.cpp)

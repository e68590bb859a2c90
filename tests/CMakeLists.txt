# One test file mirrors one source file. Everything is headless: GL tests use
# the EGL surfaceless context on Mesa llvmpipe.
# Programs and tests here include their own files from the source root
# ("tools/...", "tests/...") and Lucid's private headers.
include_directories(${PROJECT_SOURCE_DIR})
include(GoogleTest)

set(LUCID_TEST_DEFINITIONS
  LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}"
  LUCID_LIBERATION_DIR="${LUCID_LIBERATION_DIR}"
  LUCID_NOTO_DIR="${LUCID_NOTO_DIR}"
  LUCID_BIDI_CHARACTER_TEST="${LUCID_BIDI_CHARACTER_TEST}"
  LUCID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LUCID_RENDER_EXE="$<TARGET_FILE:lucid-render>")

function(lucid_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lucid_render_lib Lucid::lucid GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(${name} SYSTEM PRIVATE ${LUCID_STB_INCLUDE_DIR})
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
lucid_test(test_subpixel_order test_subpixel_order.cpp)
lucid_test(test_text_target_pixels test_text_target_pixels.cpp)
lucid_test(test_renderer test_renderer.cpp)
lucid_test(test_renderer_primitives test_renderer_primitives.cpp)
lucid_test(test_renderer_occlusion test_renderer_occlusion.cpp)
lucid_test(test_image_atlas test_image_atlas.cpp)
lucid_test(test_stb_build test_stb_build.cpp support/system_stb_truetype.cpp)
target_link_libraries(test_stb_build PRIVATE ${CMAKE_DL_LIBS} stb)  # Debian's libstb: the other copy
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
lucid_test(test_exact_coverage test_exact_coverage.cpp)
target_link_libraries(test_exact_coverage PRIVATE lucid_exact_reference)
lucid_test(test_accuracy test_accuracy.cpp)
target_link_libraries(test_accuracy PRIVATE lucid_line_error)
lucid_test(test_exact_mode test_exact_mode.cpp)
target_link_libraries(test_exact_mode PRIVATE lucid_line_error)
add_dependencies(test_lucid_render_exe lucid-render)

# Capability errors on a real Mesa context whose version or extensions are
# overridden through Mesa's own environment variables.
add_executable(test_gl_capabilities test_gl_capabilities.cpp)
target_link_libraries(test_gl_capabilities PRIVATE Lucid::lucid GTest::gtest GTest::gtest_main)
add_test(NAME gl_capabilities.accepts_real_context COMMAND test_gl_capabilities --expect=ok)
add_test(NAME gl_capabilities.rejects_gl_3_3 COMMAND test_gl_capabilities --expect=version)
set_tests_properties(gl_capabilities.rejects_gl_3_3 PROPERTIES ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.3")
add_test(NAME gl_capabilities.rejects_missing_dual_source COMMAND test_gl_capabilities --expect=dual_source)
set_tests_properties(gl_capabilities.rejects_missing_dual_source PROPERTIES
  ENVIRONMENT "MESA_EXTENSION_OVERRIDE=-GL_ARB_blend_func_extended")
lucid_test(test_font_fallback test_font_fallback.cpp)
lucid_test(test_font_collection test_font_collection.cpp broken_fonts.cpp)
lucid_test(test_text_layout test_text_layout.cpp)
# HarfBuzz is the shaping tests' oracle too: they shape with it directly.
lucid_test(test_shaping test_shaping.cpp)
target_link_libraries(test_shaping PRIVATE PkgConfig::HARFBUZZ)
lucid_test(test_shaping_identity test_shaping_identity.cpp)
lucid_test(test_shaping_pixels test_shaping_pixels.cpp)
target_link_libraries(test_shaping_pixels PRIVATE lucid_line_error PkgConfig::HARFBUZZ)
lucid_test(test_bidi_conformance test_bidi_conformance.cpp)
lucid_test(test_text_line_index test_text_line_index.cpp)
lucid_test(test_text_hit_test test_text_hit_test.cpp)
lucid_test(test_text_hit_test_bidi test_text_hit_test_bidi.cpp)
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
lucid_test(test_ui_click_counter test_ui_click_counter.cpp)
lucid_test(test_widget_context test_widget_context.cpp)
lucid_test(test_widget_text_edit test_widget_text_edit.cpp)
lucid_test(test_widget_event_script test_widget_event_script.cpp)
lucid_test(test_widget_glfw_adapter test_widget_glfw_adapter.cpp)
target_link_libraries(test_widget_glfw_adapter PRIVATE Lucid::glfw)
lucid_test(test_widget_button test_widget_button.cpp)
lucid_test(test_widget_scroll_area test_widget_scroll_area.cpp)
lucid_test(test_widget_checkbox test_widget_checkbox.cpp)
lucid_test(test_widget_toggle test_widget_toggle.cpp)
lucid_test(test_widget_radio_group test_widget_radio_group.cpp)
lucid_test(test_widget_list_view test_widget_list_view.cpp)
lucid_test(test_widget_slider test_widget_slider.cpp)
lucid_test(test_widget_tree_view test_widget_tree_view.cpp)
lucid_test(test_widget_progress_bar test_widget_progress_bar.cpp)
lucid_test(test_widget_separator test_widget_separator.cpp)
lucid_test(test_widget_label test_widget_label.cpp)
lucid_test(test_widget_image_view test_widget_image_view.cpp)
lucid_test(test_widget_tooltip test_widget_tooltip.cpp)
lucid_test(test_widget_combo_box test_widget_combo_box.cpp)
lucid_test(test_widget_text_field test_widget_text_field.cpp)
lucid_test(test_shift_variants test_shift_variants.cpp)
target_link_libraries(test_shift_variants PRIVATE lucid_line_error)
lucid_test(test_blend_gamma22 test_blend_gamma22.cpp)
target_link_libraries(test_blend_gamma22 PRIVATE lucid_line_error)
lucid_test(test_eviction_policy test_eviction_policy.cpp)
lucid_test(test_reference_filters test_reference_filters.cpp)
target_link_libraries(test_reference_filters PRIVATE lucid_line_error)
lucid_test(test_widget_menu_bar test_widget_menu_bar.cpp)
lucid_test(test_lucid_render_trades test_lucid_render_trades.cpp)
lucid_test(test_widget_text_area test_widget_text_area.cpp)
# lucid-report run as a user would: a --quick run into the build tree, and its errors.
lucid_test(test_lucid_report_exe test_lucid_report_exe.cpp)
target_compile_definitions(test_lucid_report_exe PRIVATE LUCID_REPORT_EXE="$<TARGET_FILE:lucid-report>"
  LUCID_REPORT_SMOKE_DIR="${CMAKE_CURRENT_BINARY_DIR}/lucid_report_smoke")
add_dependencies(test_lucid_report_exe lucid-report)
lucid_test(test_widget_window test_widget_window.cpp)
lucid_test(test_widget_tabs test_widget_tabs.cpp)
lucid_test(test_widget_collapsing_section test_widget_collapsing_section.cpp)
lucid_test(test_widget_panel test_widget_panel.cpp)
lucid_test(test_widget_scrollbar test_widget_scrollbar.cpp)
lucid_test(test_widget_popup test_widget_popup.cpp)
lucid_test(test_glyph_outline test_glyph_outline.cpp)
target_link_libraries(test_glyph_outline PRIVATE lucid_exact_reference)
lucid_test(test_text_halo test_text_halo.cpp)
lucid_test(test_glyph_halo test_glyph_halo.cpp)
lucid_test(test_gl_guest_state test_gl_guest_state.cpp)
lucid_test(test_widget_input_capture test_widget_input_capture.cpp)
lucid_test(test_ui_translate test_ui_translate.cpp)
lucid_test(test_widget_world_anchor test_widget_world_anchor.cpp)
# Hostile fonts (issue #17): the raster bound, and glyphs no atlas page holds.
lucid_test(test_glyph_raster_bound test_glyph_raster_bound.cpp broken_fonts.cpp)
lucid_test(test_column_clip test_column_clip.cpp)
lucid_test(test_missing_glyph_box test_missing_glyph_box.cpp broken_fonts.cpp)
# The raster budget per frame: a text of costly glyphs is spread over frames.
lucid_test(test_raster_budget test_raster_budget.cpp broken_fonts.cpp)
lucid_test(test_lucid_render_hostile_fonts test_lucid_render_hostile_fonts.cpp broken_fonts.cpp)
add_dependencies(test_lucid_render_hostile_fonts lucid-render)
# lucid-render's scene parser, no GL: bad inputs, and mutated files through
# the fuzz entry point (the libFuzzer target: LUCID_FUZZ, tests/fuzz).
lucid_test(test_scene_parser test_scene_parser.cpp fuzz/fuzz_scene_file.cpp)
# The glTF scene host (examples/scene_host): Debian's assimp glTF 2.0 test
# models (assimp-testmodels, installed by tools/dev.sh; without it the tests
# fail naming the package), the generated harbour, and mutated files.
if(LUCID_BUILD_EXAMPLES)
  find_path(LUCID_ASSIMP_GLTF2_DIR BoxTextured-glTF/BoxTextured.gltf
    PATHS /usr/share/assimp/models/glTF2 NO_DEFAULT_PATH)
  if(NOT LUCID_ASSIMP_GLTF2_DIR)
    set(LUCID_ASSIMP_GLTF2_DIR "")
  endif()
  lucid_test(test_scene_loader test_scene_loader.cpp fuzz/fuzz_scene_loader.cpp
    ${PROJECT_SOURCE_DIR}/tools/make_harbour/gltf_builder.cpp)
  lucid_test(test_scene_renderer test_scene_renderer.cpp)
  foreach(t test_scene_loader test_scene_renderer)
    target_link_libraries(${t} PRIVATE lucid_scene_host)
    target_compile_definitions(${t} PRIVATE LUCID_ASSIMP_GLTF2_DIR="${LUCID_ASSIMP_GLTF2_DIR}"
      LUCID_HARBOUR_GLB="${LUCID_HARBOUR_GLB}" LUCID_SCENE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/scene_host")
    add_dependencies(${t} lucid_harbour_glb)
  endforeach()
  target_link_libraries(test_scene_renderer PRIVATE PkgConfig::EPOXY)
  # The same entry point is a libFuzzer target with LUCID_FUZZ (tests/fuzz).

  # Lucid's HUD over the scene host's 3D frame: pixels against the CPU model,
  # and lucid-hud run as a program.
  lucid_test(test_hud_over_scene test_hud_over_scene.cpp)
  target_link_libraries(test_hud_over_scene PRIVATE lucid_scene_host PkgConfig::EPOXY)
  target_compile_definitions(test_hud_over_scene PRIVATE LUCID_HARBOUR_GLB="${LUCID_HARBOUR_GLB}")
  add_dependencies(test_hud_over_scene lucid_harbour_glb)
  # The inspector run as a program on real glTF files, with scripted input;
  # its saved files are parsed back with tinygltf.
  lucid_test(test_inspector_exe test_inspector_exe.cpp)
  target_link_libraries(test_inspector_exe PRIVATE lucid_scene_host)
  target_compile_definitions(test_inspector_exe PRIVATE LUCID_INSPECTOR_EXE="$<TARGET_FILE:lucid-inspector>"
    LUCID_INSPECTOR_TOUR="${PROJECT_SOURCE_DIR}/examples/inspector/tour.script"
    LUCID_ASSIMP_GLTF2_DIR="${LUCID_ASSIMP_GLTF2_DIR}")
  add_dependencies(test_inspector_exe lucid-inspector)
  lucid_test(test_hud_exe test_hud_exe.cpp)
  target_compile_definitions(test_hud_exe PRIVATE LUCID_HUD_EXE="$<TARGET_FILE:lucid-hud>"
    LUCID_ASSIMP_GLTF2_DIR="${LUCID_ASSIMP_GLTF2_DIR}")
  add_dependencies(test_hud_exe lucid-hud)
  # Both programs on seeded random input (--soak), and the random input itself.
  lucid_test(test_soak test_soak.cpp)
  target_link_libraries(test_soak PRIVATE lucid_inspector_app lucid_example_common)
  target_compile_definitions(test_soak PRIVATE LUCID_HUD_EXE="$<TARGET_FILE:lucid-hud>"
    LUCID_INSPECTOR_EXE="$<TARGET_FILE:lucid-inspector>")
  add_dependencies(test_soak lucid-hud lucid-inspector)
endif()

# Issue #17's faults: GL errors during a frame, files that change under a
# loaded font or image, atlases that cannot grow, and scale (100,000 nodes,
# a 10 MB text area); docs/RELIABILITY.md has the figures.
lucid_test(test_fault_scale test_fault_scale.cpp)
lucid_test(test_fault_gl test_fault_gl.cpp)
lucid_test(test_fault_files test_fault_files.cpp)
lucid_test(test_fault_atlas test_fault_atlas.cpp)
lucid_test(test_fault_text_area test_fault_text_area.cpp)

# The fuzz targets' ctest drivers (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

lucid_apply_build_flags()

# LeakSanitizer's tracer crashed at exit now and then, after every test of
# a binary had passed ("Tracer caught signal 11"; test_widget_panel, then
# test_widget_separator): the sanitizer runtimes of GCC 12 and LLVM 14 take
# a dynamic TLS block (Mesa's) for a pre-2.25 glibc header when its offset
# happens to match, and read past it. tools/dev.sh runs the sanitized
# suite and the fuzz targets with ASAN_OPTIONS=intercept_tls_get_addr=0,
# which stops it with the leak check on everywhere; run ctest in
# build-asan with that option too.

# Lucid used from other projects: install, find_package, add_subdirectory,
# pkg-config and a shared build (tests/consumer/check_consumers.sh). Not
# under the sanitizers: the consumers are built without them.
if(NOT LUCID_SANITIZE)
  add_test(NAME consumers
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumers.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/consumers ${LUCID_FONT_DEJAVU_SANS})
  set_tests_properties(consumers PROPERTIES TIMEOUT 1800 PASS_REGULAR_EXPRESSION "consumers: 4 passed, 0 failed")
endif()

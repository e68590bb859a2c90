# lucid_text: fonts, UTF-8, rasterization, LCD filter, atlas, cache, shaping and layout. No GL.
lucid_library(lucid_text text
  version.cpp
  error.cpp
  utf8.cpp
  font.cpp
  font_validation.cpp
  font_validation_cff.cpp
  font_validation_glyf.cpp
  font_validation_kerning.cpp
  kerning.cpp
  stb_truetype_impl.cpp
  lcd_filter.cpp
  glyph_raster.cpp
  column_clip.cpp
  glyph_outline.cpp
  missing_glyph_box.cpp
  atlas_allocator.cpp
  glyph_atlas.cpp
  glyph_cache.cpp
  glyph_halo.cpp
  line_layout.cpp
  font_fallback.cpp
  font_collection.cpp
  shaping_face.cpp
  bidi_levels.cpp
  line_breaks.cpp
  layout_metrics.cpp
  shaped_layout.cpp
  text_layout.cpp
  text_hit_test.cpp
  text_line_index.cpp)
target_include_directories(lucid_text SYSTEM PRIVATE ${LUCID_STB_INCLUDE_DIR})
# HarfBuzz shapes, ICU gives bidi levels and line breaks, fontconfig finds
# installed fonts (FontCollection).
target_link_libraries(lucid_text PRIVATE PkgConfig::HARFBUZZ PkgConfig::ICU_UC PkgConfig::FONTCONFIG)
lucid_apply_build_flags()
if(LUCID_FUZZ)
  # The LCD filter is a branch-free pass over every subpixel of a bitmap;
  # comparison tracing turned each of its loop tests into a call, and the
  # filter was 23% of fuzz_font's time (perf, after the target's own cuts).
  # Edge coverage, ASan and UBSan stay on.
  set_source_files_properties(lcd_filter.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
  # So is a halo's sampling (glyph_halo.cpp): 55 % of fuzz_font's time went
  # to its bounds checks and their comparison tracing (perf) once the
  # target drew a halo per input.
  set_source_files_properties(glyph_halo.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()

# lucid_text: fonts, UTF-8, rasterization, LCD filter, atlas, cache, layout. No GL.
add_library(lucid_text STATIC
  error.cpp
  utf8.cpp
  font.cpp
  font_validation.cpp
  stb_truetype_impl.cpp
  lcd_filter.cpp
  glyph_raster.cpp
  glyph_atlas.cpp
  glyph_cache.cpp
  glyph_placement.cpp
  line_layout.cpp)
add_library(lucid::text ALIAS lucid_text)
target_include_directories(lucid_text PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lucid_text SYSTEM PUBLIC ${LUCID_STB_INCLUDE_DIR})

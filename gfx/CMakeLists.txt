# lucid_gfx: the instance format, DrawList, the GL 4.5 renderer, the headless
# context and PNG I/O. Only renderer*, render_target, gl_* call GL;
# subpixel_order reads the display's stripe order from fontconfig.
lucid_embed_shaders(
  OUT_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  NAMESPACE lucid::shaders
  SOURCES ${PROJECT_SOURCE_DIR}/shaders/ui.vert ${PROJECT_SOURCE_DIR}/shaders/ui.frag)

lucid_library(lucid_gfx gfx
  color.cpp
  draw_list.cpp
  shading_model.cpp
  subpixel_order.cpp
  gl_context.cpp
  gl_state_guard.cpp
  render_target.cpp
  renderer.cpp
  gl_program.cpp
  instance_buffer.cpp
  atlas_texture.cpp
  image_atlas.cpp
  offscreen_render.cpp
  png_io.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
target_link_libraries(lucid_gfx PUBLIC lucid_text PRIVATE PkgConfig::EPOXY PkgConfig::FONTCONFIG)
target_include_directories(lucid_gfx SYSTEM PRIVATE ${LUCID_STB_INCLUDE_DIR})
lucid_apply_build_flags()

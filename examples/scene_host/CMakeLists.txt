# lucid_scene_host: the glTF 2.0 scene host that programs draw their 3D frame
# with before Lucid draws a HUD over it (docs/SCENE_HOST.md). It uses the
# toolkit (errors as values); the toolkit never uses it.
add_library(lucid_scene_host STATIC
  tinygltf_impl.cpp
  gltf_accessor.cpp
  node_walk.cpp
  primitive_builder.cpp
  scene_loader.cpp
  orbit_camera.cpp
  scene_renderer.cpp
  scene_target.cpp
  gltf_writer.cpp
  scene_picker.cpp)
target_include_directories(lucid_scene_host PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lucid_scene_host SYSTEM PUBLIC ${LUCID_TINYGLTF_INCLUDE_DIR}
  PRIVATE ${LUCID_STB_INCLUDE_DIR} ${LUCID_NLOHMANN_JSON_INCLUDE_DIR})
# Lucid::gfx for its checked PNG reader (image_decode.hpp).
target_link_libraries(lucid_scene_host PUBLIC Lucid::text glm::glm PRIVATE Lucid::gfx PkgConfig::EPOXY)
target_compile_features(lucid_scene_host PUBLIC cxx_std_20)
lucid_apply_build_flags()

# lucid-make-harbour writes the default scene (a small harbour, .glb) that the
# scene host's tests and examples draw. It is generated at build time into the
# build tree; LUCID_HARBOUR_GLB is its path.
if(NOT LUCID_BUILD_EXAMPLES)
  return()  # it is made with the scene host, which lives under examples/
endif()
add_executable(lucid-make-harbour main.cpp gltf_builder.cpp harbour.cpp)
target_link_libraries(lucid-make-harbour PRIVATE lucid_scene_host)

set(LUCID_HARBOUR_GLB ${CMAKE_BINARY_DIR}/examples/harbour.glb CACHE INTERNAL "The generated default scene")
add_custom_command(OUTPUT ${LUCID_HARBOUR_GLB}
  COMMAND lucid-make-harbour ${LUCID_HARBOUR_GLB}
  DEPENDS lucid-make-harbour
  COMMENT "Generating the harbour scene (harbour.glb)")
add_custom_target(lucid_harbour_glb ALL DEPENDS ${LUCID_HARBOUR_GLB})
lucid_apply_build_flags()

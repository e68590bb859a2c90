# Runnable programs. lucid-showcase is the README's first command.

# What several examples share: their fonts, and the seeded random input
# and the figures of their soak runs (--soak SEED).
add_library(lucid_example_common STATIC common/example_fonts.cpp common/random_input.cpp common/soak_meter.cpp)
target_link_libraries(lucid_example_common PUBLIC Lucid::text)
target_compile_definitions(lucid_example_common PRIVATE LUCID_FONT_DIR="${LUCID_DEJAVU_DIR}")
# Programs and tests here include their own files from the source root
# ("tools/...", "tests/...") and Lucid's private headers.
include_directories(${PROJECT_SOURCE_DIR})
add_subdirectory(scene_host)
add_executable(lucid-showcase showcase/main.cpp showcase/comparison_scene.cpp)
target_link_libraries(lucid-showcase PRIVATE Lucid::lucid glfw)
target_compile_definitions(lucid-showcase PRIVATE LUCID_FONT_DIR="${LUCID_DEJAVU_DIR}")

# The README's example, built so that it stays true.
add_executable(hello-text hello_text/main.cpp)
target_link_libraries(hello-text PRIVATE Lucid::lucid)
target_compile_definitions(hello-text PRIVATE LUCID_FONT_DIR="${LUCID_DEJAVU_DIR}")

if(LUCID_BUILD_TESTS)
  # The programs run as a user runs them (headless here).
  add_test(NAME examples.hello_text COMMAND hello-text ${CMAKE_CURRENT_BINARY_DIR}/hello_text.png)
  add_test(NAME examples.showcase_headless
           COMMAND lucid-showcase --headless --out ${CMAKE_CURRENT_BINARY_DIR}/showcase_test.png)
  set_tests_properties(examples.showcase_headless PROPERTIES PASS_REGULAR_EXPRESSION "1 draw call")
endif()

# lucid-inspector: a glTF inspector and light editor over the scene host,
# the README's main command. In a GLFW window, or headless with scripted
# input and screenshots. The document (model, edits, undo) is a library of
# its own, for tests and bench/bench_inspector.
add_library(lucid_inspector_document STATIC inspector/gltf_document.cpp)
target_link_libraries(lucid_inspector_document PUBLIC lucid_scene_host glm::glm)
# The app (UI, viewport, frame) is a library as well, for bench/bench_inspector.
add_library(lucid_inspector_app STATIC
  inspector/inspector_options.cpp inspector/inspector_app.cpp inspector/inspector_ui.cpp
  inspector/named_targets.cpp inspector/icons.cpp inspector/viewport_panel.cpp)
target_link_libraries(lucid_inspector_app PUBLIC Lucid::lucid lucid_example_common lucid_inspector_document
  PRIVATE PkgConfig::EPOXY)
target_compile_definitions(lucid_inspector_app PRIVATE LUCID_HARBOUR_GLB="${LUCID_HARBOUR_GLB}")
add_dependencies(lucid_inspector_app lucid_harbour_glb)
add_executable(lucid-inspector inspector/main.cpp inspector/headless_run.cpp inspector/window_run.cpp)
target_link_libraries(lucid-inspector PRIVATE lucid_inspector_app Lucid::glfw PkgConfig::EPOXY)

# lucid-hud: a game HUD over a glTF scene. The scene host draws the game's
# 3D frame; Lucid draws the whole HUD over it in one call.
# The HUD and its game loop are a library too, for bench/bench_hud_frame.
add_library(lucid_hud_app STATIC hud/hud_options.cpp hud/hud_app.cpp hud/hud_ui.cpp)
target_link_libraries(lucid_hud_app PUBLIC Lucid::lucid lucid_scene_host lucid_example_common PRIVATE PkgConfig::EPOXY)
target_compile_definitions(lucid_hud_app PRIVATE LUCID_HARBOUR_GLB="${LUCID_HARBOUR_GLB}")
add_dependencies(lucid_hud_app lucid_harbour_glb)
add_executable(lucid-hud hud/main.cpp)
target_link_libraries(lucid-hud PRIVATE lucid_hud_app Lucid::glfw PkgConfig::EPOXY)
lucid_apply_build_flags()

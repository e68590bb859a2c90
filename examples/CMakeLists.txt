# Runnable programs. lucid-showcase is the README's first command.
add_executable(lucid-showcase showcase/main.cpp showcase/comparison_scene.cpp)
target_link_libraries(lucid-showcase PRIVATE lucid::lucid glfw)
target_compile_definitions(lucid-showcase PRIVATE LUCID_FONT_DIR="${LUCID_DEJAVU_DIR}")

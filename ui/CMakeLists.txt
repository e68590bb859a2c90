# lucid_ui: the retained node tree, layout, painting into a DrawList, hit
# testing, input routing and themes. No GL.
lucid_library(lucid_ui ui
  node_tree.cpp
  layout.cpp
  paint.cpp
  ui.cpp
  hit_test.cpp
  input_router.cpp
  theme.cpp
  click_counter.cpp
  key_chord.cpp)
target_link_libraries(lucid_ui PUBLIC lucid_gfx)
lucid_apply_build_flags()

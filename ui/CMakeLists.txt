# lucid_ui: the retained node tree, layout, painting into a DrawList, hit
# testing, input routing and themes. No GL.
add_library(lucid_ui STATIC
  node_tree.cpp
  layout.cpp
  paint.cpp
  ui.cpp
  hit_test.cpp
  input_router.cpp
  theme.cpp
  click_counter.cpp
  key_chord.cpp)
add_library(lucid::ui ALIAS lucid_ui)
target_link_libraries(lucid_ui PUBLIC lucid_gfx)

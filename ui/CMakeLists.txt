# lucid_ui: the retained node tree, layout and painting into a DrawList. No GL.
add_library(lucid_ui STATIC
  node_tree.cpp
  layout.cpp
  paint.cpp
  ui.cpp)
add_library(lucid::ui ALIAS lucid_ui)
target_link_libraries(lucid_ui PUBLIC lucid_gfx)

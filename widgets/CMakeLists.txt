# lucid_widgets: the widget set over the retained core (ui/). No GL, no GLFW;
# the GLFW adapter is its own library (lucid_glfw) so that headless programs
# do not link a window system.
file(GLOB LUCID_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER LUCID_WIDGET_SOURCES EXCLUDE REGEX "glfw_adapter\\.cpp$")
add_library(lucid_widgets STATIC ${LUCID_WIDGET_SOURCES})
add_library(lucid::widgets ALIAS lucid_widgets)
target_link_libraries(lucid_widgets PUBLIC lucid_ui)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/glfw_adapter.cpp)
  add_library(lucid_glfw STATIC glfw_adapter.cpp)
  add_library(lucid::glfw ALIAS lucid_glfw)
  target_link_libraries(lucid_glfw PUBLIC lucid_widgets glfw)
endif()

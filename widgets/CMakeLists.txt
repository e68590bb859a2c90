# lucid_widgets: the widget set over the retained core (ui/). No GL, no GLFW;
# the GLFW adapter is its own library (lucid_glfw) so that headless programs
# do not link a window system.
file(GLOB LUCID_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER LUCID_WIDGET_SOURCES EXCLUDE REGEX "glfw_adapter\\.cpp$")
lucid_library(lucid_widgets widgets ${LUCID_WIDGET_SOURCES})
# GLM: the world anchors' public header takes its vectors and matrices.
target_link_libraries(lucid_widgets PUBLIC lucid_ui glm::glm)

# Every program that uses the adapter drives GLFW itself, so GLFW is public.
lucid_library(lucid_glfw glfw glfw_adapter.cpp)
target_link_libraries(lucid_glfw PUBLIC lucid_widgets glfw)
lucid_apply_build_flags()

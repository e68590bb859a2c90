# Embeds GLSL files into a generated C++ source at build time, so binaries
# never read the source tree at run time.
#
#   lucid_embed_shaders(OUT_CPP <file> NAMESPACE <ns> SOURCES a.vert b.frag)
# defines `extern const char* const <ns>::<stem>_<ext>` for each file
# (ui.vert -> ui_vert).

set(LUCID_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_file.cmake)

function(lucid_embed_shaders)
  cmake_parse_arguments(ARG "" "OUT_CPP;NAMESPACE" "SOURCES" ${ARGN})
  add_custom_command(
    OUTPUT ${ARG_OUT_CPP}
    COMMAND ${CMAKE_COMMAND} -DOUT=${ARG_OUT_CPP} -DNAMESPACE=${ARG_NAMESPACE}
            "-DSOURCES=${ARG_SOURCES}" -P ${LUCID_EMBED_SCRIPT}
    DEPENDS ${ARG_SOURCES} ${LUCID_EMBED_SCRIPT}
    COMMENT "Embedding shaders into ${ARG_OUT_CPP}"
    VERBATIM)
endfunction()

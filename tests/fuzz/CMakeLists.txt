# Lucid's fuzz targets (docs/RELIABILITY.md, "Fuzzing"). Each target is one
# file defining LLVMFuzzerTestOneInput and checking the invariants of what it
# parses or lays out; its seed corpus is corpus/<target>/ plus the files of
# Debian packages listed below (referenced, not copied).
#
#  - LUCID_FUZZ=ON (clang): each target is a libFuzzer program, built with
#    ASan + UBSan over instrumented libraries; nothing else is built.
#    tools/dev.sh fuzz runs them on a copy of their seeds, listed one path a
#    line in <build>/fuzz/<target>.seeds.
#  - The normal build: each new target is a ctest driver (fuzz_driver.cpp)
#    that runs it over its seeds, regressions/<target>/ (the inputs of past
#    findings) and deterministic mutations. fuzz_scene_file and
#    fuzz_scene_loader have their own drivers (test_scene_parser,
#    test_scene_loader).

set(LUCID_URW_DIR /usr/share/fonts/opentype/urw-base35)
find_path(LUCID_FUZZ_ASSIMP_GLTF2_DIR BoxTextured-glTF-Binary/BoxTextured.glb
  PATHS /usr/share/assimp/models/glTF2 NO_DEFAULT_PATH)

# The two smallest fonts of Debian's fonts-urw-base35 (CFF, 21 and 30 KB):
# real fonts small enough for the font target's 1,000 runs a second (its
# inputs stop at 64 KB); the committed seeds are TrueType and CFF fonts
# made by tests/broken_fonts.cpp's builders.
set(fuzz_font_files
  ${LUCID_URW_DIR}/StandardSymbolsPS.otf
  ${LUCID_URW_DIR}/D050000L.otf)
set(fuzz_scene_file_files ${PROJECT_SOURCE_DIR}/tests/data/scenes/panels.json)
set(fuzz_scene_loader_files)
if(LUCID_FUZZ_ASSIMP_GLTF2_DIR)
  foreach(f BoxTextured-glTF-Binary/BoxTextured.glb BoxBadNormals-glTF-Binary/BoxBadNormals.glb
            RecursiveNodes/RecursiveNodes.gltf glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf)
    list(APPEND fuzz_scene_loader_files ${LUCID_FUZZ_ASSIMP_GLTF2_DIR}/${f})
  endforeach()
endif()
foreach(f IN LISTS fuzz_font_files)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "The font fuzz target's seeds need ${f} (Debian package fonts-urw-base35)")
  endif()
endforeach()

# name: the target and its source; LIBS: what it links; MUTANTS: how many the
# ctest driver runs (stopped after 2 s); MAX_LEN: the longest input it takes.
function(lucid_fuzz_target name)
  cmake_parse_arguments(F "" "MUTANTS;MAX_LEN" "LIBS;DEFINITIONS" ${ARGN})
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${${name}_files})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    list(REMOVE_AT seeds 0)
  endif()
  string(REPLACE ";" "\n" seed_lines "${seeds}")
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz/${name}.seeds "${seed_lines}\n")
  if(LUCID_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${F_LIBS})
    target_compile_definitions(${name} PRIVATE ${F_DEFINITIONS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_dependencies(lucid_fuzz_targets ${name})
  elseif(F_MUTANTS)
    lucid_test(test_${name} fuzz_driver.cpp ${name}.cpp)
    target_link_libraries(test_${name} PRIVATE ${F_LIBS})
    string(REPLACE ";" "|" seed_list "${seeds}")
    target_compile_definitions(test_${name} PRIVATE ${F_DEFINITIONS}
      LUCID_FUZZ_TARGET="${name}" LUCID_FUZZ_SEEDS="${seed_list}"
      LUCID_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}"
      LUCID_FUZZ_MUTANTS=${F_MUTANTS} LUCID_FUZZ_SECONDS=2 LUCID_FUZZ_MAX_LEN=${F_MAX_LEN})
  endif()
endfunction()

if(LUCID_FUZZ)
  add_custom_target(lucid_fuzz_targets)
endif()
set(fonts LUCID_DEJAVU_DIR="${LUCID_DEJAVU_DIR}")
lucid_fuzz_target(fuzz_font LIBS Lucid::lucid MUTANTS 3000 MAX_LEN 65536)
lucid_fuzz_target(fuzz_text_layout LIBS Lucid::lucid DEFINITIONS ${fonts} MUTANTS 3000 MAX_LEN 2048)
lucid_fuzz_target(fuzz_text_edit LIBS Lucid::lucid MUTANTS 5000 MAX_LEN 4096)
lucid_fuzz_target(fuzz_event_script LIBS Lucid::lucid MUTANTS 5000 MAX_LEN 8192)
lucid_fuzz_target(fuzz_png LIBS Lucid::lucid MUTANTS 5000 MAX_LEN 65536)
# Driven by their own tests in the normal build (tests/CMakeLists.txt).
lucid_fuzz_target(fuzz_scene_file LIBS lucid_render_lib)
if(TARGET lucid_scene_host)
  lucid_fuzz_target(fuzz_scene_loader LIBS lucid_scene_host)
endif()

lucid_apply_build_flags()

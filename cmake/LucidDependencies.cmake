# Finds every dependency from the system (Debian packages); nothing is vendored.
# A missing one stops configuration with the package that provides it.

function(lucid_missing what package)
  message(FATAL_ERROR
    "Lucid needs ${what}, which was not found. Install it with:\n"
    "    sudo apt-get install ${package}\n"
    "or run bash tools/dev.sh deps, which installs everything Lucid needs.")
endfunction()

find_package(PkgConfig)
if(NOT PkgConfig_FOUND)
  lucid_missing("pkg-config" "pkg-config")
endif()

# GL loader: libepoxy loads both GL and EGL entry points at run time.
pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
if(NOT EPOXY_FOUND)
  lucid_missing("libepoxy (the OpenGL/EGL loader)" "libepoxy-dev")
endif()

# The display's subpixel order (its `rgba` setting).
pkg_check_modules(FONTCONFIG IMPORTED_TARGET fontconfig)
if(NOT FONTCONFIG_FOUND)
  lucid_missing("fontconfig" "libfontconfig-dev")
endif()

# Shaping (text/shaped_layout.cpp): HarfBuzz; bidi levels and UAX #14 line
# breaks: ICU's common library.
pkg_check_modules(HARFBUZZ IMPORTED_TARGET harfbuzz)
if(NOT HARFBUZZ_FOUND)
  lucid_missing("HarfBuzz" "libharfbuzz-dev")
endif()
pkg_check_modules(ICU_UC IMPORTED_TARGET icu-uc)
if(NOT ICU_UC_FOUND)
  lucid_missing("ICU (bidi and line breaking)" "libicu-dev")
endif()

find_package(glfw3 3.3 CONFIG QUIET)
if(NOT glfw3_FOUND)
  lucid_missing("GLFW 3.3 or newer" "libglfw3-dev")
endif()

# stb is header-only here: Lucid compiles the implementations itself
# (text/stb_truetype_impl.cpp, gfx/stb_image_impl.cpp) so sanitizers see them.
find_path(LUCID_STB_INCLUDE_DIR stb/stb_truetype.h stb/stb_image_write.h)
if(NOT LUCID_STB_INCLUDE_DIR)
  lucid_missing("stb (stb_truetype.h, stb_image.h, stb_image_write.h)" "libstb-dev")
endif()

# GLM: world anchors (widgets/world_anchor) take GLM vectors and matrices in
# their public header, so lucid_widgets links it publicly.
find_package(glm CONFIG QUIET)
if(NOT glm_FOUND)
  lucid_missing("GLM" "libglm-dev")
endif()

# What the tools and examples need beyond the libraries: JSON for
# lucid-render's scene files, and the glTF scene host's tinygltf.
if(LUCID_BUILD_TOOLS OR LUCID_BUILD_EXAMPLES)
  find_path(LUCID_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp)
  if(NOT LUCID_NLOHMANN_JSON_INCLUDE_DIR)
    lucid_missing("nlohmann-json" "nlohmann-json3-dev")
  endif()
  find_path(LUCID_TINYGLTF_INCLUDE_DIR tiny_gltf.h)
  if(NOT LUCID_TINYGLTF_INCLUDE_DIR)
    lucid_missing("tinygltf" "libtinygltf-dev")
  endif()
endif()

if(LUCID_BUILD_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    lucid_missing("GoogleTest" "libgtest-dev")
  endif()
endif()

if(LUCID_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    lucid_missing("Google Benchmark" "libbenchmark-dev")
  endif()
  # Optional, for bench_vs_imgui only (issue #13): Dear ImGui, the peer.
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  if(NOT IMGUI_FOUND)
    message(STATUS "bench_vs_imgui is skipped: Dear ImGui was not found (Debian: libimgui-dev; tools/dev.sh installs it)")
  endif()
endif()

if(LUCID_BUILD_TESTS OR LUCID_BUILD_EXAMPLES OR LUCID_BUILD_TOOLS OR LUCID_BUILD_BENCHMARKS)
  # Fonts used by tests, examples and the golden images (Debian's DejaVu and
  # Liberation packages; the golden images are tied to these exact files).
  find_file(LUCID_FONT_DEJAVU_SANS DejaVuSans.ttf
    PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
  if(NOT LUCID_FONT_DEJAVU_SANS)
    lucid_missing("the DejaVu fonts" "fonts-dejavu-core")
  endif()
  get_filename_component(LUCID_DEJAVU_DIR ${LUCID_FONT_DEJAVU_SANS} DIRECTORY)
  find_file(LUCID_FONT_LIBERATION_SANS LiberationSans-Regular.ttf
    PATHS /usr/share/fonts/truetype/liberation NO_DEFAULT_PATH)
  if(NOT LUCID_FONT_LIBERATION_SANS)
    lucid_missing("the Liberation fonts" "fonts-liberation")
  endif()
  get_filename_component(LUCID_LIBERATION_DIR ${LUCID_FONT_LIBERATION_SANS} DIRECTORY)
  # International text: Debian's Noto fonts (Arabic, Hebrew, Indic, Thai...).
  find_file(LUCID_FONT_NOTO_ARABIC NotoSansArabic-Regular.ttf
    PATHS /usr/share/fonts/truetype/noto NO_DEFAULT_PATH)
  if(NOT LUCID_FONT_NOTO_ARABIC)
    lucid_missing("the Noto fonts" "fonts-noto-core")
  endif()
  get_filename_component(LUCID_NOTO_DIR ${LUCID_FONT_NOTO_ARABIC} DIRECTORY)
endif()

if(LUCID_BUILD_TESTS)
  # The Unicode Bidi Character Test, for the bidi conformance test.
  find_file(LUCID_BIDI_CHARACTER_TEST BidiCharacterTest.txt PATHS /usr/share/unicode NO_DEFAULT_PATH)
  if(NOT LUCID_BIDI_CHARACTER_TEST)
    lucid_missing("the Unicode Character Database files" "unicode-data")
  endif()
endif()

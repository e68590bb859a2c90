#!/usr/bin/env bash
# Lucid used from other projects, as a user would:
#   1. cmake --install into an empty prefix installs Lucid's own files only;
#   2. a find_package(Lucid CONFIG REQUIRED) consumer builds against it;
#   3. an add_subdirectory(lucid) consumer builds Lucid as a subproject;
#   4. a consumer builds with `pkg-config --cflags --libs lucid`;
#   5. a shared Lucid (BUILD_SHARED_LIBS=ON) exports the API and hides stb.
# Each consumer renders a label and a button headlessly and checks pixels.
#
#   check_consumers.sh SOURCE_DIR BUILD_DIR WORK_DIR FONT.ttf
set -euo pipefail
src=$1 build=$2 work=$3 font=$4
rm -rf "$work"; mkdir -p "$work"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
current=start
step() { current="$*"; echo "== $*"; }
# A failure names its step and shows the end of each step's log, so that a
# failure in CI can be read without rerunning it.
trap 'status=$?; echo "consumers: step \"$current\" failed (exit $status)";
      for f in "$work"/*.log; do echo "--- $(basename "$f"), last lines:"; tail -n 15 "$f"; done' ERR

step "install into an empty prefix"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
unexpected=$(cd "$work/prefix" && find . -type f | sed 's|^\./||' | grep -Ev \
  '^include/lucid/[a-z0-9_/]+\.hpp$|^lib/liblucid_(text|gfx|ui|widgets|glfw)\.a$|^lib/cmake/Lucid/Lucid[A-Za-z-]*\.cmake$|^lib/pkgconfig/lucid(-glfw)?\.pc$' || true)
if [ -n "$unexpected" ]; then echo "installed files that are not Lucid's own:"; echo "$unexpected"; exit 1; fi
echo "$(cd "$work/prefix" && find . -type f | wc -l) files, all Lucid's own"

step "find_package(Lucid) consumer"
cmake -S "$src/tests/consumer/find_package" -B "$work/find_package" -G Ninja "${launcher[@]}" \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/find_package.log"
cmake --build "$work/find_package" >> "$work/find_package.log"
"$work/find_package/consumer" "$font" "$work/find_package.png"

step "add_subdirectory(lucid) consumer"
cmake -S "$src/tests/consumer/subdirectory" -B "$work/subdirectory" -G Ninja "${launcher[@]}" \
  -DLUCID_SOURCE_DIR="$src" > "$work/subdirectory.log"
cmake --build "$work/subdirectory" -j "$(nproc)" >> "$work/subdirectory.log"
"$work/subdirectory/consumer" "$font" "$work/subdirectory.png"

step "pkg-config consumer"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
pkg-config --exists --print-errors lucid
# shellcheck disable=SC2046  # pkg-config prints words meant to be split
g++ -std=c++20 -o "$work/pkg_config_consumer" "$src/tests/consumer/consumer.cpp" $(pkg-config --cflags --libs lucid)
"$work/pkg_config_consumer" "$font" "$work/pkg_config.png"

step "shared libraries, hidden symbols"
cmake -S "$src" -B "$work/shared" -G Ninja "${launcher[@]}" -DBUILD_SHARED_LIBS=ON -DCMAKE_BUILD_TYPE=Release \
  -DLUCID_BUILD_TESTS=OFF -DLUCID_BUILD_BENCHMARKS=OFF -DLUCID_BUILD_EXAMPLES=OFF -DLUCID_BUILD_TOOLS=OFF \
  -DLUCID_INSTALL=ON > "$work/shared.log"
cmake --build "$work/shared" -j "$(nproc)" >> "$work/shared.log"
cmake --install "$work/shared" --prefix "$work/shared_prefix" >> "$work/shared.log"
leaked=$(nm -D --defined-only "$work"/shared_prefix/lib/liblucid_text.so | grep -c ' stbtt_' || true)  # -c reads all: no SIGPIPE
if [ "$leaked" != 0 ]; then echo "liblucid_text.so exports $leaked stb_truetype symbols"; exit 1; fi
cmake -S "$src/tests/consumer/find_package" -B "$work/shared_consumer" -G Ninja "${launcher[@]}" \
  -DCMAKE_PREFIX_PATH="$work/shared_prefix" > "$work/shared_consumer.log"
cmake --build "$work/shared_consumer" >> "$work/shared_consumer.log"
# Not `ldd | grep -q`: under pipefail, grep leaving at its first match kills
# ldd with SIGPIPE and the pipeline fails (this test failed now and then so).
linked=$(ldd "$work/shared_consumer/consumer")
grep -q 'liblucid_widgets.so' <<<"$linked" || { echo "the consumer did not link the shared Lucid"; exit 1; }
"$work/shared_consumer/consumer" "$font" "$work/shared.png"

echo "consumers: 4 passed, 0 failed"

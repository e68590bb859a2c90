#!/usr/bin/env bash
# Lucid's one entry point on a fresh Debian 12 machine:
#   bash tools/dev.sh showcase   install what is missing, build, run the showcase (lucid-inspector)
#   bash tools/dev.sh test       install what is missing, build, run the whole suite
#   bash tools/dev.sh sanitize   the suite again under AddressSanitizer + UBSan
#   bash tools/dev.sh deps       only install what is missing
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ ninja-build pkg-config ccache
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libglfw3-dev libglm-dev
  libstb-dev libtinygltf-dev libgtest-dev libbenchmark-dev
  fonts-dejavu-core fonts-liberation fonts-urw-base35
  libharfbuzz-dev nlohmann-json3-dev assimp-testmodels
  xvfb xauth
)

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {  # build DIR [cmake args...]
  local dir=$1; shift
  local launcher=()
  # ccache makes repeated fresh-clone builds on one machine cheap.
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$dir" -G Ninja "${launcher[@]}" "$@"
  cmake --build "$dir" -j "$(nproc)"
}

run_tests() {  # run_tests DIR
  ctest --test-dir "$1" --output-on-failure -j "$(nproc)"
}

case "${1:-}" in
  deps)
    install_deps ;;
  showcase)
    install_deps
    build build -DCMAKE_BUILD_TYPE=RelWithDebInfo
    shift
    # In a window when a display exists; otherwise headless, to a PNG whose
    # path it prints. The text-rendering comparison is build/examples/lucid-showcase.
    ./build/examples/lucid-inspector "$@" ;;
  test)
    install_deps
    build build -DCMAKE_BUILD_TYPE=RelWithDebInfo
    run_tests build ;;
  sanitize)
    install_deps
    build build-asan -DCMAKE_BUILD_TYPE=Debug -DLUCID_SANITIZE=ON -DLUCID_BUILD_BENCHMARKS=OFF
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
    UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
      run_tests build-asan ;;
  *)
    echo "usage: bash tools/dev.sh showcase|test|sanitize|deps" >&2
    exit 2 ;;
esac

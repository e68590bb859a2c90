#!/usr/bin/env bash
# Lucid's one entry point on a fresh Debian 12 machine:
#   bash tools/dev.sh showcase   install what is missing, build, run the showcase (lucid-inspector)
#   bash tools/dev.sh test       install what is missing, build, run the whole suite
#   bash tools/dev.sh sanitize   the suite again under AddressSanitizer + UBSan
#   bash tools/dev.sh fuzz [SECONDS]
#                                build the fuzz targets (tests/fuzz: clang, libFuzzer +
#                                ASan + UBSan) in build-fuzz and run each for SECONDS
#                                (default 30), two at a time, on a copy of its seeds;
#                                non-zero on any finding, whose input is kept in
#                                build-fuzz/findings/TARGET/ (docs/RELIABILITY.md)
#   bash tools/dev.sh deps       only install what is missing
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ ninja-build pkg-config ccache
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libglfw3-dev libglm-dev
  libstb-dev libtinygltf-dev libgtest-dev libbenchmark-dev libimgui-dev
  fonts-dejavu-core fonts-liberation fonts-urw-base35
  libfontconfig-dev libharfbuzz-dev libicu-dev nlohmann-json3-dev assimp-testmodels
  fonts-noto-core unicode-data libharfbuzz-bin
  xvfb xauth
)
# The sanitizers' settings for `sanitize` and `fuzz` (the caller's own win).
# intercept_tls_get_addr=0: LeakSanitizer's tracer otherwise crashes now and
# then at exit on Mesa's dynamic TLS (tests/CMakeLists.txt).
asan_options=abort_on_error=1:detect_leaks=1:intercept_tls_get_addr=0
ubsan_options=print_stacktrace=1:halt_on_error=1
# Only for `fuzz`: Debian's clang and its libFuzzer runtime.
fuzz_packages=(clang libclang-rt-14-dev)

install_deps() {  # install_deps [more packages...]
  local missing=()
  for p in "${packages[@]}" "$@"; do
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

# One fuzz target for $seconds on a copy of its seeds (build-fuzz/fuzz/T.seeds:
# files and folders, one a line); its result goes to build-fuzz/fuzz-run/T.result.
fuzz_one() {  # fuzz_one TARGET SECONDS
  local t=$1 seconds=$2 run=build-fuzz/fuzz-run/$1
  local findings=build-fuzz/findings/$t
  rm -rf "$run" && mkdir -p "$run/corpus" "$findings"
  while IFS= read -r seed; do
    [ -z "$seed" ] && continue
    if [ -d "$seed" ]; then cp "$seed"/* "$run/corpus/" 2>/dev/null || true
    elif [ -f "$seed" ]; then cp "$seed" "$run/corpus/$(basename "$(dirname "$seed")")-$(basename "$seed")"
    else echo "$t: seed $seed is missing" >&2; fi
  done < "build-fuzz/fuzz/$t.seeds"
  local options=(-max_total_time="$seconds" -timeout=10 -print_final_stats=1 -artifact_prefix="$findings/")
  [ -f "tests/fuzz/dict/$t.dict" ] && options+=(-dict="tests/fuzz/dict/$t.dict")
  # The font target ignores inputs above 64 KB (tests/fuzz/fuzz_font.cpp).
  [ "$t" = fuzz_font ] && options+=(-max_len=65536)
  local rc=0
  ASAN_OPTIONS=${ASAN_OPTIONS:-$asan_options} UBSAN_OPTIONS=${UBSAN_OPTIONS:-$ubsan_options} \
    nice -n 10 "build-fuzz/tests/fuzz/$t" "${options[@]}" "$run/corpus" >"$run/log" 2>&1 || rc=$?
  local runs rate cov files result=ok
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$run/log" | tail -1)
  cov=$( (grep -o 'cov: [0-9]*' "$run/log" || true) | tail -1 | cut -d' ' -f2)
  files=$(find "$run/corpus" -type f | wc -l)
  if [ "$rc" -ne 0 ]; then
    result="FINDING (exit $rc): input in $findings/, log in $run/log"
  fi
  printf '%-20s %10s runs %7s/s  corpus %5s files  cov %6s  %s\n' "$t" "${runs:-?}" "${rate:-?}" "$files" \
    "${cov:-?}" "$result" >"$run.result"
  [ "$rc" -eq 0 ]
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
    ASAN_OPTIONS=${ASAN_OPTIONS:-$asan_options} UBSAN_OPTIONS=${UBSAN_OPTIONS:-$ubsan_options} \
      run_tests build-asan ;;
  fuzz)
    seconds=${2:-30}
    install_deps "${fuzz_packages[@]}"
    build build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DLUCID_FUZZ=ON
    targets=()
    for f in build-fuzz/fuzz/*.seeds; do targets+=("$(basename "$f" .seeds)"); done
    rm -rf build-fuzz/fuzz-run && mkdir -p build-fuzz/fuzz-run
    failed=0
    for t in "${targets[@]}"; do  # two at a time: one a core
      fuzz_one "$t" "$seconds" &
      while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n || failed=1; done
    done
    while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || failed=1; done
    for t in "${targets[@]}"; do
      cat "build-fuzz/fuzz-run/$t.result" 2>/dev/null || { echo "$t: no result (log: build-fuzz/fuzz-run/$t/log)"; failed=1; }
    done
    grep -q FINDING build-fuzz/fuzz-run/*.result && failed=1
    exit $failed ;;
  *)
    echo "usage: bash tools/dev.sh showcase|test|sanitize|fuzz [SECONDS]|deps" >&2
    exit 2 ;;
esac

#!/usr/bin/env bash
# The one command behind docs/ACCURACY.md and docs/PERFORMANCE.md (issue #6):
# builds Lucid (RelWithDebInfo), runs every Google Benchmark program into
# JSON, then lucid-report, which measures the accuracy and trade sections
# itself, reads the JSON, and writes both documents and their charts.
#
#   tools/make_docs.sh [BUILD_DIR]          BUILD_DIR defaults to build
#
# Environment: LUCID_DOCS_REPETITIONS (default 5: timings are medians of
# that many repetitions), LUCID_DOCS_MIN_TIME (Google Benchmark's minimum
# seconds per repetition, default 0.2: five short repetitions give a
# steadier median than one long run), LUCID_DOCS_OUT (default docs),
# LUCID_DOCS_JOBS (build parallelism, default: all cores). About 15 minutes on a shared
# 2-core machine with an up-to-date build; docs/PERFORMANCE.md states the
# machine and its load.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build}
repetitions=${LUCID_DOCS_REPETITIONS:-5}
min_time=${LUCID_DOCS_MIN_TIME:-0.2}
out=${LUCID_DOCS_OUT:-docs}
jobs=${LUCID_DOCS_JOBS:-$(nproc)}
case "$repetitions" in '' | *[!0-9]*) echo "make_docs.sh: LUCID_DOCS_REPETITIONS must be a number" >&2; exit 1 ;; esac

started=$SECONDS
step() { echo "make_docs.sh: $* ($((SECONDS - started)) s so far)"; }

# Timings need an optimised build without sanitizers, whatever the build
# directory was configured with before.
generator=()
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLUCID_SANITIZE=OFF \
  -DLUCID_BUILD_TESTS=ON -DLUCID_BUILD_BENCHMARKS=ON >/dev/null

# Every bench program the build defines, the known ones and any later one.
targets=$(cmake --build "$build" --target help | sed -n 's/^\(bench_[A-Za-z0-9_]*\):.*/\1/p' | sort -u)
[ -n "$targets" ] || { echo "make_docs.sh: the build defines no bench_* programs" >&2; exit 1; }
step "building lucid-report and" $targets
cmake --build "$build" --target lucid-report $targets -j "$jobs"

json="$build/bench-json"
rm -rf "$json"
mkdir -p "$json"
# A program that fails leaves <program>.failed (the reason) instead of its
# JSON: the documents say so, and this script exits with 1 at the end.
failed=()
for program in $targets; do
  step "running $program"
  exe=$(find "$build" -type f -perm -u+x -name "$program" -print -quit)
  [ -n "$exe" ] || { echo "make_docs.sh: $program was built but is not in $build" >&2; exit 1; }
  # The context entry records min_time in the JSON, for the document.
  status=0
  "$exe" --benchmark_repetitions="$repetitions" --benchmark_min_time="$min_time" \
    --benchmark_context=min_time="$min_time" \
    --benchmark_out="$json/$program.json" --benchmark_out_format=json \
    --benchmark_report_aggregates_only=true >"$json/$program.log" 2>&1 || status=$?
  if [ "$status" -ne 0 ]; then
    reason="exit status $status"
    if [ "$status" -gt 128 ]; then
      reason="killed by signal SIG$(kill -l $((status - 128)) 2>/dev/null || echo $((status - 128)))"
    fi
    echo "$reason" >"$json/$program.failed"
    rm -f "$json/$program.json"
    echo "make_docs.sh: $program failed ($reason); its output is in $json/$program.log" >&2
    failed+=("$program")
  fi
done

step "running lucid-report"
"$build/tools/lucid-report" --repetitions "$repetitions" --bench-json "$json" --out-dir "$out"
step "done: $out/ACCURACY.md, $out/PERFORMANCE.md, $out/images/"
if [ ${#failed[@]} -gt 0 ]; then
  echo "make_docs.sh: the documents say that these failed: ${failed[*]}" >&2
  exit 1
fi

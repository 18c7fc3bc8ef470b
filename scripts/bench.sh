#!/usr/bin/env bash
# Builds every Google Benchmark program (bench/) in build/bench (Release) and
# runs each with 5 repetitions, aggregates only; results go to out/bench/ as
# <program>.json (Google Benchmark's JSON) and <program>.txt (the console table).
#   scripts/bench.sh [benchmark filter regex]
#   BENCH_BUILD_DIR=build-x scripts/bench.sh   # reuse an existing Release build directory
#   BENCH_PROGRAMS="bench_ring bench_study" scripts/bench.sh   # only these programs
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BENCH_BUILD_DIR:-build/bench}
out=out/bench
filter="${1:-.}"
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DKNEERING_BUILD_TESTS=OFF -DKNEERING_BUILD_BENCH=ON >/dev/null
# Every executable target named bench_* (bench/CMakeLists.txt), nothing else.
programs=${BENCH_PROGRAMS:-$(ninja -C "$build" -t targets all | sed -n 's/^\(bench_[A-Za-z0-9_]*\): phony$/\1/p' | sort -u)}
cmake --build "$build" -j "$(nproc)" --target $programs
mkdir -p "$out"
for p in $programs; do
  echo "== $p" >&2
  "$build/bench/$p" --benchmark_filter="$filter" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_out="$out/$p.json" \
    --benchmark_out_format=json | tee "$out/$p.txt"
done
echo "results in $(pwd)/$out" >&2

#!/usr/bin/env bash
# The table of docs/BENCHMARKS.md "Third session": two builds side by side in
# one run (the grid and the CLI alternating between them, three times), each
# with the benchmarks of issue 28 but fea (ccx's time, which the solver does
# not change).
#   bench/issue28_compare.sh BEFORE AFTER > table.txt
# BEFORE, AFTER: build directories (with bench/ and app/cli/), e.g. a build of
# the previous commit and build/release.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: bench/issue28_compare.sh BEFORE_BUILD AFTER_BUILD" >&2; exit 2; }
f='--benchmark_counters_tabular=false'
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
date -u; uptime
for _ in 1 2 3; do
  for b in "$1" "$2"; do
    echo "== $b grid"; "$b/bench/bench_design" $f --benchmark_filter='BM_DesignGrid1120/0/0' | grep BM_
  done
done
for b in "$1" "$2"; do
  echo "== $b map"; xvfb-run -a "$b/bench/bench_gui_map" $f | grep BM_Map280
done
for b in "$1" "$2"; do
  echo "== $b ring"
  "$b/bench/bench_ring" $f --benchmark_filter='BM_RingSweep0to120/example:1/fd:1|BM_PeerSweep0to120/example:1' \
    --benchmark_repetitions=3 | grep -E "median|mean"
done
for b in "$1" "$2"; do
  echo "== $b signoff"; "$b/bench/bench_design" $f --benchmark_filter='BM_SignOff192' --benchmark_repetitions=3 | grep BM_
done
for _ in 1 2 3; do
  for b in "$1" "$2"; do
    for maps in --no-maps ""; do
      rm -rf "$out/x"
      /usr/bin/time -f "$b explore $maps: %e s wall, %U s user" \
        "$b/app/cli/kneering-cli" explore --theta-deg 0:120:2 $maps --out "$out/x" 2>&1 | tail -2
    done
  done
done
date -u; uptime

#!/usr/bin/env bash
# kneering quick start.
#   ./run.sh        install missing packages, build, start the GUI
#                   (no display: render the figure set headless and say where)
#   ./run.sh test   same setup, then the whole test suite (release + ASan/UBSan core
#                   + a few seconds of each fuzzer)
#   ./run.sh fuzz [S]  build the libFuzzer harnesses (clang) in build/fuzz, run each S s (default 60)
#   ./run.sh format    apply clang-format (the test run checks it)
#   ./run.sh tidy      clang-tidy on every translation unit (the test run: core/ and ui/state)
set -euo pipefail
cd "$(dirname "$0")"
mode="${1:-run}"
case "$mode" in run|test|fuzz|format|tidy) ;; *) echo "usage: ./run.sh [test | fuzz [SECONDS] | format | tidy]" >&2; exit 2 ;; esac

./scripts/install-deps.sh
jobs="$(nproc)"
if [ "$mode" = format ]; then
  exec ./scripts/check-format.sh --fix
fi

build() {  # build PRESET
  [ -f "build/$1/CMakeCache.txt" ] || cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
}

fuzz() {  # SECONDS: tests/fuzz's harnesses, each for SECONDS on its corpus
  CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKNEERING_BUILD_FUZZ=ON \
    -DKNEERING_BUILD_APPS=OFF -DKNEERING_BUILD_TESTS=OFF -DKNEERING_BUILD_BENCH=OFF \
    -DKNEERING_FUZZ_SMOKE_SECONDS="$1" >/dev/null
  cmake --build build/fuzz -j "$jobs"
  ctest --test-dir build/fuzz -L fuzz --output-on-failure
}
if [ "$mode" = fuzz ]; then
  fuzz "${2:-60}"
  exit 0
fi

build release
bin=build/release/app

if [ "$mode" = tidy ]; then
  exec ./scripts/run-tidy.sh all
fi

if [ "$mode" = test ]; then
  ./scripts/check-format.sh
  ./scripts/run-tidy.sh
  ctest --preset release -j "$jobs"
  build asan
  ctest --preset asan -j "$jobs"
  fuzz 3
  exit 0
fi

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$bin/gui/kneering" ]; then
  exec "$bin/gui/kneering"
fi
out="out/figures"
"$bin/cli/kneering-cli" figures --out "$out"
echo "No display: the figure set was rendered headless to $(pwd)/$out"

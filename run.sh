#!/usr/bin/env bash
# kneering quick start.
#   ./run.sh        install missing packages, build, start the GUI
#                   (no display: render the figure set headless and say where)
#   ./run.sh test   same setup, then the whole test suite (release + ASan/UBSan core)
set -euo pipefail
cd "$(dirname "$0")"
mode="${1:-run}"
case "$mode" in run|test) ;; *) echo "usage: ./run.sh [test]" >&2; exit 2 ;; esac

./scripts/install-deps.sh
jobs="$(nproc)"

build() {  # build PRESET
  [ -f "build/$1/CMakeCache.txt" ] || cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$jobs"
}

build release
bin=build/release/app

if [ "$mode" = test ]; then
  ctest --preset release -j "$jobs"
  build asan
  ctest --preset asan -j "$jobs"
  exit 0
fi

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$bin/gui/kneering" ]; then
  exec "$bin/gui/kneering"
fi
out="out/figures"
"$bin/cli/kneering-cli" figures --out "$out"
echo "No display: the figure set was rendered headless to $(pwd)/$out"

#!/usr/bin/env bash
# clang-tidy of the committed .clang-tidy (warnings are errors) on the release build's
# compile_commands.json.
#   scripts/run-tidy.sh        core/ and ui/state (no Qt or VTK headers: about a minute)
#   scripts/run-tidy.sh all    every translation unit of the project (./run.sh tidy)
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/release
[ -f "$db/compile_commands.json" ] || { echo "run-tidy: no $db/compile_commands.json (build first)" >&2; exit 1; }
tidy="$(command -v clang-tidy-14 || command -v clang-tidy)"
if [ "${1:-}" = "all" ]; then
  mapfile -t files < <(git ls-files 'core/*.cpp' 'ui/*.cpp' 'app/*.cpp')
else
  mapfile -t files < <(git ls-files 'core/*.cpp' 'ui/state/*.cpp')
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$db" --quiet >"$log" 2>/dev/null; then
  echo "run-tidy: ${#files[@]} files, no warnings"
else
  grep -E "(warning|error):" "$log" >&2 || cat "$log" >&2
  echo "run-tidy: clang-tidy found problems in ${#files[@]} files (above)" >&2
  exit 1
fi

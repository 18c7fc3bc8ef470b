#!/usr/bin/env bash
# The CPU cost of explore --shard K/N against one unsharded run (docs/CLI.md
# "explore --shard"): user + system CPU seconds of the processes, each with
# --jobs 1, measured by /usr/bin/time. CPU time, not wall time, so that a
# loaded machine changes the ratio little.
#   bench/shard_cpu.sh [KNEERING_CLI] [N...]     (default: build/release/app/cli/kneering-cli, N = 4 16)
set -euo pipefail
CLI=${1:-build/release/app/cli/kneering-cli}
shift || true
COUNTS=("${@:-4 16}")
GRID=(--material steel,titanium,aluminum,delrin --aspect 1:20:1 --h-mm 0.2:1.5:0.1 --no-maps --jobs 1)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

cpu() {  # the command's user + system CPU seconds
  /usr/bin/time -f "%U %S" -o "$WORK/t" "$@" >/dev/null
  awk '{print $1 + $2}' "$WORK/t"
}

one=$(cpu "$CLI" explore "${GRID[@]}" --out "$WORK/whole")
echo "unsharded: ${one} s CPU"
for n in ${COUNTS[@]}; do
  total=0
  for k in $(seq 0 $((n - 1))); do
    t=$(cpu "$CLI" explore "${GRID[@]}" --shard "$k/$n" --out "$WORK/s$n-$k")
    total=$(awk -v a="$total" -v b="$t" 'BEGIN{print a + b}')
  done
  echo "N=$n: ${total} s CPU, ratio $(awk -v a="$total" -v b="$one" 'BEGIN{printf "%.3f", a / b}')"
done

#!/usr/bin/env bash
# Runs all 21 goals of the seven task sets with `btgc run` in the Simbody world (hand-written
# models) and prints one line per goal: the result, the run's last timeline line and the wall
# time. Exit 0 only if every goal succeeds. (The test suite runs Blocks, Cover, Storage, Tidy
# Home and Cook Meal; this is the full set, Pour and Handover included.)
# Usage: bench/sim/all_goals.sh [BUILD_DIR]   (default: build)
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
btgc="${1:-$root/build}/btgc"
failed=0
for set in blocks cover pour handover storage tidy_home cook_meal; do
  for task in easy medium hard; do
    start=$(date +%s%N)
    out=$("$btgc" run "$root/examples/$set.btg" --task "$task" 2>&1)
    code=$?
    wall=$(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { print (b - a) / 1e9 }')
    status=$([[ $code == 0 ]] && echo SUCCESS || echo "FAILED (exit $code)")
    [[ $code == 0 ]] || failed=1
    printf '%-10s %-7s %-18s %6.1f s wall   %s\n' "$set" "$task" "$status" "$wall" \
      "$(echo "$out" | grep -v '^\s*$' | tail -1)"
  done
done
exit $failed

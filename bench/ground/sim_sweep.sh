#!/usr/bin/env bash
# Grounds task sets in the Simbody world and runs every goal of each grounded system: the
# issue's done-when in one command. Per input (set_variant.btg): `btgc ground` with a seed and
# a wall-time budget, then `btgc run --system DIR/system.json --task T` for easy, medium, hard.
# Prints one line per input (result, trials, wall time) and one per goal; exit 0 only if every
# input grounds complete and consistent and every goal succeeds.
# Usage: bench/ground/sim_sweep.sh [--sets blocks,cover] [--inputs holes,bare,defects]
#                                  [--seed N] [--budget SECONDS] [--jobs N] [--out DIR]
# BUILD=dir selects the build directory (default: build).
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
btgc="${BUILD:-$root/build}/btgc"
sets="blocks,cover,pour,handover,storage,tidy_home,cook_meal"
inputs="holes"
seed=1 budget=900 jobs=2 out="$root/build/sim_sweep"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sets) sets="$2"; shift 2 ;;
    --inputs) inputs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --budget) budget="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--sets a,b] [--inputs holes,bare,defects] [--seed N] [--budget S] [--jobs N] [--out DIR]" >&2; exit 2 ;;
  esac
done
seconds() { awk -v a="$1" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }'; }
failed=0
for input in ${inputs//,/ }; do
  for set in ${sets//,/ }; do
    file="$root/examples/${set}_${input}.btg"
    [[ -f "$file" ]] || { printf '%-22s (no such input)\n' "${set}_${input}"; continue; }
    dir="$out/${set}_${input}"
    mkdir -p "$out"
    start=$(date +%s%N)
    "$btgc" ground "$file" -o "$dir" --fresh --seed "$seed" --budget "$budget" --jobs "$jobs" \
      --no-timings > "$dir.report.txt" 2>&1
    code=$?
    wall=$(seconds "$start")
    verdict=$(head -1 "$dir.report.txt" | sed 's/^grounded [a-z_]*: //')
    trials=$(grep -m1 -o 'trials: [0-9]*' "$dir.report.txt" | grep -o '[0-9]*')
    printf '%-22s %-28s %5s trials %7s s wall\n' "${set}_${input}" "$verdict" "${trials:-?}" "$wall"
    if [[ $code != 0 ]]; then failed=1; continue; fi
    for task in easy medium hard; do
      start=$(date +%s%N)
      run=$("$btgc" run --system "$dir/system.json" --task "$task" 2>&1)
      rc=$?
      [[ $rc == 0 ]] || failed=1
      printf '  %-8s %-18s %6s s wall   %s\n' "$task" \
        "$([[ $rc == 0 ]] && echo SUCCESS || echo "FAILED (exit $rc)")" "$(seconds "$start")" \
        "$(echo "$run" | grep -v '^\s*$' | tail -1)"
    done
  done
done
exit $failed

#!/usr/bin/env bash
# Planner benchmark in one command: builds btgc_bench_plan (Release) and runs every section.
#   bench/plan/run.sh [--baseline] [--only a|b|c|d] [--max-seconds S] [--filter TEXT]
#   BUILD=dir for another build directory. --baseline adds the previous search's times and
#   checks that it expands exactly what the current one does.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${BUILD:-$root/build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target btgc_bench_plan -j"${JOBS:-2}" >/dev/null
"$build/bench/plan/btgc_bench_plan" "$@"

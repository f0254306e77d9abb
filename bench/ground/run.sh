#!/usr/bin/env bash
# The paper's grounding experiments, one command each (averaged over 10 seeds by default):
#   bench/ground/run.sh table1 [--world symbolic|sim] [--seeds N] [--sets cover,blocks] [--inputs holes,bare,defects]
#   bench/ground/run.sh table2 [--seeds N]
#   bench/ground/run.sh table3 [--world symbolic|sim] [--seeds N]
# BUILD=dir selects another build directory; JOBS the build's parallelism.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${BUILD:-$root/build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target btgc_bench_ground -j"${JOBS:-2}" >/dev/null
"$build/bench/ground/btgc_bench_ground" "$@"

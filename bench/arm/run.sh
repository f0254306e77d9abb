#!/usr/bin/env bash
# Builds and runs the arm benchmark: IK solve times (cold and warm-started), straight-line
# planning time, and the wall time / real-time factor of one pick-and-place trial
# (top_grasp then place_on from the stdlib, through the policy runner, in the Simbody world).
# Usage: bench/arm/run.sh [BUILD_DIR]   (default: build-bench)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build-bench}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target btgc_arm_bench -j2 > /dev/null
"$build/bench/arm/btgc_arm_bench"

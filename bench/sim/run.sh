#!/usr/bin/env bash
# Builds and runs the simulation benchmark: real-time factors of a tabletop Panda scene with the
# arm moving, of the contact-only scene at rest, of one scripted pick-and-place trial, and of the
# household worlds (a cabinet door, two arms lifting a crate, pouring).
# Usage: bench/sim/run.sh [BUILD_DIR]   (default: build-bench)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build-bench}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target btgc_sim_bench -j2 > /dev/null
"$build/bench/sim/btgc_sim_bench"

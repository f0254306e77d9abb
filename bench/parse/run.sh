#!/usr/bin/env bash
# Parse/check benchmark in one command: builds btgc_bench_parse, generates a synthetic domain
# (2,000 predicates, 5,000 actions, ~50,000 lines) into the build tree and times it; then the
# same with 5,000 misspelled predicate names (5,000 errors, each with a did-you-mean search).
#   bench/parse/run.sh [--repeat N]        BUILD=dir to use another build directory
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${BUILD:-$root/build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target btgc_bench_parse btgc -j"${JOBS:-2}" >/dev/null
domain="$build/bench/parse/synthetic.btg"
python3 "$root/bench/parse/gen_domain.py" "$domain"
"$build/bench/parse/btgc_bench_parse" "$domain" "$@"
# The same file through the CLI, as a user runs it (wall time of the whole process).
TIMEFORMAT="btgc check     %R s wall (the whole CLI process)"
time "$build/btgc" check "$domain"
# Did-you-mean at scale: the same domain plus 5,000 actions that each misspell a predicate.
echo
unknown="$build/bench/parse/synthetic_unknown.btg"
python3 "$root/bench/parse/gen_domain.py" "$unknown" --unknown 5000
"$build/bench/parse/btgc_bench_parse" "$unknown" --repeat 1 --errors 5000

#!/usr/bin/env bash
# Regenerates the expectations of every golden test in place (or of the tests/folders given),
# from what btgc prints now. Review the result with `git diff tests/golden` before committing.
#   tests/golden/update.sh                       all tests
#   tests/golden/update.sh tests/golden/lint     one folder
#   BUILD=build-foo tests/golden/update.sh       another build directory (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${BUILD:-$root/build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" --target btgc_golden_test -j"${JOBS:-2}" >/dev/null
if [[ $# -eq 0 ]]; then set -- "$root/tests/golden"; fi
exec "$build/tests/btgc_golden_test" --update "$@"

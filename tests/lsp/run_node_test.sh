#!/bin/sh
# Runs one of the npm-based tests: run_node_test.sh NODE_DIR TEST.js
#   NODE_DIR  where the test dependencies are installed (in the build tree); `npm ci` runs there
#             only when node_modules is missing or package-lock.json changed (the network
#             reaches the npm registry). Concurrent tests share it under a lock.
# Skips (exit 77, which ctest reports as skipped) only when node is not installed at all;
# scripts/setup.sh installs nodejs and npm where they are missing, so CI really runs them.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
node_dir=$1
shift
if ! command -v node >/dev/null 2>&1; then
  echo "SKIPPED: node is not installed (bash scripts/setup.sh installs nodejs and npm)"
  exit 77
fi
mkdir -p "$node_dir"
(
  flock 9
  if [ ! -d "$node_dir/node_modules" ] || ! cmp -s "$here/package-lock.json" "$node_dir/package-lock.json"; then
    cp "$here/package.json" "$here/package-lock.json" "$node_dir/"
    (cd "$node_dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
) 9>"$node_dir/.install-lock"
NODE_PATH="$node_dir/node_modules" exec node "$@"

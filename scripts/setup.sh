#!/usr/bin/env bash
# Installs the Debian packages btgc needs (only the missing ones). Safe to run repeatedly.
set -euo pipefail
packages=(
  build-essential cmake ccache pkg-config
  antlr4 libantlr4-runtime-dev uuid-dev
  libeigen3-dev libsimbody-dev liburdfdom-dev
  libcli11-dev doctest-dev nlohmann-json3-dev libcpp-httplib-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The editor tests (tests/lsp) run node and npm; they may come from elsewhere than Debian.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

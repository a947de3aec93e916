#!/bin/sh
# Installs every Debian 12 package ezskiros needs to build and test; skips what is present.
# Run as root or with sudo available. Usage: scripts/install-deps.sh [--sim] (the default installs all).
set -eu

PACKAGES="build-essential cmake ninja-build pkg-config g++ clang clangd clang-format libclang-rt-14-dev
libboost-dev libxml2-dev libserd-dev doctest-dev nlohmann-json3-dev libbenchmark-dev libcli11-dev
libeigen3-dev libode-dev libompl-dev liburdfdom-dev libyaml-cpp-dev libassimp-dev libqhull-dev
libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
bc time gnuplot-nox
chromium chromium-driver"

# The viewer's build bundles three.js with npm; a Node.js from elsewhere (nodesource) brings its own npm, and
# Debian's npm package would conflict with it: ask for Debian's only when there is no npm at all.
if ! command -v npm > /dev/null 2>&1; then
  PACKAGES="$PACKAGES nodejs npm"
fi

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-deps: all packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
echo "install-deps: installing$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing

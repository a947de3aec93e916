#!/bin/sh
# The main job, from a fresh clone: install what is missing, build, and run the demo (pick the cup from one
# table spot and place it on the other, past the wall, in the simulated workcell), writing its record.
set -eu
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEZS_BUILD_TESTS=OFF
cmake --build build --parallel 2
build/skills/app/ezskiros demo --record build/demo-record.json

#!/bin/sh
# The README's and docs/viewer.md's pictures, made by the project's own commands: the demo and its record, the
# replay page, the browser test's screenshot at the grasp, and the record's plots. Needs the build of
# scripts/main.sh (or any build with the viewer) in build/.
set -eu
cd "$(dirname "$0")/.."
cmake --build build --parallel 2 > /dev/null
build/skills/app/ezskiros demo --quiet --record build/demo-record.json
node tests/viewer/viewer_grasp.mjs build/demo-record.html docs/viewer-grasp.png
build/skills/app/ezskiros plot build/demo-record.json --out-dir docs

#!/bin/sh
# The main job, from a fresh clone: install what is missing, build, and run it. For now the main job is
# generating the project's ontology into C++ and compiling the project; `ezskiros demo` joins it when the
# end-to-end issue lands.
set -eu
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEZS_BUILD_TESTS=OFF
cmake --build build --parallel 2
echo "main: generated $(ls build/ontologies/ezskiros_onto/include/ezskiros/onto/*.hpp) and built build/skills/app/ezskiros"

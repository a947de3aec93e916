#!/bin/sh
# The whole test suite, from a fresh clone: install what is missing, build with tests, run ctest.
set -eu
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build-test -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEZS_BUILD_TESTS=ON
cmake --build build-test --parallel 2
ctest --test-dir build-test --output-on-failure --parallel 2

#!/bin/sh
# The whole test suite, from a fresh clone: install what is missing; build with g++ and run every test; build
# with clang++ (warnings are errors there too) and run its tests; build with AddressSanitizer and
# UndefinedBehaviorSanitizer and run the tests again (a sanitizer report fails the test); a 30-second smoke run
# of each fuzz target.
set -eu
cd "$(dirname "$0")/.."
scripts/install-deps.sh
run() {  # run <build dir> <description> <cmake args...>
  dir=$1
  shift
  echo "== $1"
  shift
  cmake -S . -B "$dir" -G Ninja -DEZS_BUILD_TESTS=ON "$@" > /dev/null
  cmake --build "$dir" --parallel 2
  ctest --test-dir "$dir" --output-on-failure --parallel 2 $CTEST_EXTRA
}
# The browser test of the viewer skips where Chromium is missing; here it was just installed, so it must run.
export EZS_REQUIRE_BROWSER=1
CTEST_EXTRA=""
run build-test "g++, RelWithDebInfo: every test" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=g++
# The compile-time tests already ran under both compilers; here clang++ builds and runs the rest.
CTEST_EXTRA="-LE compile"
run build-test-clang "clang++: the run-time tests" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run build-test-asan "g++ with ASan + UBSan: the run-time tests" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=g++ -DEZS_SANITIZE=ON
echo "== fuzz smoke: 30 s per target"
scripts/fuzz.sh 30

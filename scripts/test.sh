#!/bin/sh
# The whole test suite, from a fresh clone: install what is missing; build with g++ and run every test; build
# with clang++ (warnings are errors there too) under AddressSanitizer and UndefinedBehaviorSanitizer and run the
# run-time tests again (a sanitizer report fails the test); a 30-second smoke run of each fuzz target, built in
# that same clang++ tree.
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
# The compile-time tests already ran under both compilers; here clang++ builds and runs the rest. One tree does
# the sanitizers and the fuzz targets: EZS_BUILD_FUZZ instruments every target with ASan + UBSan (and libFuzzer's
# coverage counters, which the tests never read), so the run-time tests run sanitized, optimized as they ship,
# and the fuzz targets link against the libraries already built; a separate sanitizer build and a separate fuzz
# build were two more builds of everything.
CTEST_EXTRA="-LE compile"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run build-test-clang "clang++ with ASan + UBSan: the run-time tests" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DEZS_BUILD_FUZZ=ON
echo "== fuzz smoke: 30 s per target"
EZS_FUZZ_BUILD=build-test-clang scripts/fuzz.sh 30

#!/bin/sh
# The compile-time cost of the checks: K skills x M conditions, g++ and clang++ -fsyntax-only, with the
# checks and with EZS_NO_CHECKS, best of R runs each, side by side. Usage: dsl_overhead.sh BUILD_DIR [K M R]
set -eu
BUILD=${1:-build}
K=${2:-20}
M=${3:-10}
R=${4:-7}
here=$(dirname "$0")
src=$(mktemp --suffix=.cpp)
trap 'rm -f "$src"' EXIT
"$here/make_skills.sh" "$K" "$M" > "$src"
inc="-I$here/../../include -I$BUILD/ontologies/ezskiros_onto/include"
best() {
  for _ in $(seq "$R"); do /usr/bin/time -f "%e %M" "$@" 2>&1 >/dev/null | tail -1; done | sort -n | head -1
}
printf "%-8s %-10s %-10s %-8s %-10s\n" compiler checked_s baseline_s ratio peak_MB
for cxx in g++ clang++; do
  c=$(best $cxx -std=c++20 -fsyntax-only $inc "$src")
  b=$(best $cxx -std=c++20 -fsyntax-only -DEZS_NO_CHECKS $inc "$src")
  ct=${c% *}; bt=${b% *}; cm=${c#* }
  printf "%-8s %-10s %-10s %-8s %-10s\n" "$cxx" "$ct" "$bt" "$(echo "scale=2; $ct / $bt" | bc)" "$((cm / 1024))"
done

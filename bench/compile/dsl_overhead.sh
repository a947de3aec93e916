#!/bin/sh
# The compile-time cost of the checks, g++ and clang++ -fsyntax-only, with the checks and with EZS_NO_CHECKS,
# the median of R runs with its range each, side by side: K skills x M conditions, and a compound skill of T children.
# Usage: dsl_overhead.sh BUILD_DIR [K M R T]
set -eu
BUILD=${1:-build}
K=${2:-20}
M=${3:-10}
R=${4:-7}
T=${5:-50}
here=$(dirname "$0")
src=$(mktemp --suffix=.cpp)
tree=$(mktemp --suffix=.cpp)
work=$(mktemp -d)
trap 'rm -f "$src" "$tree"; rm -rf "$work"' EXIT
"$here/make_skills.sh" "$K" "$M" > "$src"
"$here/make_tree.sh" "$T" > "$tree"
inc="-I$here/../../include -I$BUILD/ontologies/ezskiros_onto/include"
. "$here/timing.sh"
printf "%-22s %-8s %-22s %-22s %-8s %-10s\n" case compiler checked_s baseline_s ratio peak_MB
for case in "skills_${K}x${M}:$src" "tree_${T}_children:$tree"; do
  file=${case#*:}
  for cxx in g++ clang++; do
    c=$(best $cxx -std=c++20 -fsyntax-only $inc "$file")
    b=$(best $cxx -std=c++20 -fsyntax-only -DEZS_NO_CHECKS $inc "$file")
    ct=$(t "$c"); bt=$(t "$b"); cm=$(mem "$c")
    printf "%-22s %-8s %-22s %-22s %-8s %-10s\n" "${case%%:*}" "$cxx" "$(spread "$c")" "$(spread "$b")" "$(echo "scale=2; $ct / $bt" | bc)" "$((cm / 1024))"
  done
done

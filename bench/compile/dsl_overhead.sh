#!/bin/sh
# The compile-time cost of the checks, g++ and clang++ -fsyntax-only, with the checks and with EZS_NO_CHECKS,
# the median of R runs with its range each, side by side: K skills x M conditions, and a compound skill of T children.
# Each also with the skills' records built (registered.sh), as a program that runs them builds them.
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
. "$here/registered_row.sh"
registered_header
for case in "skills_${K}x${M}:$src" "tree_${T}_children:$tree"; do
  for cxx in g++ clang++; do registered_row "${case%%:*}" "$cxx" "${case#*:}" $inc; done
done

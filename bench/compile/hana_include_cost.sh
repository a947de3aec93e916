#!/bin/sh
# What including the Boost.Hana headers ezs::launch uses costs (g++ and clang++ -fsyntax-only, the median of R runs),
# against an empty file and against the skill library's whole check (bench/compile/skill_library.cpp): the
# reason Hana stays out of the DSL headers every skill includes. Usage: hana_include_cost.sh [BUILD_DIR] [R]
set -eu
BUILD=${1:-build}
R=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/timing.sh"
: > "$work/empty.cpp"
for h in concat contains filter not tuple type unpack; do echo "#include <boost/hana/$h.hpp>"; done > "$work/hana.cpp"
inc="-I$here/../../include -I$here/../../skills/library/include -I$BUILD/ontologies/ezskiros_onto/include"
printf "%-10s %-12s %-12s %-14s\n" compiler empty_s hana_s skill_library_s
for cxx in g++ clang++; do
  e=$(best $cxx -std=c++20 -fsyntax-only "$work/empty.cpp")
  h=$(best $cxx -std=c++20 -fsyntax-only "$work/hana.cpp")
  l=$(best $cxx -std=c++20 -fsyntax-only $inc "$here/skill_library.cpp")
  printf "%-10s %-12s %-12s %-14s\n" "$cxx" "$(t "$e")" "$(t "$h")" "$(t "$l")"
done

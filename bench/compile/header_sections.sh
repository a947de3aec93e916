#!/bin/sh
# Where a generated header's compile time goes: the synthetic ontology of N classes (make_ontology.sh) generated,
# then g++ and clang++ -fsyntax-only of the DSL alone and of the header cut after each of its sections (the
# "// ---- ... ----" lines ezskiros-gen writes), the median of R runs. Each row is the DSL plus the header up to
# and including that section; "+" is what the section adds. SOURCE_DIR is the tree whose DSL headers are
# included (the one BUILD_DIR was built from), so an earlier revision can be measured from its own worktree.
# Usage: header_sections.sh BUILD_DIR R N [SOURCE_DIR]
set -eu
BUILD=$1
R=$2
N=$3
here=$(cd "$(dirname "$0")" && pwd)
SOURCE=${4:-$here/../..}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/timing.sh"
mkdir -p "$work/inc/ezskiros/onto"
"$here/make_ontology.sh" "$N" > "$work/syn.ttl"
"$BUILD/skills/app/ezskiros-gen" --owl "$work/syn.ttl" --out "$work/full" --name synthetic --quiet
header=$work/full/synthetic.hpp
# A prefix of the header up to the line before MARKER (the whole header when MARKER is empty).
cut_before() {
  if [ -z "$1" ]; then cat "$header"; else awk -v m="$1" '$0 == m { exit } { print }' "$header"; fi
}
# The same prefix without the object properties' free-call constructors (from the defaulted constructor to the
# end of the constructor template), to show what they cost.
no_free_calls() {
  awk '/^  constexpr [A-Za-z0-9_]+\(\) = default;$/ { skip = 1 } !skip { print } skip && /^      : ::ezs::object_property\(/ { skip = 0 }'
}
printf "%-50s %-8s %-22s %-8s\n" "N = $N: up to" compiler "median [min-max] (s)" "+ (s)"
for cxx in g++ clang++; do
  prev=
  for section in "the DSL alone:" "the classes:// ---- properties ----" \
      "the properties without free-call constructors:// ---- relation surface ----" \
      "the properties:// ---- relation surface ----" "the relation surface (whole header):"; do
    name=${section%%:*}
    marker=${section#*:}
    # A header from before the section lines: only the whole of it is measured.
    if [ -n "$marker" ] && ! grep -qxF -- "$marker" "$header"; then continue; fi
    if [ "$name" = "the DSL alone" ]; then
      echo '#include <ezskiros/ezskiros.hpp>' > "$work/tu.cpp"
    else
      case $name in
        *without*) cut_before "$marker" | no_free_calls ;;
        *) cut_before "$marker" ;;
      esac > "$work/inc/ezskiros/onto/synthetic.hpp"
      printf '#include <ezskiros/ezskiros.hpp>\n#include <ezskiros/onto/synthetic.hpp>\n' > "$work/tu.cpp"
    fi
    r=$(best "$cxx" -std=c++20 -fsyntax-only "-I$SOURCE/include" "-I$work/inc" "$work/tu.cpp")
    add=-
    [ -n "$prev" ] && add=$(echo "$(t "$r") $prev" | awk '{ printf "%.2f", $1 - $2 }')
    printf "%-50s %-8s %-22s %-8s\n" "$name" "$cxx" "$(spread "$r")" "$add"
    # Each row adds to the one before, except the variant without constructors: the next row adds to the classes.
    case $name in *without*) ;; *) prev=$(t "$r") ;; esac
  done
done

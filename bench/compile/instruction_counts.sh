#!/bin/sh
# What a DSL change costs the compiler, without the noise of wall-clock time on a shared machine: the
# instructions g++ and clang++ execute (valgrind --tool=callgrind, every child process counted) for
# -fsyntax-only of the skill library (skill_library.cpp) and of a compound skill of 50 children (make_tree.sh),
# checked and EZS_NO_CHECKS, for an earlier revision and the working tree. The counts are deterministic, so a
# difference of 1% is a difference. The DSL headers and the library's come from each revision; the generated
# ontology header from BUILD_DIR. Slow (about a minute per compilation): for comparing revisions, not for CI.
# Usage: instruction_counts.sh OLD_REV [BUILD_DIR]   (needs valgrind: apt-get install valgrind)
set -eu
OLD=$1
BUILD=${2:-build}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
command -v valgrind > /dev/null || { echo "instruction_counts.sh: needs valgrind (apt-get install valgrind)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/old" "$work/new"
git -C "$root" archive "$OLD" include skills/library/include | tar -x -C "$work/old"
cp -r "$root/include" "$work/new/include"
mkdir -p "$work/new/skills/library" && cp -r "$root/skills/library/include" "$work/new/skills/library/include"
"$here/make_tree.sh" 50 > "$work/tree.cpp"
onto="$root/$BUILD/ontologies/ezskiros_onto/include"
[ -d "$onto" ] || onto="$BUILD/ontologies/ezskiros_onto/include"
count() {  # count REV CXX FILE [FLAGS]: instructions, summed over the driver and the compiler proper
  rev=$1 cxx=$2 file=$3
  shift 3
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --trace-children=yes "$cxx" -std=c++20 -fsyntax-only "$@" \
    -I"$work/$rev/include" -I"$work/$rev/skills/library/include" -I"$onto" "$file" 2>&1 |
    awk '/Collected/ { s += $4 } END { printf "%.0f\n", s }'
}
echo "old = $(git -C "$root" rev-parse --short "$OLD"), new = the working tree ($(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ', modified')); instructions, millions"
printf "%-18s %-8s %-10s %-10s %-9s %-10s %-10s %-9s %-9s %-9s\n" case compiler old new change old_base new_base change old_ratio new_ratio
for case in skill_library tree_50_children; do
  file=$here/skill_library.cpp
  [ "$case" = tree_50_children ] && file=$work/tree.cpp
  for cxx in g++ clang++; do
    oc=$(count old "$cxx" "$file"); nc=$(count new "$cxx" "$file")
    ob=$(count old "$cxx" "$file" -DEZS_NO_CHECKS); nb=$(count new "$cxx" "$file" -DEZS_NO_CHECKS)
    printf "%-18s %-8s %-10s %-10s %-9s %-10s %-10s %-9s %-9s %-9s\n" "$case" "$cxx" \
      "$((oc / 1000000))" "$((nc / 1000000))" "$(echo "scale=1; 100 * ($nc - $oc) / $oc" | bc)%" \
      "$((ob / 1000000))" "$((nb / 1000000))" "$(echo "scale=1; 100 * ($nb - $ob) / $ob" | bc)%" \
      "$(echo "scale=3; $oc / $ob" | bc)" "$(echo "scale=3; $nc / $nb" | bc)"
  done
done

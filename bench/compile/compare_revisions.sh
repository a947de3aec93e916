#!/bin/sh
# The compile-time fixed points a DSL change must not slow down, for an earlier revision and for the working
# tree, side by side in one run (each measurement alternates between the two): the skill library
# (skill_library.cpp) and a compound skill of 50 children (make_tree.sh), g++ and clang++ -fsyntax-only,
# checked and EZS_NO_CHECKS, the median of R runs. The DSL headers and the library's come from each revision; the
# generated ontology header from BUILD_DIR.
# Usage: compare_revisions.sh OLD_REV [BUILD_DIR] [R]
set -eu
OLD=$1
BUILD=${2:-build}
R=${3:-5}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/timing.sh"
mkdir -p "$work/old" "$work/new"
git -C "$root" archive "$OLD" include skills/library/include | tar -x -C "$work/old"
cp -r "$root/include" "$work/new/include"
mkdir -p "$work/new/skills/library" && cp -r "$root/skills/library/include" "$work/new/skills/library/include"
"$here/make_tree.sh" 50 > "$work/tree.cpp"
onto="-I$root/$BUILD/ontologies/ezskiros_onto/include"
[ -d "$root/$BUILD/ontologies/ezskiros_onto/include" ] || onto="-I$BUILD/ontologies/ezskiros_onto/include"
echo "old = $(git -C "$root" rev-parse --short "$OLD"), new = the working tree ($(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ', modified')); the median of $R runs, seconds"
printf "%-18s %-8s %-9s %-9s %-9s %-9s %-9s %-9s\n" case compiler old new old_base new_base old_ratio new_ratio
for case in skill_library tree_50_children; do
  for cxx in g++ clang++; do
    set --
    for rev in old new; do
      inc="-I$work/$rev/include -I$work/$rev/skills/library/include $onto"
      file=$work/tree.cpp
      [ "$case" = skill_library ] && file=$here/skill_library.cpp
      r=$(side_by_side ";-DEZS_NO_CHECKS" $cxx -std=c++20 -fsyntax-only $inc "$file")
      c=$(nth "$r" 1)
      b=$(nth "$r" 2)
      set -- "$@" "$(t "$c")" "$(t "$b")"
    done
    printf "%-18s %-8s %-9s %-9s %-9s %-9s %-9s %-9s\n" "$case" "$cxx" "$1" "$3" "$2" "$4" \
      "$(echo "scale=2; $1 / $2" | bc)" "$(echo "scale=2; $3 / $4" | bc)"
  done
done

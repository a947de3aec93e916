#!/bin/sh
# What a DSL change costs the compiler, without the noise of wall-clock time on a shared machine: the
# instructions g++ and clang++ execute (valgrind --tool=callgrind, every child process counted) for
# -fsyntax-only of the skill library (skill_library.cpp), of 20 skills of 10 conditions (make_skills.sh) and of a
# compound skill of 50 children (make_tree.sh),
# checked and EZS_NO_CHECKS, for an earlier revision and the working tree. The counts are deterministic, so a
# difference of 1% is a difference. The DSL headers and the library's come from each revision; the generated
# ontology header from BUILD_DIR, or for OLD_REV from OLD_BUILD_DIR, a build of OLD_REV, when the generated header
# changed between the two (a worktree: git worktree add /tmp/old OLD_REV, then cmake and
# `cmake --build /tmp/old/build --target ezskiros_onto_generate`). A compilation that fails stops the run: its
# count would measure how far the compiler got. Slow (about a minute per compilation): for comparing
# revisions, not for CI.
# With REGISTERED=1, a second table: the working tree's counts with each skill's record taken as a launcher's
# registry takes it (EZS_BENCH_REGISTERED, registered.sh), checked and EZS_NO_CHECKS: the checks' cost to a
# program that runs its skills (docs/benchmarks.md, "Two baselines").
# Usage: [REGISTERED=1] instruction_counts.sh OLD_REV [BUILD_DIR [OLD_BUILD_DIR]]   (needs valgrind: apt-get install valgrind)
set -eu
OLD=$1
BUILD=${2:-build}
OLD_BUILD=${3:-$BUILD}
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
"$here/make_skills.sh" 20 10 > "$work/skills.cpp"
ontology_include() {  # the generated ontology header's directory in build directory $1
  if [ -d "$root/$1/ontologies/ezskiros_onto/include" ]; then echo "$root/$1/ontologies/ezskiros_onto/include"
  else echo "$1/ontologies/ezskiros_onto/include"; fi
}
onto_new=$(ontology_include "$BUILD")
onto_old=$(ontology_include "$OLD_BUILD")
count() {  # count REV CXX FILE [FLAGS]: instructions, summed over the driver and the compiler proper
  rev=$1 cxx=$2 file=$3
  shift 3
  onto=$onto_new
  [ "$rev" = old ] && onto=$onto_old
  set -- -std=c++20 -fsyntax-only "$@" -I"$work/$rev/include" -I"$work/$rev/skills/library/include" -I"$onto" "$file"
  if ! "$cxx" "$@" > /dev/null 2> "$work/err"; then
    echo "instruction_counts.sh: $rev does not compile with $cxx, nothing measured (a changed generated header? see OLD_BUILD_DIR):" >&2
    head -5 "$work/err" >&2
    exit 1
  fi
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --trace-children=yes "$cxx" "$@" 2>&1 |
    awk '/Collected/ { s += $4 } END { printf "%.0f\n", s }'
}
echo "old = $(git -C "$root" rev-parse --short "$OLD"), new = the working tree ($(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ', modified')); instructions, millions"
printf "%-18s %-8s %-10s %-10s %-9s %-10s %-10s %-9s %-9s %-9s\n" case compiler old new change old_base new_base change old_ratio new_ratio
for case in skill_library skills_20x10 tree_50_children; do
  file=$here/skill_library.cpp
  [ "$case" = skills_20x10 ] && file=$work/skills.cpp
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
[ "${REGISTERED:-0}" = 1 ] || exit 0
echo
echo "the working tree, each skill's record registered (EZS_BENCH_REGISTERED); instructions, millions"
printf "%-18s %-8s %-12s %-12s %-9s\n" case compiler reg_checked reg_baseline ratio
for case in skill_library skills_20x10 tree_50_children; do
  file=$here/skill_library.cpp
  [ "$case" = skills_20x10 ] && file=$work/skills.cpp
  [ "$case" = tree_50_children ] && file=$work/tree.cpp
  for cxx in g++ clang++; do
    rc=$(count new "$cxx" "$file" -DEZS_BENCH_REGISTERED)
    rb=$(count new "$cxx" "$file" -DEZS_BENCH_REGISTERED -DEZS_NO_CHECKS)
    printf "%-18s %-8s %-12s %-12s %-9s\n" "$case" "$cxx" "$((rc / 1000000))" "$((rb / 1000000))" "$(echo "scale=3; $rc / $rb" | bc)"
  done
done

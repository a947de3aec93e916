#!/bin/sh
# The benchmark suite in one command: builds what it needs, measures side by side in one run, and writes
# docs/benchmarks.md. Usage: bench/run.sh [BUILD_DIR]   (about 45 minutes on 2 cores)
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DEZS_BUILD_TESTS=OFF -DEZS_BUILD_BENCH=ON > /dev/null
cmake --build "$BUILD" --parallel 2 > /dev/null
GEN="$BUILD/skills/app/ezskiros-gen"
WORK=$(mktemp -d)
work=$WORK  # timing.sh scratch
trap 'rm -rf "$WORK"' EXIT
OUT=docs/benchmarks.md
R=3

. bench/compile/timing.sh
ratio() { echo "scale=2; $1 / $2" | bc; }
cost_slope() {  # slope() over the points where the checks cost a measurable time (> 0.01 s), and how many
  awk '$2 > 0.01' | { pts=$(cat); n=$(printf '%s\n' "$pts" | grep -c . || true); printf '%s (%s points)' "$(printf '%s\n' "$pts" | grep . | slope)" "$n"; }
}
slope() {  # least-squares slope of log(y) against log(x) over "x y" lines on stdin
  awk '{ x = log($1); y = log($2); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
       END { if (n < 2 || n * sxx - sx * sx == 0) print "n/a"; else printf "%.2f", (n * sxy - sx * sy) / (n * sxx - sx * sx) }'
}
inc="-Iinclude -I$WORK/inc"
# both_compilers FILE: FILE with and without the checks, the two timed in turn, on g++ then clang++: sets gc, gu,
# cc, cu (result lines of timing.sh).
both_compilers() {
  g_runs=$(side_by_side ";-DEZS_NO_CHECKS" g++ -std=c++20 -fsyntax-only $inc "$1")
  gc=$(nth "$g_runs" 1)
  gu=$(nth "$g_runs" 2)
  c_runs=$(side_by_side ";-DEZS_NO_CHECKS" clang++ -std=c++20 -fsyntax-only $inc "$1")
  cc=$(nth "$c_runs" 1)
  cu=$(nth "$c_runs" 2)
}
mkdir -p "$WORK/inc/ezskiros/onto"

{
echo "# Benchmarks"
echo
echo "Produced by \`bench/run.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo),"
echo "$(g++ --version | head -1), $(clang++ --version | head -1). Times are the median of $R runs with their range [min-max]; ratios are of the medians, measured"
echo "side by side in this one run, the runs of a ratio's two sides in turn (checked, unchecked, checked, ...). Benchmarks are not part of the tests' pass/fail (a smoke test runs them)."
echo
echo "## Compile time of the checks, against the ontology size N (K = 20 skills x M = 10 conditions)"
echo
echo "The same 20 skills at every N: their 200 conditions use 50 properties, their 400 parameters at most 100"
echo "classes (92 at N = 10000). The last row is the worst case at N = 10000: the conditions use 200 properties and"
echo "nearly every parameter is of its own class (371 classes), so the compilers declare 371 relation surfaces of 5000"
echo "members each (the members of a class's surface are declared once per class: ezs::subject<Class>)."
echo
echo "| N classes | gen (s) | header alone, g++ (s) | g++ checked (s) | g++ EZS_NO_CHECKS (s) | ratio | clang++ checked (s) | clang++ unchecked (s) | ratio | g++ peak MB |"
echo "|---|---|---|---|---|---|---|---|---|---|"
} > "$OUT"
: > "$WORK/n_fit"
: > "$WORK/n_fit_clang"
: > "$WORK/n_fit_skills"
: > "$WORK/n_cost_gcc"
: > "$WORK/n_cost_clang"
for N in 100 1000 10000; do
  bench/compile/make_ontology.sh "$N" > "$WORK/syn.ttl"
  g=$(best "$GEN" --owl "$WORK/syn.ttl" --out "$WORK/inc/ezskiros/onto" --name synthetic --quiet)
  echo '#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/synthetic.hpp>' > "$WORK/header.cpp"
  h=$(best g++ -std=c++20 -fsyntax-only $inc "$WORK/header.cpp")
  for P in 50 worst; do
    if [ "$P" = worst ]; then
      [ "$N" = 10000 ] || continue
      bench/compile/make_synthetic_skills.sh "$N" 20 10 > "$WORK/skills.cpp"
    else
      bench/compile/make_synthetic_skills.sh "$N" 20 10 "$P" > "$WORK/skills.cpp"
    fi
    both_compilers "$WORK/skills.cpp"
    label=$N
    [ "$P" = worst ] && label="$N, worst case"
    echo "| $label | $(spread "$g") | $(spread "$h") | $(spread "$gc") | $(spread "$gu") | $(ratio "$(t "$gc")" "$(t "$gu")") | $(spread "$cc") | $(spread "$cu") | $(ratio "$(t "$cc")" "$(t "$cu")") | $(( $(mem "$gc") / 1024 )) |" >> "$OUT"
    if [ "$P" != worst ]; then
      echo "$N $(t "$gc")" >> "$WORK/n_fit"
      echo "$N $(t "$cc")" >> "$WORK/n_fit_clang"
      echo "$N $(echo "$(t "$gc") - $(t "$h")" | bc)" >> "$WORK/n_fit_skills"
      echo "$N $(echo "$(t "$gc") - $(t "$gu")" | bc)" >> "$WORK/n_cost_gcc"
      echo "$N $(echo "$(t "$cc") - $(t "$cu")" | bc)" >> "$WORK/n_cost_clang"
    fi
  done
done
{
echo
echo "Fitted exponent of the checked compile time against N (the same skills, N = 100 to 10000; 1 = linear):"
echo "g++ **$(slope < "$WORK/n_fit")**, clang++ **$(slope < "$WORK/n_fit_clang")**; g++ without the header's own cost (checked"
echo "minus header alone) **$(slope < "$WORK/n_fit_skills")**. The cost of the checks themselves, checked minus EZS_NO_CHECKS (the"
echo "same file with the checks compiled out), grows with N with exponent g++ **$(cost_slope < "$WORK/n_cost_gcc")**, clang++"
echo "**$(cost_slope < "$WORK/n_cost_clang")**; the ratio column is checked over unchecked."
echo
echo "## The generated header by section"
echo
echo "What each section of the header costs, the synthetic ontology of N = 10000 classes and 5000 properties cut at"
echo "its section lines (\`bench/compile/header_sections.sh\`). The properties are structs on one non-template base"
echo "(a base template per property was most of g++'s time for the header); each object property still declares a"
echo "constructor template, for the free call \`skiros::hasA(Object, GraspPose)\`: the row without them is the same"
echo "header with those constructors cut out (it cannot write the free call), to show what they cost. What made the"
echo "header cheaper, each measured in instructions (callgrind, deterministic): the free call's constructor passes"
echo "\`this\` to the base's constructor instead of spelling a template argument list, every relation takes its"
echo "caller's line through one defaulted \`ezs::call_site\` instead of two defaulted parameters, and classes have"
echo "no forward declarations."
echo
echo '```text'
bench/compile/header_sections.sh "$BUILD" "$R" 10000
echo '```'
echo
echo "## Compile time against the description size K x M (N = 1000)"
echo
echo "| K x M | g++ checked (s) | g++ unchecked (s) | ratio | clang++ checked (s) | clang++ unchecked (s) | ratio |"
echo "|---|---|---|---|---|---|---|"
} >> "$OUT"
bench/compile/make_ontology.sh 1000 > "$WORK/syn.ttl"
"$GEN" --owl "$WORK/syn.ttl" --out "$WORK/inc/ezskiros/onto" --name synthetic --quiet
: > "$WORK/km_fit"
: > "$WORK/km_fit_clang"
: > "$WORK/km_cost_gcc"
: > "$WORK/km_cost_clang"
for KM in "10 10" "100 10" "1000 10"; do
  set -- $KM
  bench/compile/make_synthetic_skills.sh 1000 "$1" "$2" > "$WORK/skills.cpp"
  both_compilers "$WORK/skills.cpp"
  echo "| $(( $1 * $2 )) | $(spread "$gc") | $(spread "$gu") | $(ratio "$(t "$gc")" "$(t "$gu")") | $(spread "$cc") | $(spread "$cu") | $(ratio "$(t "$cc")" "$(t "$cu")") |" >> "$OUT"
  echo "$(( $1 * $2 )) $(t "$gc")" >> "$WORK/km_fit"
  echo "$(( $1 * $2 )) $(t "$cc")" >> "$WORK/km_fit_clang"
  echo "$(( $1 * $2 )) $(echo "$(t "$gc") - $(t "$gu")" | bc)" >> "$WORK/km_cost_gcc"
  echo "$(( $1 * $2 )) $(echo "$(t "$cc") - $(t "$cu")" | bc)" >> "$WORK/km_cost_clang"
done
{
echo
echo "Fitted exponent of the checked compile time against K x M (1 = linear): g++ **$(slope < "$WORK/km_fit")**,"
echo "clang++ **$(slope < "$WORK/km_fit_clang")**; the cost of the checks themselves (checked minus unchecked): g++"
echo "**$(cost_slope < "$WORK/km_cost_gcc")**, clang++ **$(cost_slope < "$WORK/km_cost_clang")**. New skills here use new"
echo "properties, so the classes used grow with K x M until every class of the ontology is used. What made the"
echo "large rows cheaper: a skill's parameters are found by their line through conversion functions of the skill"
echo "(surrogate calls, param_tag.hpp), not hidden friends. The friends of all skills of one namespace were one"
echo "overload set, which both compilers compare every new friend with: a cost quadratic in the parameters of a"
echo "translation unit, most of the last row's time before (docs/benchmarks.md of 2026-12-21, in git)."
echo
echo "## The series against a program that registers its skills"
echo
echo "The points of both series (the 20 skills at each N, the worst case, each K x M) with the fixed points' two"
echo "baselines ([Two baselines](#fixed-points)): ratio is checked over EZS_NO_CHECKS as written, the second ratio the"
echo "same with each skill's record taken as a launcher's registry takes it."
echo
sh bench/compile/registered_series.sh "$BUILD" "$R" --print
echo
echo "## Fixed points"
echo
echo '```text'
bench/compile/dsl_overhead.sh "$BUILD" 20 10 "$R" 50
bench/compile/fixed_points.sh "$BUILD" "$R"
echo '```'
echo
echo "skills_20x10: 20 skills of 10 conditions over the project ontology; tree_50_children: a compound skill of 50"
echo "children; skiros2_real_*: the six real SkiROS2 files (../shared/skiros2/owl) generated, the header alone, and"
echo "pick and place written against them (bench/compile/skiros2_real_skills.cpp); skill_library: the project's nine"
echo "skills, every description checked (bench/compile/skill_library.cpp)."
echo
echo "Two baselines. checked_s/baseline_s is the file as written against EZS_NO_CHECKS: the skills are declared and"
echo "checked, and with the checks compiled out nothing uses them, so the baseline builds no skill record. A program"
echo "that runs its skills builds their records (\`ezs::skill_info_v\`, what the launcher's registry holds) with or"
echo "without the checks: reg_checked_s/reg_baseline_s is the same file with each skill's record taken as the registry"
echo "takes it (EZS_BENCH_REGISTERED, bench/compile/registered.sh), so its ratio is what the checks cost such a"
echo "program. skiros2_real_header declares no skill: its two baselines are the same file."
echo
echo "## Editor feedback and precompiled headers"
echo
echo "\`bench/compile/editor_and_pch.sh\`, against the synthetic ontologies of N = 1000 and 10000 classes. clangd: \`clangd"
echo "--check\` on one file of 20 skills of 10 conditions; the preamble (the headers, built when the file is opened) and"
echo "the AST (rebuilt on every edit, the preamble reused), from clangd's log, with the compile flags of each build"
echo "below. PCH: a library of 10 files of 2 skills each built by CMake (2 jobs) with"
echo "\`ezskiros_add_ontology(... PRECOMPILE_HEADER)\` and without: the first build (the header generated"
echo "beforehand) and the rebuild after one file changes."
echo
echo '```text'
bench/compile/editor_and_pch.sh "$BUILD" "$R" 1000 10000
echo '```'
echo
echo "## Launch time, grounding, ontology loading (Google Benchmark, one core)"
echo
echo '```text'
"$BUILD/bench/bench_launch" --benchmark_min_time=0.3 2>/dev/null | grep -E '^BM_'
echo '```'
echo
echo "## SkiROS2's back end (rdflib) on the same ontology set and queries"
echo
echo '```text'
if /usr/bin/python3 -c "import rdflib" 2> /dev/null; then
  /usr/bin/python3 bench/rdflib/skiros2_backend.py ../shared/skiros2/owl "$R"
  "$BUILD/bench/bench_launch" --benchmark_filter='BM_(LoadSkirosOntology|SkirosSubclassQuery)' --benchmark_min_time=0.3 2>/dev/null | grep -E '^BM_'
else
  echo "python3-rdflib is not installed here (Debian: apt install python3-rdflib): skipped"
fi
echo '```'
echo
echo "## Planning and simulation"
echo
echo "The demo arm, the 7-joint test arm and the real UR5 (../shared/robots; its collision meshes as triangle meshes"
echo "and as convex hulls, ezskiros's parallel gripper mounted) in the test workcell and in a shelf of four boards."
echo
sh bench/planning/planning_table.sh "$BUILD" 50 --print
} >> "$OUT"
# Plots of compile time against N and K x M (gnuplot, when installed).
if command -v gnuplot > /dev/null; then
  for fit in n km; do
    gnuplot -e "set terminal png size 640,400; set output 'docs/bench_${fit}.png'; set logscale xy; set grid;
      set xlabel '$( [ $fit = n ] && echo 'N classes' || echo 'K x M conditions')'; set ylabel '-fsyntax-only, checked (s)'; set key top left;
      plot '$WORK/${fit}_fit' using 1:2 with linespoints title 'g++', '$WORK/${fit}_fit_clang' using 1:2 with linespoints title 'clang++'"
  done
  { echo; echo "![compile time against N](bench_n.png) ![compile time against K x M](bench_km.png)"; } >> "$OUT"
fi
echo "wrote $OUT"

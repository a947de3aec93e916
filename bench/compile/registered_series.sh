#!/bin/sh
# The two series of docs/benchmarks.md (the ontology size N, the description size K x M) against both baselines:
# checked and EZS_NO_CHECKS as written, and the same with each skill's record taken as a launcher's registry takes
# it (registered.sh: what a program that runs its skills builds with or without the checks). g++ and clang++
# -fsyntax-only, the median of R runs with its range, the four variants in turn (registered_row.sh). Writes the
# rows into docs/benchmarks.md between its markers, or with --print only prints them (bench/run.sh does).
# Usage: bench/compile/registered_series.sh [BUILD_DIR] [R] [--print]
set -eu
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
R=${2:-3}
GEN="$BUILD/skills/app/ezskiros-gen"
[ -x "$GEN" ] || { echo "build $GEN first" >&2; exit 2; }
here=bench/compile
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/timing.sh"
. "$here/registered_row.sh"
mkdir -p "$work/inc/ezskiros/onto"
inc="-Iinclude -I$work/inc"
# skills N K M [P]: make_synthetic_skills.sh's file, with each skill's record registered under EZS_BENCH_REGISTERED.
skills() {
  "$here/make_synthetic_skills.sh" "$@" > "$work/skills.cpp"
  sh "$here/registered.sh" $(seq 0 $(($2 - 1)) | sed 's/^/S/') >> "$work/skills.cpp"
}
ontology() {
  "$here/make_ontology.sh" "$1" > "$work/syn.ttl"
  "$GEN" --owl "$work/syn.ttl" --out "$work/inc/ezskiros/onto" --name synthetic --quiet
}
{
  echo "<!-- registered-series:begin (written by bench/compile/registered_series.sh; do not edit by hand) -->"
  echo "Measured by \`bench/compile/registered_series.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores, R = $R."
  echo
  echo '```text'
  registered_header
  for N in 100 1000 10000; do
    ontology "$N"
    skills "$N" 20 10 50
    for cxx in g++ clang++; do registered_row "N=$N" "$cxx" "$work/skills.cpp" $inc; done
    if [ "$N" = 10000 ]; then
      skills "$N" 20 10
      for cxx in g++ clang++; do registered_row "N=$N,worst" "$cxx" "$work/skills.cpp" $inc; done
    fi
  done
  ontology 1000
  for K in 10 100 1000; do
    skills 1000 "$K" 10
    for cxx in g++ clang++; do registered_row "KxM=$((K * 10))" "$cxx" "$work/skills.cpp" $inc; done
  done
  echo '```'
  echo "<!-- registered-series:end -->"
} > "$work/table.md"
if [ "${3:-}" = "--print" ]; then
  cat "$work/table.md"
  exit 0
fi
grep -q '<!-- registered-series:begin' docs/benchmarks.md || { echo "docs/benchmarks.md has no registered-series markers" >&2; exit 2; }
awk -v table="$work/table.md" '
  /<!-- registered-series:begin/ { while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- registered-series:end -->/ { skip = 0; next }
  !skip { print }' docs/benchmarks.md > "$work/doc.md"
cp "$work/doc.md" docs/benchmarks.md
cat "$work/table.md"

#!/bin/sh
# What the symbolic trace of configured skills costs at launch, beside the launch check without it, in one run
# on one machine (Google Benchmark, one core): the 1,000-instance task over a 10,000-element scene, made of
# pick and place (no configured skill reached) and of the configured stow (traced once per alternative of its
# choice, every read solved, the configured place held against the scene); and the trace of stow alone.
# Median, min and max of R repetitions. Writes the table into docs/launch-checks.md between its markers.
# Usage: bench/launch/trace_cost.sh [BUILD_DIR] [R]
set -eu
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
R=${2:-5}
BIN="$BUILD/bench/bench_launch"
[ -x "$BIN" ] || { echo "build $BIN first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$BIN" --benchmark_filter='BM_(LaunchChecks/10000/1000|LaunchChecksConfigured/10000/1000|TraceStow)$' \
  --benchmark_repetitions="$R" --benchmark_format=csv 2> /dev/null > "$work/runs.csv"
# name,iterations,real_time,cpu_time,time_unit,...: the repetitions' real times per benchmark, sorted.
row() {  # row LABEL NAME
  grep "^\"$2\"," "$work/runs.csv" | cut -d, -f3,5 | sort -t, -k1 -g > "$work/one"
  n=$(wc -l < "$work/one")
  unit=$(head -1 "$work/one" | cut -d, -f2)
  min=$(head -1 "$work/one" | cut -d, -f1)
  max=$(tail -1 "$work/one" | cut -d, -f1)
  med=$(sed -n "$(( (n + 1) / 2 ))p" "$work/one" | cut -d, -f1)
  printf '| %s | %.3g %s | %.3g to %.3g |\n' "$1" "$med" "$unit" "$min" "$max"
}
{
  echo "<!-- trace-cost:begin (written by bench/launch/trace_cost.sh; do not edit by hand) -->"
  echo "Measured by \`bench/launch/trace_cost.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores, $(g++ --version | head -1),"
  echo "Release build. Median of $R repetitions (min to max beside it) of the whole launch check."
  echo
  echo "| launch check | median | min to max |"
  echo "|---|---|---|"
  row "1,000 pick and place instances, 10,000 elements (no configured skill reached)" "BM_LaunchChecks/10000/1000"
  row "1,000 stow instances, 10,000 elements (stow traced, its reads solved)" "BM_LaunchChecksConfigured/10000/1000"
  row "the trace of stow alone (2 traces)" "BM_TraceStow"
  echo "<!-- trace-cost:end -->"
} > "$work/table.md"
awk -v table="$work/table.md" '
  /<!-- trace-cost:begin/ { while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- trace-cost:end -->/ { skip = 0; next }
  !skip { print }' docs/launch-checks.md > "$work/doc.md"
cp "$work/doc.md" docs/launch-checks.md
cat "$work/table.md"

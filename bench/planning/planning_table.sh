#!/bin/sh
# The planning and simulation table (bench_planning: each arm in each scene, success rate, median and p90 time,
# straight-line share, simulation speed), in one run on one machine. Writes it into docs/benchmarks.md between its
# markers, or with --print only prints it (bench/run.sh does, writing the whole page).
# Usage: bench/planning/planning_table.sh [BUILD_DIR] [SEEDS] [--print]
set -eu
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
SEEDS=${2:-50}
BIN="$BUILD/bench/bench_planning"
[ -x "$BIN" ] || { echo "build $BIN first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{
  echo "<!-- planning:begin (written by bench/planning/planning_table.sh; do not edit by hand) -->"
  echo "Measured by \`bench/planning/planning_table.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores, $(g++ --version | head -1),"
  echo "the build in \`$BUILD\`."
  echo
  "$BIN" "$SEEDS" || true  # a row without a success is in the table; it does not stop the page
  echo "<!-- planning:end -->"
} > "$work/table.md"
if [ "${3:-}" = "--print" ]; then
  cat "$work/table.md"
  exit 0
fi
awk -v table="$work/table.md" '
  /<!-- planning:begin/ { while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- planning:end -->/ { skip = 0; next }
  !skip { print }' docs/benchmarks.md > "$work/doc.md"
grep -q '<!-- planning:begin' docs/benchmarks.md || { echo "docs/benchmarks.md has no planning markers" >&2; exit 2; }
cp "$work/doc.md" docs/benchmarks.md
cat "$work/table.md"

#!/bin/sh
# The compile-time fixed points that are not synthetic: the real SkiROS2 ontology set (generation, the header
# alone, and two skills over it) and the project's skill library; g++ and clang++ -fsyntax-only, checked and
# EZS_NO_CHECKS, the median of R runs with its range, and the same with the skills' records built
# (registered.sh). Rows as dsl_overhead.sh prints them.
# Usage: fixed_points.sh BUILD_DIR [R] [SKIROS2_OWL_DIR]
set -eu
BUILD=${1:-build}
R=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
OWL=${3:-$here/../../../shared/skiros2/owl}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/timing.sh"
. "$here/registered_row.sh"
row() {  # row CASE FILE INCLUDES...: checked against EZS_NO_CHECKS, both compilers
  name=$1
  file=$2
  shift 2
  for cxx in g++ clang++; do registered_row "$name" "$cxx" "$file" "$@"; done
}
inc="-I$here/../../include"
if [ -f "$OWL/skiros.owl" ]; then
  mkdir -p "$work/inc/ezskiros/onto"
  set -- "$OWL/IEEE-1872-2015/cora.owl" "$OWL/IEEE-1872-2015/coraX.owl" "$OWL/IEEE-1872-2015/sumo.owl" \
         "$OWL/IEEE-1872-2015/RParts.owl" "$OWL/skiros.owl" "$OWL/skirosExtra.owl"
  gen=$(best "$BUILD/skills/app/ezskiros-gen" --owl "$@" --out "$work/inc/ezskiros/onto" --name skiros2_real --quiet)
  printf "%-22s %-8s %-10s (ezskiros-gen, the six files, %s MB)\n" skiros2_real_gen - "$(spread "$gen")" "$(( $(mem "$gen") / 1024 ))"
  printf '#include <ezskiros/ezskiros.hpp>\n#include <ezskiros/onto/skiros2_real.hpp>\n' > "$work/header.cpp"
  row skiros2_real_header "$work/header.cpp" $inc "-I$work/inc"
  row skiros2_real_skills "$here/skiros2_real_skills.cpp" $inc "-I$work/inc"
else
  echo "skiros2_real: $OWL not found, skipped"
fi
row skill_library "$here/skill_library.cpp" $inc "-I$here/../../skills/library/include" "-I$BUILD/ontologies/ezskiros_onto/include"

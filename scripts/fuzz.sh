#!/bin/sh
# Builds the libFuzzer targets (clang++, ASan + UBSan) and runs each for SECONDS (default 600), two at a time,
# from seed corpora of the project's own files; a crash leaves its input in build-fuzz/findings/.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# EZS_FUZZ_BUILD names another build tree configured with -DEZS_BUILD_FUZZ=ON (scripts/test.sh passes its
# clang++ test tree): the targets are built and run there, and the tree's other options are left as they are.
set -eu
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-600}
[ $# -gt 0 ] && shift
TARGETS=${*:-"rdf_xml owl_functional turtle task config launch record scene_sim mesh urdf srdf"}
BUILD=${EZS_FUZZ_BUILD:-build-fuzz}
case $BUILD in /*) ;; *) BUILD=$PWD/$BUILD ;; esac  # the targets run from findings/, so every path is absolute
if ! grep -qs '^EZS_BUILD_FUZZ:BOOL=ON$' "$BUILD/CMakeCache.txt"; then
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEZS_BUILD_FUZZ=ON \
    -DEZS_BUILD_TESTS=OFF -DEZS_BUILD_SIM=ON > /dev/null
fi
cmake --build "$BUILD" --parallel 2 --target $(for t in $TARGETS; do printf 'fuzz_%s ' "$t"; done)
mkdir -p "$BUILD/findings"
seed() {
  d=$BUILD/corpus/$1
  mkdir -p "$d"
  case $1 in
    rdf_xml) cp tests/ontology/data/*.owl tests/ontology/data/search/*.owl tests/ontology/data/owl2/*.owx "$d"/ ;;
    owl_functional) cp tests/ontology/data/owl2/*.ofn "$d"/ ;;
    turtle) cp tests/ontology/data/*.ttl ontologies/*.ttl skills/app/demo/*.turtle "$d"/ ;;
    task) cp skills/app/demo/*.xml "$d"/ ;;
    config) cp skills/app/demo/*.yaml "$d"/ ;;
    # The demo, and the demo in a reactive sequence (sequence-restart's path).
    launch) { sed '/^@prefix/d' skills/app/demo/workcell.turtle; printf '\0'; cat skills/app/demo/pick_and_place.xml; } > "$d"/demo
      { sed '/^@prefix/d' skills/app/demo/workcell.turtle; printf '\0'; sed 's/sequence_star/sequence/g' skills/app/demo/pick_and_place.xml; } > "$d"/reactive ;;
    record) cp tests/fuzz/seeds/record/*.json "$d"/ ;;
    # Appended to the demo workcell: elements and values that override or add to it.
    scene_sim) cp tests/fuzz/seeds/scene_sim/*.turtle "$d"/ ;;
    # The first byte picks the format (0 STL, 1 COLLADA, 2 OBJ).
    mesh) cp tests/fuzz/seeds/mesh/* "$d"/ ;;
    # Robots of primitive shapes (a mesh is not found here: its file is fuzz_mesh's).
    urdf) cp sim/data/ezs_ur5.urdf tests/sim/data/ezs_arm7.urdf "$d"/ ;;
    # The demo arm's rules of each kind.
    srdf) cp tests/fuzz/seeds/srdf/*.srdf "$d"/ ;;
  esac
  echo "$d"
}
pids=""
for t in $TARGETS; do
  corpus=$(seed "$t")
  ( cd "$BUILD/findings" && "$BUILD/tests/fuzz/fuzz_$t" -max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 \
      -timeout=10 -print_final_stats=1 "$corpus" > "$BUILD/fuzz_$t.log" 2>&1; echo "fuzz_$t exit $?" >> "$BUILD/fuzz_$t.log" ) &
  pids="$pids $!"
  if [ "$(echo $pids | wc -w)" -ge 2 ]; then wait $pids; pids=""; fi
done
wait $pids 2>/dev/null || true
status=0
for t in $TARGETS; do
  log=$BUILD/fuzz_$t.log
  runs=$(grep -E "stat::number_of_executed_units" "$log" | awk '{print $2}')
  rate=$(grep -E "stat::average_exec_per_sec" "$log" | awk '{print $2}')
  cov=$(grep -E "^#[0-9]+" "$log" | tail -n 1 | grep -oE "cov: [0-9]+ ft: [0-9]+" || true)
  if grep -qE "ERROR: |deadly signal" "$log"; then
    echo "fuzz_$t: FOUND A PROBLEM (see $log and $BUILD/findings/)"
    grep -E "ERROR: " "$log" | head -3
    status=1
  else
    echo "fuzz_$t: clean, ${runs:-?} runs, ${rate:-?} exec/s, ${cov:-?}"
  fi
done
exit $status

#!/bin/sh
# Editor feedback and precompiled headers, against the synthetic ontologies of make_ontology.sh.
#   clangd: `clangd --check` on one skill file (20 skills of 10 conditions): the preamble (the headers, built
#   once when the file is opened) and the AST (rebuilt on every edit, the preamble reused), from clangd's own
#   log timestamps.
#   PCH: a skill library of 10 files (2 skills of 10 conditions each) built by CMake with
#   ezskiros_add_ontology(... PRECOMPILE_HEADER) and without: the first build (the header generated
#   beforehand) and the rebuild after one file changes, with 2 jobs.
# Each measurement is taken R times (default 3): the median with its range [min-max].
# Usage: editor_and_pch.sh BUILD_DIR R N...   Prints one line per N and case; the scratch directory is removed.
set -eu
cd "$(dirname "$0")/../.."
BUILD=$1
R=$2
shift 2
ROOT=$(pwd)
case $BUILD in /*) ;; *) BUILD="$ROOT/$BUILD" ;; esac
GEN="$BUILD/skills/app/ezskiros-gen"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# Seconds between two clangd log stamps ("I[20:51:33.983] Building preamble...").
stamp() { grep -m1 "$2" "$1" | sed 's/^I\[\([0-9:.]*\)\].*/\1/' | awk -F: '{ print $1 * 3600 + $2 * 60 + $3 }'; }
between() { echo "$(stamp "$1" "$3") $(stamp "$1" "$2")" | awk '{ printf "%.2f", $1 - $2 }'; }
now() { date +%s.%N; }
since() { echo "$(now) $1" | awk '{ printf "%.2f", $1 - $2 }'; }
# record CASE SECONDS: one measurement; report N: each case's median [min-max] over the R repetitions.
record() { echo "$2" >> "$WORK/case-$1"; }
report() {
  for c in first_build_pch_OFF first_build_pch_ON one_file_rebuild_pch_OFF one_file_rebuild_pch_ON \
           clangd_preamble clangd_ast clangd_preamble_pch clangd_ast_pch; do
    printf '%-8s %-26s %s\n' "$1" "$c" "$(sort -n "$WORK/case-$c" | awk '{ t[NR] = $1 }
      END { if (NR == 1) printf "%s (1 run)", t[1]; else printf "%s [%s-%s]", t[int((NR + 1) / 2)], t[1], t[NR] }')"
    rm -f "$WORK/case-$c"
  done
}

cat > "$WORK/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.22)
project(ezs_pch_bench LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_library(ezskiros::dsl INTERFACE IMPORTED)
set_target_properties(ezskiros::dsl PROPERTIES INTERFACE_INCLUDE_DIRECTORIES $ROOT/include)
set(EZSKIROS_GEN_EXECUTABLE $GEN)
include($ROOT/cmake/EzskirosOntology.cmake)
if(PCH)
  ezskiros_add_ontology(onto NAME synthetic OWL \${OWL} PRECOMPILE_HEADER)
else()
  ezskiros_add_ontology(onto NAME synthetic OWL \${OWL})
endif()
file(GLOB sources \${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(skills STATIC \${sources})
target_link_libraries(skills PRIVATE onto)
CMAKE

printf '%-8s %-26s %s\n' N case seconds
for N in "$@"; do
  sh bench/compile/make_ontology.sh "$N" > "$WORK/syn.ttl"
  rm -rf "$WORK/src"
  mkdir -p "$WORK/src"
  for f in 0 1 2 3 4 5 6 7 8 9; do
    # Each file's skills in their own namespace (the same names in two files would break the ODR).
    sh bench/compile/make_synthetic_skills.sh "$N" 2 10 |
      awk -v f="$f" 'NR == 3 { print "namespace f" f " {" } { print } END { print "}" }' > "$WORK/src/skills$f.cpp"
  done
  for _ in $(seq "$R"); do
    for pch in OFF ON; do
      b="$WORK/build-$pch"
      rm -rf "$b"
      cmake -S "$WORK" -B "$b" -G Ninja -DPCH=$pch -DOWL="$WORK/syn.ttl" -DCMAKE_BUILD_TYPE=Release > /dev/null
      cmake --build "$b" --target onto_generate > /dev/null
      t=$(now)
      cmake --build "$b" --target skills --parallel 2 > /dev/null
      record "first_build_pch_$pch" "$(since "$t")"
      touch "$WORK/src/skills3.cpp"
      t=$(now)
      cmake --build "$b" --target skills --parallel 2 > /dev/null
      record "one_file_rebuild_pch_$pch" "$(since "$t")"
    done
    # clangd on one file of 20 skills, with both builds' compile flags: with PCH they force-include the header,
    # which clangd reads as text (it builds its own preamble and does not read g++'s precompiled header).
    sh bench/compile/make_synthetic_skills.sh "$N" 20 10 > "$WORK/clangd.cpp"
    for pch in OFF ON; do
      log="$WORK/clangd-$pch.log"
      if ! clangd --compile-commands-dir="$WORK/build-$pch" --check="$WORK/clangd.cpp" > "$log" 2>&1 ||
        ! grep -q 'All checks completed, 0 errors' "$log"; then
        echo "bench: clangd --check with the flags of the build with PCH $pch reported errors:" >&2
        grep '^E\[' "$log" | head -10 >&2
        exit 1
      fi
      suffix=$([ $pch = ON ] && echo _pch || true)
      record "clangd_preamble$suffix" "$(between "$log" 'Building preamble' 'Indexing headers')"
      record "clangd_ast$suffix" "$(between "$log" 'Building AST' 'Indexing AST')"
    done
  done
  report "$N"
done

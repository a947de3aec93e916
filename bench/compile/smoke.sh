#!/bin/sh
# The compile-time benchmarks at toy sizes, one run each, so they cannot silently break (ctest bench.compile.smoke):
# the synthetic ontology and skills, the overhead script, the fixed points, editor feedback and PCH, the header by
# section, the relation-surface member forms (compiled only). Usage: smoke.sh BUILD_DIR
set -eu
BUILD=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/inc/ezskiros/onto"
"$here/make_ontology.sh" 100 > "$work/syn.ttl"
"$BUILD/skills/app/ezskiros-gen" --owl "$work/syn.ttl" --out "$work/inc/ezskiros/onto" --name synthetic --quiet
"$here/make_synthetic_skills.sh" 100 3 4 > "$work/skills.cpp"
g++ -std=c++20 -fsyntax-only "-I$here/../../include" "-I$work/inc" "$work/skills.cpp"
echo "synthetic N=100 K=3 M=4: compiles"
"$here/dsl_overhead.sh" "$BUILD" 2 10 1 3
"$here/fixed_points.sh" "$BUILD" 1
"$here/editor_and_pch.sh" "$BUILD" 1 100
"$here/header_sections.sh" "$BUILD" 1 100
"$here/member_forms.sh" --compile-only 200 3

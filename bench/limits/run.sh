#!/bin/sh
# What an input at each documented limit costs (ontology/include/ezskiros/ontology/limits.hpp): wall time and
# peak memory of the command that reads it, measured here, written into docs/hardening.md between the
# "limits" markers. Usage: bench/limits/run.sh [BUILD_DIR]   (under a minute on 2 cores)
set -eu
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
APP="$BUILD/skills/app/ezskiros"
[ -x "$APP" ] || { echo "bench/limits: build first ($APP is missing)" >&2; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
DEMO=skills/app/demo
TASK=$DEMO/pick_and_place.xml

# measure LABEL LIMIT COMMAND...: one table row, "time s, peak MB" of COMMAND (its exit code is not judged:
# an input just under a limit may still be refused by a check, which is what a user would see).
measure() {
  label=$1 limit=$2
  shift 2
  /usr/bin/time -f "%e %M" -o "$WORK/time" "$@" > "$WORK/out" 2>&1 || true
  # GNU time puts "Command exited with non-zero status N" before the figures when the command fails.
  secs=$(tail -n 1 "$WORK/time" | cut -d' ' -f1)
  kb=$(tail -n 1 "$WORK/time" | cut -d' ' -f2)
  printf '| %s | %s | %s s | %s MB |\n' "$label" "$limit" "$secs" "$((kb / 1024))"
}

repeat() {  # repeat TEXT COUNT: TEXT, COUNT times, no newline
  awk -v t="$1" -v n="$2" 'BEGIN { for (i = 0; i < n; i++) printf "%s", t }'
}

# A scene of 64 MiB (the file limit): the demo workcell plus one element whose label is a 64 MB literal.
{ cat $DEMO/workcell.turtle; printf 'skiros:Product-99 a skiros:Product ; rdfs:label "'
  head -c $((64 * 1024 * 1024 - 200 - $(wc -c < $DEMO/workcell.turtle))) /dev/zero | tr '\0' 'x'; printf '" .\n'; } \
  > "$WORK/big_literal.turtle"
# A scene of 200,000 elements (the element limit).
{ cat $DEMO/workcell.turtle
  awk 'BEGIN { for (i = 0; i < 199980; i++) printf "skiros:Product-%d a skiros:Product ; skiros:Weight \"0.1\"^^xsd:float .\n", 1000 + i }'; } \
  > "$WORK/many.turtle"
# Turtle nested 128 deep (the nesting limit).
{ cat $DEMO/workcell.turtle; printf 'skiros:Product-9 skiros:hasA '
  repeat '[ skiros:hasA ' 127; printf '[]'; repeat ' ]' 127; printf ' .\n'; } > "$WORK/deep.turtle"
# comments WIDTH COUNT: COUNT comment lines of WIDTH + 10 bytes each (libxml2 refuses one comment over 10 MB, so
# a file is made large with many).
comments() {
  awk -v w="$1" -v n="$2" 'BEGIN { c = sprintf("%" w "s", ""); gsub(/ /, "x", c); for (i = 0; i < n; i++) printf "<!-- %s -->\n", c }'
}
# A task file of 16 MiB (the task limit): the demo task after 16 MB of comments.
{ comments 1014 $(( (16 * 1024 * 1024 - 200 - $(wc -c < $TASK)) / 1024 )); sed '1{/^<?xml/d}' $TASK; } > "$WORK/big_task.xml"
# A task file of 16 MiB of skills: the demo's pick and place lines, one after another in one sequence_star, as
# many as fit (the launch checks read every skill; the comment above, none).
PICK='<skill type="pick" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5"/>'
PLACE='<skill type="place" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5" PlacingLocation="skiros:TableSpot-7"/>'
pair=$(( ${#PICK} + ${#PLACE} + 2 ))
pairs=$(( (16 * 1024 * 1024 - 200) / pair ))
{ printf '<task name="many">\n<sequence_star>\n'
  awk -v n="$pairs" -v a="$PICK" -v b="$PLACE" 'BEGIN { for (i = 0; i < n; i++) printf "%s\n%s\n", a, b }'
  printf '</sequence_star>\n</task>\n'; } > "$WORK/many_skills.xml"
# The pick and place of a cup of its own, for as many of the 200,000-element scene's cups as fit in 16 MiB: every
# skill of the task acts on other elements, so following the task's state reaches its limit of pairs.
own_pair=$(( pair + 10 ))  # each line names skiros:Product-NNNNNN, 5 bytes longer than skiros:Product-9
own_pairs=$(( (16 * 1024 * 1024 - 200) / own_pair ))
{ printf '<task name="own">\n<sequence_star>\n'
  awk -v n="$own_pairs" 'BEGIN { for (i = 0; i < n; i++) {
    printf "<skill type=\"pick\" Object=\"skiros:Product-%d\" Gripper=\"rparts:GripperEffector-5\"/>\n", 100000 + i
    printf "<skill type=\"place\" Object=\"skiros:Product-%d\" Gripper=\"rparts:GripperEffector-5\" PlacingLocation=\"skiros:TableSpot-7\"/>\n", 100000 + i } }'
  printf '</sequence_star>\n</task>\n'; } > "$WORK/own_cups.xml"
# The same, nested 64 deep (the task's nesting limit): at each level a sequence of a sequence_star of an equal
# share of the pairs and the next level.
levels=31  # two elements a level, under <task>: 63 deep
per_level=$(( (16 * 1024 * 1024 - 4096) / pair / levels ))  # the tags of the levels take under 4 KB
{ printf '<task name="nested">\n'
  awk -v n="$per_level" -v l="$levels" -v a="$PICK" -v b="$PLACE" 'BEGIN {
    for (d = 0; d < l; d++) { printf "<sequence>\n<sequence_star>\n"; for (i = 0; i < n; i++) printf "%s\n%s\n", a, b; printf "</sequence_star>\n" }
    for (d = 0; d < l; d++) printf "</sequence>\n" }'
  printf '</task>\n'; } > "$WORK/nested_skills.xml"
# An ontology of 20,000 classes (the header limit), and a subclass chain 100 deep.
{ printf '@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n'
  printf '@prefix e: <http://example.org/limits#> .\n<http://example.org/limits> a owl:Ontology .\n'
  awk 'BEGIN { for (i = 0; i < 20000; i++) printf "e:C%d a owl:Class ; rdfs:subClassOf e:C%d .\n", i, int(i / 10) }' | sed '1s/ ; rdfs:subClassOf e:C0//'; } \
  > "$WORK/classes.ttl"
{ printf '@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n'
  printf '@prefix e: <http://example.org/chain#> .\n<http://example.org/chain> a owl:Ontology .\ne:C0 a owl:Class .\n'
  awk 'BEGIN { for (i = 1; i < 100; i++) printf "e:C%d a owl:Class ; rdfs:subClassOf e:C%d .\n", i, i - 1 }'; } > "$WORK/chain.ttl"
# A lattice 100 wide and 12 deep whose classes each have two parents: 816,600 rdfs:subClassOf paths from its
# classes to their ancestors, under the paths limit (tests/bad_inputs: one 4 wide and 17 deep is over it).
{ printf '@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n'
  printf '@prefix e: <http://example.org/lattice#> .\n<http://example.org/lattice> a owl:Ontology .\n'
  awk 'BEGIN { for (l = 0; l < 12; l++) for (j = 0; j < 100; j++) {
    printf "e:L%d_%d a owl:Class", l, j
    if (l > 0) printf " ; rdfs:subClassOf e:L%d_%d, e:L%d_%d", l - 1, j, l - 1, (j + 1) % 100
    printf " .\n" } }'; } > "$WORK/lattice.ttl"
# 99 classes each with the same 1,000 parents: the header lists 99,099 IRIs for them (ezs::set_joins), under
# the join limit.
{ printf '@prefix owl: <http://www.w3.org/2002/07/owl#> .\n@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n'
  printf '@prefix e: <http://example.org/fan#> .\n<http://example.org/fan> a owl:Ontology .\n'
  awk 'BEGIN { for (i = 0; i < 1000; i++) printf "e:R%d a owl:Class .\n", i
    for (k = 0; k < 99; k++) {
      printf "e:F%d a owl:Class ; rdfs:subClassOf e:R0", k
      for (i = 1; i < 1000; i++) printf ", e:R%d", i
      printf " .\n" } }'; } > "$WORK/fan.ttl"
# A URDF of 16 MiB (the file limit): the demo arm and 16 MB of comments; and one of 10,000 links (the link limit):
# the demo arm and links fixed to its base, each in every forward kinematics the planner computes.
ARM=sim/data/ezs_ur5.urdf
{ sed '$d' $ARM; comments 1014 $(( (16 * 1024 * 1024 - 100 - $(wc -c < $ARM)) / 1024 )); printf '</robot>\n'; } \
  > "$WORK/big.urdf"
{ sed '$d' $ARM
  awk -v n="$(( 10000 - $(grep -c '<link ' $ARM) ))" 'BEGIN { for (i = 0; i < n; i++)
    printf "<link name=\"x%d\"/><joint name=\"xj%d\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"x%d\"/></joint>\n", i, i, i }'
  printf '</robot>\n'; } > "$WORK/links.urdf"
# One of 500 collision shapes (the shape limit): the demo arm with its base's cylinder replaced by small boxes.
{ awk -v n="$(( 500 - $(grep -c '<collision>' $ARM) + 1 ))" '!done && /<collision>/ { for (i = 0; i < n; i++)
      printf "    <collision><origin xyz=\"%g 0 -0.2\"/><geometry><box size=\"0.01 0.01 0.01\"/></geometry></collision>\n", (i % 100) * 0.001
    done = 1; next } { print }' $ARM; } > "$WORK/shapes.urdf"
mkdir -p "$WORK/gen"
"$APP" gen --owl "$WORK/classes.ttl" --out "$WORK/gen" --name classes --quiet
"$APP" gen --owl "$WORK/chain.ttl" --out "$WORK/gen" --name chain --quiet
printf '#include <ezskiros/ezskiros.hpp>\n#include "classes.hpp"\n' > "$WORK/gen/classes.cpp"
printf '#include <ezskiros/ezskiros.hpp>\n#include "chain.hpp"\n' > "$WORK/gen/chain.cpp"
for o in lattice fan; do
  "$APP" gen --owl "$WORK/$o.ttl" --out "$WORK/gen" --name $o --quiet
  printf '#include <ezskiros/ezskiros.hpp>\n#include "%s.hpp"\n' $o > "$WORK/gen/$o.cpp"
done

rows=$(
  measure "scene file of 64 MiB (one 64 MB literal), \`ezskiros check\`" "64 MiB per file" \
    "$APP" check --scene "$WORK/big_literal.turtle" --task $TASK
  measure "scene of 200,000 elements, \`ezskiros check\`" "200,000 elements" \
    "$APP" check --scene "$WORK/many.turtle" --task $TASK
  measure "Turtle nested 128 deep, \`ezskiros check\`" "128 levels" \
    "$APP" check --scene "$WORK/deep.turtle" --task $TASK
  measure "task file of 16 MiB (16 MB of comments), \`ezskiros check\`" "16 MiB" \
    "$APP" check --scene $DEMO/workcell.turtle --task "$WORK/big_task.xml"
  measure "task file of 16 MiB, $((pairs * 2)) skills in one sequence_star, \`ezskiros check\`" "16 MiB" \
    "$APP" check --scene $DEMO/workcell.turtle --task "$WORK/many_skills.xml"
  measure "task file of 16 MiB, $((own_pairs * 2)) picks and places each of its own cup of the scene of 200,000 elements, \`ezskiros check\`" "16 MiB; 200,000 pairs" \
    "$APP" check --scene "$WORK/many.turtle" --task "$WORK/own_cups.xml"
  measure "task file of 16 MiB, $((per_level * levels * 2)) skills in sequences nested $((levels * 2 + 1)) deep, \`ezskiros check\`" "16 MiB, 64 levels" \
    "$APP" check --scene $DEMO/workcell.turtle --task "$WORK/nested_skills.xml"
  measure "URDF of 16 MiB (the demo arm and 16 MB of comments), the demo's \`ezskiros run\`" "16 MiB" \
    "$APP" run --quiet --scene $DEMO/workcell.turtle --task $TASK --robot "$WORK/big.urdf"
  measure "URDF of 10,000 links (the demo arm and links fixed to its base), the demo's \`ezskiros run\`" "10,000 links" \
    "$APP" run --quiet --scene $DEMO/workcell.turtle --task $TASK --robot "$WORK/links.urdf"
  measure "URDF of 500 collision shapes (the demo arm's base as small boxes), the demo's \`ezskiros run\`" "500 shapes" \
    "$APP" run --quiet --scene $DEMO/workcell.turtle --task $TASK --robot "$WORK/shapes.urdf"
  measure "ontology of 20,000 classes, \`ezskiros gen\`" "20,000 classes and properties" \
    "$APP" gen --owl "$WORK/classes.ttl" --out "$WORK/gen" --name classes --quiet
  measure "its header, \`g++ -fsyntax-only\`" "20,000 classes and properties" \
    g++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/classes.cpp"
  measure "its header, \`clang++ -fsyntax-only\`" "20,000 classes and properties" \
    clang++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/classes.cpp"
  measure "subclass chain 100 deep, header, \`g++ -fsyntax-only\`" "depth 100" \
    g++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/chain.cpp"
  measure "subclass chain 100 deep, header, \`clang++ -fsyntax-only\`" "depth 100" \
    clang++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/chain.cpp"
  measure "lattice of 1,200 classes, 816,600 paths, header, \`g++ -fsyntax-only\`" "1,000,000 paths" \
    g++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/lattice.cpp"
  measure "lattice of 1,200 classes, 816,600 paths, header, \`clang++ -fsyntax-only\`" "1,000,000 paths" \
    clang++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/lattice.cpp"
  measure "99 classes of 1,000 parents each, 99,099 join IRIs, \`ezskiros gen\`" "100,000 IRIs" \
    "$APP" gen --owl "$WORK/fan.ttl" --out "$WORK/gen" --name fan --quiet
  measure "its header, \`g++ -fsyntax-only\`" "100,000 IRIs" \
    g++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/fan.cpp"
  measure "its header, \`clang++ -fsyntax-only\`" "100,000 IRIs" \
    clang++ -std=c++20 -fsyntax-only -Iinclude -I"$WORK/gen" "$WORK/gen/fan.cpp"
  measure "the demo with those classes loaded too, \`ezskiros check\`" "100,000 IRIs" \
    "$APP" check --scene $DEMO/workcell.turtle --task $TASK --ontology ontologies/ezskiros.ttl "$WORK/fan.ttl"
)

{
  echo "<!-- limits:begin (written by bench/limits/run.sh; do not edit by hand) -->"
  echo "Measured by \`bench/limits/run.sh\` on $(date -u +%Y-%m-%d): $(nproc) cores, $(g++ --version | head -1),"
  echo "$(clang++ --version | head -1). One run each; wall time and peak resident memory of the command."
  echo
  echo "| input at the limit | limit | time | peak memory |"
  echo "|---|---|---|---|"
  printf '%s\n' "$rows"
  echo "<!-- limits:end -->"
} > "$WORK/table.md"
awk -v table="$WORK/table.md" '
  /<!-- limits:begin/ { while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- limits:end -->/ { skip = 0; next }
  !skip { print }' docs/hardening.md > "$WORK/hardening.md"
cp "$WORK/hardening.md" docs/hardening.md
cat "$WORK/table.md"

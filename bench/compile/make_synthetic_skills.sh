#!/bin/sh
# K skills of M conditions each over the synthetic ontology of make_ontology.sh (N classes): every condition
# relates two parameters whose classes fit the property's domain and range, so the file compiles. Conditions
# cycle through the first P properties (default N/2, all of them): with a small P the same skills use the same
# few classes whatever N is; with P = N/2 every parameter can be of a class no other parameter has.
# Usage: make_synthetic_skills.sh N K M [P] > skills.cpp
set -eu
N=$1
K=$2
M=$3
P=${4:-$((N / 2))}
awk -v n="$N" -v k="$K" -v m="$M" -v props="$P" 'BEGIN {
  print "#include <ezskiros/ezskiros.hpp>"
  print "#include <ezskiros/onto/synthetic.hpp>"
  for (s = 0; s < k; s++) {
    printf "struct S%d : ezs::Skill<S%d> {\n  static constexpr std::string_view name = \"s%d\";\n", s, s, s
    printf "  constexpr void description() {\n"
    body = ""
    decl = ""
    for (c = 0; c < m; c++) {
      p = (s * m + c) % props
      d = p % n
      r = (p * 7) % n
      decl = decl sprintf("  EZS_REQUIRED(synthetic::C%d, A%d);\n  EZS_REQUIRED(synthetic::C%d, B%d);\n", d, c, r, c)
      body = body sprintf("    pre += A%d.p%d(B%d);\n", c, p, c)
    }
    printf "%s  }\n%s};\nEZS_SKILL_CHECK(S%d);\n", body, decl, s
  }
}' | awk '/constexpr void description/ { hold = 1 } { print }'

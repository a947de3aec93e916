#!/bin/sh
# K skills of M conditions each over the synthetic ontology of make_ontology.sh (N classes): every condition
# relates two parameters whose classes fit the property's domain and range, so the file compiles.
# Usage: make_synthetic_skills.sh N K M > skills.cpp
set -eu
N=$1
K=$2
M=$3
awk -v n="$N" -v k="$K" -v m="$M" 'BEGIN {
  print "#include <ezskiros/ezskiros.hpp>"
  print "#include <ezskiros/onto/synthetic.hpp>"
  for (s = 0; s < k; s++) {
    printf "struct S%d : ezs::Skill<S%d> {\n  static constexpr std::string_view name = \"s%d\";\n", s, s, s
    printf "  constexpr void description() {\n"
    body = ""
    decl = ""
    for (c = 0; c < m; c++) {
      p = (s * m + c) % int(n / 2)
      d = p % n
      r = (p * 7) % n
      decl = decl sprintf("  EZS_REQUIRED(synthetic::C%d, A%d);\n  EZS_REQUIRED(synthetic::C%d, B%d);\n", d, c, r, c)
      body = body sprintf("    pre += A%d.p%d(B%d);\n", c, p, c)
    }
    printf "%s  }\n%s};\nEZS_SKILL_CHECK(S%d);\n", body, decl, s
  }
}' | awk '/constexpr void description/ { hold = 1 } { print }'

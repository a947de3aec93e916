#include "ezskiros/runtime/literals.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::runtime {

namespace {
/// [+-]? (digits (. digits?)? | . digits) ([eE] [+-]? digits)?   (the exponent only when allowed)
bool xsd_number_syntax(const std::string& s, bool exponent) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > from;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const bool whole = digits();
  bool fraction = false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (!whole && !fraction) return false;
  if (exponent && i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}
}  // namespace

std::string literal_problem(const std::string& lexical, const std::string& dt) {
  const std::string xsd = ontology::vocab::xsd;
  if (dt.rfind(xsd, 0) != 0) return {};
  const std::string local = dt.substr(xsd.size());
  char* end = nullptr;
  if (local == "float" || local == "double" || local == "decimal") {
    // XSD's lexical space, not strtod's: no hex floats, no "inf"/"nan"/"infinity", no spaces; decimal has
    // no exponent and no special values. (Whether the value is finite is scene_value_checks' question.)
    const bool special =
        local != "decimal" && (lexical == "INF" || lexical == "+INF" || lexical == "-INF" || lexical == "NaN");
    return special || xsd_number_syntax(lexical, local != "decimal") ? "" : "is not a number";
  }
  if (local == "int" || local == "integer" || local == "long" || local == "short" || local == "nonNegativeInteger") {
    (void)std::strtoll(lexical.c_str(), &end, 10);
    return lexical.empty() || end != lexical.c_str() + lexical.size() ? "is not an integer" : "";
  }
  if (local == "boolean" && lexical != "true" && lexical != "false" && lexical != "1" && lexical != "0")
    return "is not a boolean";
  return {};
}

std::string literal_text(const literal_value& v) {
  switch (v.kind) {
    case value_kind::boolean:
      return v.boolean ? "true" : "false";
    case value_kind::number:
    case value_kind::integer:
      return number_text(v.number);
    default:
      return std::string(v.text);
  }
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace ezs::runtime

#include "ezskiros/runtime/literals.hpp"

#include <cmath>
#include <cstdlib>

#include "ezskiros/codegen/rdf_graph.hpp"

namespace ezs::runtime {

std::string literal_problem(const std::string& lexical, const std::string& dt) {
  const std::string xsd = codegen::vocab::xsd;
  if (dt.rfind(xsd, 0) != 0) return {};
  const std::string local = dt.substr(xsd.size());
  char* end = nullptr;
  if (local == "float" || local == "double" || local == "decimal") {
    const double v = std::strtod(lexical.c_str(), &end);
    if (lexical.empty() || end != lexical.c_str() + lexical.size() || (std::isnan(v) && lexical != "NaN"))
      return "is not a number";
    return {};
  }
  if (local == "int" || local == "integer" || local == "long" || local == "short" || local == "nonNegativeInteger") {
    (void)std::strtoll(lexical.c_str(), &end, 10);
    return lexical.empty() || end != lexical.c_str() + lexical.size() ? "is not an integer" : "";
  }
  if (local == "boolean" && lexical != "true" && lexical != "false" && lexical != "1" && lexical != "0")
    return "is not a boolean";
  return {};
}

}  // namespace ezs::runtime

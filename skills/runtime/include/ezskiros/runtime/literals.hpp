// Whether a literal's text is a value of an XSD datatype (the datatypes ezskiros types; others pass).
#pragma once

#include <string>

namespace ezs::runtime {

/// Why `lexical` is not a value of the XSD datatype `datatype_iri` ("is not a number"), or empty if it is.
std::string literal_problem(const std::string& lexical, const std::string& datatype_iri);

}  // namespace ezs::runtime

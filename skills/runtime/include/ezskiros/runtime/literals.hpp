// Literals as text: whether a literal's text is a value of an XSD datatype (the datatypes ezskiros types; others
// pass), and the text of a literal written in C++.
#pragma once

#include <string>

#include <ezskiros/dsl/records.hpp>

namespace ezs::runtime {

/// Why `lexical` is not a value of the XSD datatype `datatype_iri` ("is not a number"), or empty if it is.
std::string literal_problem(const std::string& lexical, const std::string& datatype_iri);

/// A literal written in C++ (a specify or a default) as the text a binding holds: "true", "0.5", "Empty".
std::string literal_text(const literal_value& v);

}  // namespace ezs::runtime

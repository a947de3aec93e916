// Literals as text: whether a literal's text is a value of an XSD datatype (the datatypes ezskiros types; others
// pass), the text of a literal written in C++, and of a number in a message.
#pragma once

#include <string>

#include <ezskiros/dsl/records.hpp>

namespace ezs::runtime {

/// Why `lexical` is not a value of the XSD datatype `datatype_iri` ("is not a number"), or empty if it is.
std::string literal_problem(const std::string& lexical, const std::string& datatype_iri);

/// A literal written in C++ (a specify or a default) as the text a binding holds: "true", "0.5", "Empty".
std::string literal_text(const literal_value& v);

/// A number as a message shows it: "2", "0.5", "1e+06" (six significant digits, printf's %g), where
/// std::to_string would print "2.000000".
std::string number_text(double v);

}  // namespace ezs::runtime

// Text that goes into generated C++: every string from an ontology file, a file name or the command line
// passes through one of these before it reaches a header. Each is designed from C++'s lexical rules, so no
// input can end a comment, splice a line, open a directive, or put a control or bidi character into a header
// (docs/hardening.md, "Generated headers").
#pragma once

#include <string>
#include <string_view>

namespace ezs::codegen {

/// A C++ string literal holding exactly `bytes`: printable ASCII as itself, everything else (controls,
/// non-ASCII bytes, invalid UTF-8) as a three-digit octal escape, `"` and `\` escaped, and `?` escaped so
/// that no trigraph can form.
std::string cpp_string_literal(std::string_view bytes);

/// `text` made safe to stand after `//` on one line: line breaks and tabs become spaces; other control
/// characters, bidi controls, line/paragraph separators and byte-order marks become `<U+XXXX>`; bytes that
/// are not UTF-8 become `<0xNN>`; `\` becomes `<U+005C>` (a backslash before a line end splices the next
/// line into the comment) and a `?` after a `?` becomes `<U+003F>` (no trigraph); trailing spaces go.
std::string cpp_comment_text(std::string_view text);

}  // namespace ezs::codegen

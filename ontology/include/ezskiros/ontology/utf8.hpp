// UTF-8 (RFC 3629): decoding one code point, and whether text is well-formed: no overlong forms, no
// surrogate code points (U+D800..U+DFFF, which a Turtle escape such as \uD800 would otherwise put into
// generated headers), nothing past U+10FFFF.
#pragma once

#include <cstddef>
#include <string_view>

namespace ezs::ontology {

/// Decodes the code point at s[i] into `cp` and advances `i` past it; false (and `i` unchanged) when the
/// sequence there is ill-formed.
inline bool next_code_point(std::string_view s, std::size_t& i, char32_t& cp) {
  const auto b = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  if (b < 0x80) {
    cp = b;
    ++i;
    return true;
  }
  if (b >= 0xC2 && b <= 0xDF) {
    n = 1;
    cp = b & 0x1F;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 2;
    cp = b & 0x0F;
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 3;
    cp = b & 0x07;
  } else {
    return false;
  }
  for (std::size_t k = 1; k <= n; ++k) {
    if (i + k >= s.size()) return false;
    const auto c = static_cast<unsigned char>(s[i + k]);
    if ((c & 0xC0) != 0x80) return false;
    cp = (cp << 6) | (c & 0x3F);
  }
  const bool overlong = (n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000);
  if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return false;
  i += n + 1;
  return true;
}

/// The byte offset of the first ill-formed sequence in `s`, or npos.
inline std::size_t first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  char32_t cp = 0;
  while (i < s.size())
    if (!next_code_point(s, i, cp)) return i;
  return std::string_view::npos;
}

}  // namespace ezs::ontology

// A string usable as a template argument: `ezs::remap<"PlacingLocation">(Target)`.
#pragma once

#include <cstddef>
#include <string_view>

namespace ezs {

template <std::size_t N>
struct fixed_string {
  char data[N]{};
  constexpr fixed_string(const char (&s)[N]) {  // NOLINT(google-explicit-constructor): written as a literal
    for (std::size_t i = 0; i < N; ++i) data[i] = s[i];
  }
  /// From text known at compile time: `fixed_string<s.size() + 1>(s)`, for a diagnostic's template argument.
  constexpr explicit fixed_string(std::string_view s) {
    for (std::size_t i = 0; i + 1 < N; ++i) data[i] = s[i];
  }
  [[nodiscard]] constexpr std::string_view view() const { return {data, N - 1}; }
};

}  // namespace ezs

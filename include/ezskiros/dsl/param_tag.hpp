// A skill's parameter as a type, found from its record: the tag type EZS_REQUIRED & co. declare
// (`Place::ezs_param_PlacingLocation`). What the compile-time diagnostics name a parameter by, when a check found
// it by index in a record: a remap's did-you-mean (child_checks.hpp) and a description finding (check.hpp).
#pragma once

#include <utility>

#include <ezskiros/dsl/param.hpp>
#include <ezskiros/dsl/skill_info.hpp>

namespace ezs::detail {

/// The tag type of parameter `I` of `S`, found by its line among the conversion functions of `S` and of the skills
/// it extends (param_lookup, EZS_PARAM_); `none` where the lookup finds nothing or is ambiguous.
template <class S, int I>
struct param_tag {
  using type = none;
};
template <class S, int I>
requires(I >= 0) && requires(const S& s) {
  param_lookup::tag(s,
                    line_tag<skill_info_v<S>.params[I].at.line, __builtin_strlen(skill_info_v<S>.params[I].at.file)>{});
}
struct param_tag<S, I> {
  using type = decltype(param_lookup::tag(
      std::declval<const S&>(),
      line_tag<skill_info_v<S>.params[I].at.line, __builtin_strlen(skill_info_v<S>.params[I].at.file)>{}));
};

}  // namespace ezs::detail

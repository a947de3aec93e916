// The trace of a skill at run time: its description as plain records, produced by running the same
// constexpr description() the compiler checks. The launch checker and the skill manager consume it.
#pragma once

#include <string_view>
#include <vector>

#include <ezskiros/dsl/check.hpp>

namespace ezs {

struct skill_trace {
  std::string_view name;
  std::vector<param_record> params;
  std::vector<condition_record> pre, hold, post;

  [[nodiscard]] const std::vector<condition_record>& set(condition_set_id id) const {
    return id == condition_set_id::pre ? pre : id == condition_set_id::hold ? hold : post;
  }
  /// The parameter called `name`, or -1.
  [[nodiscard]] int param_index(std::string_view param_name) const {
    for (std::size_t i = 0; i < params.size(); ++i)
      if (params[i].name == param_name) return static_cast<int>(i);
    return -1;
  }
  /// The view the rules of description_rules.hpp run on.
  [[nodiscard]] description_view view() const {
    return {params.data(), params.size(), {pre.data(), hold.data(), post.data()}, {pre.size(), hold.size(), post.size()}};
  }
};

template <skill_description S>
skill_trace trace_of() {
  S skill;
  skill.description();
  skill_trace t;
  t.name = S::name;
  for (std::size_t i = 0; i < skill.param_count(); ++i) t.params.push_back(skill.param(i).ezs_record);
  t.pre.assign(skill.pre.begin(), skill.pre.end());
  t.hold.assign(skill.hold.begin(), skill.hold.end());
  t.post.assign(skill.post.begin(), skill.post.end());
  return t;
}

}  // namespace ezs

// The skills a launcher knows, by name: their records (skill_info.hpp) and how to build their trees. Built from
// the launcher's type list, so the same skills are checked at compile time and found at launch.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <ezskiros/dsl/tree_report.hpp>
#include <ezskiros/ezskiros.hpp>

namespace ezs::runtime {

struct RegisteredSkill {
  const skill_info* info = nullptr;
  any_tree (*tree)(const LaunchConfig&) = nullptr;  // empty for primitives
  bool compound = false;
  bool configured = false;  // its tree depends on launch configuration
};

class SkillRegistry {
 public:
  template <skill_description S>
  void add() {
    RegisteredSkill r;
    r.info = &skill_info_v<S>;
    r.tree = &tree_of<S>;
    r.compound = static_compound<S> || configured_compound<S>;
    r.configured = configured_compound<S>;
    skills_[std::string(S::name)] = r;
  }
  [[nodiscard]] const RegisteredSkill* find(std::string_view name) const {
    auto it = skills_.find(std::string(name));
    return it == skills_.end() ? nullptr : &it->second;
  }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [n, s] : skills_) out.push_back(n);
    return out;
  }

 private:
  std::map<std::string, RegisteredSkill> skills_;
};

template <skill_description... S>
SkillRegistry make_registry() {
  static_assert(check_descriptions<S...>());  // the launcher's skill list triggers the compile-time checks
  SkillRegistry r;
  (r.add<S>(), ...);
  return r;
}

}  // namespace ezs::runtime

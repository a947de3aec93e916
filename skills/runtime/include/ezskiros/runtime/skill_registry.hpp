// The skills a launcher knows, by name: their records (skill_info.hpp) and how to build their trees. Built from
// the launcher's type list, so the same skills are checked at compile time and found at launch.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <ezskiros/dsl/start_values.hpp>
#include <ezskiros/dsl/tree_report.hpp>
#include <ezskiros/ezskiros.hpp>

#include "ezskiros/runtime/primitive.hpp"

namespace ezs::runtime {

struct RegisteredSkill {
  const skill_info* info = nullptr;
  any_tree (*tree)(const LaunchConfig&) = nullptr;       // empty for primitives and trees built at start
  any_tree (*start_tree)(const StartValues&) = nullptr;  // trees built at start: from the parameters' values
  bool compound = false;
  bool configured = false;      // its tree depends on launch configuration
  bool built_at_start = false;  // its tree is built when it starts (start_values.hpp)
  /// Primitives: whether the program that runs the skills implements it, and, where this registry carries it,
  /// the implementation (a user's PrimitiveOf<S>; the library's come from library::primitives()).
  bool implemented = false;
  PrimitiveFactory implementation;
};

class SkillRegistry {
 public:
  /// Adds skill S (its description). Two skills with one name are an error, never a replacement: throws
  /// std::invalid_argument (a launcher's list is checked at compile time instead).
  template <skill_description S>
  void add(bool implemented = false) {
    RegisteredSkill r;
    r.info = &skill_info_v<S>;
    r.tree = &tree_of<S>;
    r.start_tree = &start_tree_of<S>;
    r.compound = static_compound<S> || configured_compound<S> || start_compound<S>;
    r.configured = configured_compound<S>;
    r.built_at_start = start_compound<S>;
    r.implemented = implemented;
    if (!skills_.emplace(std::string(S::name), r).second)
      throw std::invalid_argument("two skills are named '" + std::string(S::name) +
                                  "' [docs/troubleshooting.md#duplicate-skill]");
  }
  /// Adds the skill that implementation I implements, with I as its implementation.
  template <primitive_implementation I>
  void add_implementation() {
    add<typename I::skill_type>(true);
    skills_.at(std::string(I::skill_type::name)).implementation = [] { return std::make_unique<I>(); };
  }
  /// The implementations this registry carries, by skill name.
  [[nodiscard]] std::map<std::string, PrimitiveFactory> implementations() const {
    std::map<std::string, PrimitiveFactory> out;
    for (const auto& [n, s] : skills_)
      if (s.implementation) out.emplace(n, s.implementation);
    return out;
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

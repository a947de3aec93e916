// A launcher for your own skills: `int main(int argc, char** argv) { return ezs::launch<InspectImpl, Pick>(argc, argv);
// }` The list holds skill descriptions and primitive implementations (ezs::runtime::PrimitiveOf<S>, which stand for
// their skill S). At compile time every skill's description is checked, no two skills (yours and the library's) share a
// name, and every primitive you list has an implementation. At launch the same program offers `check` and `run` (with
// the library's primitives in the simulated workcell), with the command line of `ezskiros` (docs/commands.md). Link
// ezskiros::launcher.
#pragma once

#include <ezskiros/library/registry.hpp>

#include <boost/hana/concat.hpp>
#include <boost/hana/contains.hpp>
#include <boost/hana/filter.hpp>
#include <boost/hana/not.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>
#include <boost/hana/unpack.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <type_traits>

#include "ezskiros/app/command_line.hpp"
#include "ezskiros/app/launch_commands.hpp"

namespace ezs {

namespace detail {
namespace hana = boost::hana;

/// The skill a launcher list item stands for: an implementation's skill, or the description itself.
template <class T>
struct launch_skill {
  using type = T;
};
template <runtime::primitive_implementation T>
struct launch_skill<T> {
  using type = typename T::skill_type;
};
template <class T>
using launch_skill_t = typename launch_skill<T>::type;

template <class T>
concept launch_item = skill_description<launch_skill_t<T>>;

template <class... S>
constexpr auto types_of(library::skill_list<S...>) {
  return hana::tuple_t<S...>;
}
inline constexpr auto library_skills =
    hana::concat(types_of(library::primitive_skills{}), types_of(library::compound_skills{}));

template <class S>
inline constexpr bool is_library_skill = decltype(hana::contains(library_skills, hana::type_c<S>))::value;

/// The skills of the list that are not the library's own (listing library::Pick again adds nothing).
template <class... Items>
constexpr auto own_skills() {
  return hana::filter(hana::tuple_t<launch_skill_t<Items>...>,
                      [](auto t) { return hana::not_(hana::contains(library_skills, t)); });
}

/// Every description is clean and no two skills, the library's and yours, share a name.
template <class... Items>
consteval bool launch_list_is_clean() {
  return hana::unpack(hana::concat(library_skills, own_skills<Items...>()),
                      [](auto... t) { return check_descriptions<typename decltype(t)::type...>(); });
}

/// No two skills, the library's and yours, share a name (docs/troubleshooting.md#duplicate-skill): a task
/// could not tell them apart, and yours would silently stand in for the library's.
template <class... Items>
concept no_two_skills_share_a_name = hana::unpack(hana::concat(library_skills, own_skills<Items...>()), [](auto... t) {
  return names_unique<typename decltype(t)::type...>();
});

/// A primitive description in the list needs its implementation (a PrimitiveOf<S>) in the list too.
template <class Item, class... Items>
consteval bool is_implemented_if_primitive() {
  using S = launch_skill_t<Item>;
  if constexpr (runtime::primitive_implementation<Item> || static_compound<S> || configured_compound<S> ||
                is_library_skill<S>) {
    return true;
  } else {
    return ((runtime::primitive_implementation<Items> && std::is_same_v<launch_skill_t<Items>, S>) || ...);
  }
}
/// Named for the compiler's message: `primitive_has_an_implementation_in_the_list<YourSkill, ...>` (see
/// docs/troubleshooting.md#missing-primitive). A constraint, so that the editor shows it at the call.
template <class Item, class... Items>
concept primitive_has_an_implementation_in_the_list = is_implemented_if_primitive<Item, Items...>();

template <class... Items>
void add_items(runtime::SkillRegistry& r) {
  auto add = [&r]<class Item>() {
    if constexpr (runtime::primitive_implementation<Item>)
      r.add_implementation<Item>();
    else if constexpr (!is_library_skill<Item>)
      r.add<Item>();
  };
  (add.template operator()<Items>(), ...);
}
}  // namespace detail

template <detail::launch_item... Items>
requires detail::no_two_skills_share_a_name<Items...> &&
    (detail::primitive_has_an_implementation_in_the_list<Items, Items...>&&...) int launch(int argc, char** argv) {
  static_assert(detail::launch_list_is_clean<Items...>(),
                "ezskiros: the launcher's skill list has a description error");
  static runtime::SkillRegistry skills = [] {
    runtime::SkillRegistry r = library::registry();
    detail::add_items<Items...>(r);
    return r;
  }();
  const std::string name = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "launcher";
  const app::Program program{name, {app::check_command(skills), app::run_command(skills)}, ""};
  return app::run(program, app::arguments(argc, argv), std::cout, std::cerr);
}

}  // namespace ezs

// The skill library as the `ezskiros` command knows it.
#pragma once

#include <ezskiros/library/pick_and_place_each.hpp>
#include <ezskiros/library/pick_place.hpp>
#include <ezskiros/library/stow.hpp>

#include "ezskiros/runtime/skill_registry.hpp"

namespace ezs::library {

template <class... S>
struct skill_list {};

/// The library's primitive skills: implemented by library::primitives() (skills/library/src/primitives.cpp).
using primitive_skills =
    skill_list<MoveArm, GripperOpen, GripperClose, WmSetRelation, WmSetProperties, WmMoveObject, WmAddElement>;
/// The library's compound skills.
using compound_skills = skill_list<Pick, Place, PickAndPlace, PickAndPlaceEach, Stow>;

namespace detail {
template <class... P, class... C>
runtime::SkillRegistry make(skill_list<P...>, skill_list<C...>) {
  static_assert(check_descriptions<P..., C...>());
  runtime::SkillRegistry r;
  (r.add<P>(/*implemented=*/true), ...);
  (r.add<C>(), ...);
  return r;
}
}  // namespace detail

inline runtime::SkillRegistry registry() {
  return detail::make(primitive_skills{}, compound_skills{});
}

}  // namespace ezs::library

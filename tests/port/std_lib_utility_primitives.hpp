// A port of the descriptions of skiros2_std_lib's world-model utility primitives, as a SkiROS2 user would write
// them in the DSL. Upstream: RobotLabLTH/skiros2_std_lib, skiros2_std_skills/skiros2_std_skills/
// utility_primitives.py (Wait, WmSetRelation, WmSetProperties, WmMoveObject, Counter; the primitives wait,
// wm_set_relation, wm_set_properties, wm_move_object, wm_move_and_transform_object, counter). Descriptions
// only: the names are the primitives' (SkiROS2's second setDescription argument), one type per implementation.
// What differs from upstream, and why, is said at each skill.
#pragma once

#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

namespace port::std_lib {

/// Wait: addParam("Duration", 0.0, Required). A required parameter with a default: a caller may leave it.
struct Wait : ezs::Skill<Wait> {
  static constexpr std::string_view name = "wait";
  EZS_REQUIRED(ezs::xsd::float_, Duration, 0.0);
  constexpr void description() {}
};

/// WmSetRelation: Src, Relation (a property name, `str` upstream), Dst, RelationState (default True).
/// `Relation.relates(Src, Dst)` is the DSL's addition: the launch checks hold the property's domain and range
/// against the elements given.
struct WmSetRelation : ezs::Skill<WmSetRelation> {
  static constexpr std::string_view name = "wm_set_relation";
  EZS_REQUIRED(sumo::Object, Src);
  EZS_REQUIRED(ezs::property_term, Relation);
  EZS_REQUIRED(sumo::Object, Dst);
  EZS_REQUIRED(ezs::xsd::boolean, RelationState, true);
  constexpr void description() { Relation.relates(Src, Dst); }
};

/// WmSetProperties: upstream takes `Properties`, a dict of property to value. The DSL has no dict parameter;
/// one property and its value are the port (a dict of n properties is n of these in a sequence), so the value
/// is typed by the property's range.
struct WmSetProperties : ezs::Skill<WmSetProperties> {
  static constexpr std::string_view name = "wm_set_properties";
  EZS_REQUIRED(sumo::Object, Src);
  EZS_REQUIRED(ezs::property_term, Property);
  EZS_REQUIRED(ezs::xsd::literal, Value);
  constexpr void description() { Property.relates(Src, Value); }
};

/// WmMoveObject: StartLocation (inferred from the object's spatial relation), TargetLocation (optional: the
/// start location when not given), Object, Relation (default "skiros:contain"). Upstream's post-condition is
/// commented out; so is it here.
struct WmMoveObject : ezs::Skill<WmMoveObject> {
  static constexpr std::string_view name = "wm_move_object";
  EZS_INFERRED(sumo::Object, StartLocation);
  EZS_OPTIONAL(sumo::Object, TargetLocation);
  EZS_REQUIRED(sumo::Object, Object);
  EZS_REQUIRED(ezs::property_term, Relation, skiros::contain{});
  constexpr void description() {
    pre += StartLocation.spatiallyRelated(Object);
    Relation.relates(TargetLocation, Object);  // the relation it writes: TargetLocation Relation Object
  }
};

/// wm_move_and_transform_object: the same description as wm_move_object (upstream sets WmMoveObject on both);
/// here, a skill that extends it, under its own name.
struct WmMoveAndTransformObject : WmMoveObject {
  static constexpr std::string_view name = "wm_move_and_transform_object";
};

/// Counter: addParam("CountTarget", int, Required): a type, no default.
struct Counter : ezs::Skill<Counter> {
  static constexpr std::string_view name = "counter";
  EZS_REQUIRED(ezs::xsd::int_, CountTarget);
  constexpr void description() {}
};

}  // namespace port::std_lib

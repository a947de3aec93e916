#!/bin/sh
# Writes a compound skill whose sequence has N children (four child skill types, each child with remaps and
# specifies), checked with EZS_SKILL_CHECK, and its record for EZS_BENCH_REGISTERED (registered.sh).
# Usage: make_tree.sh N > file.cpp
set -eu
N=$1
cat <<'HEAD'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>
struct WmMoveObject : ezs::Skill<WmMoveObject> {
  static constexpr std::string_view name = "wm_move_object";
  EZS_REQUIRED(skiros::Location, StartLocation);
  EZS_REQUIRED(skiros::Location, TargetLocation);
  EZS_REQUIRED(skiros::Manipulatable, Object);
  constexpr void description() { pre += StartLocation.contain(Object); post += TargetLocation.contain(Object); }
};
struct WmSetRelation : ezs::Skill<WmSetRelation> {
  static constexpr std::string_view name = "wm_set_relation";
  EZS_REQUIRED(skiros::Location, Src);
  EZS_REQUIRED(ezs::property_term, Relation);
  EZS_REQUIRED(skiros::Location, Dst);
  EZS_OPTIONAL(ezs::xsd::boolean, RelationState);
  constexpr void description() {}
};
struct Grasp : ezs::Skill<Grasp> {
  static constexpr std::string_view name = "grasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { post += Gripper.contain(Object); }
};
struct Release : ezs::Skill<Release> {
  static constexpr std::string_view name = "release";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { post += ~Gripper.contain(Object); }
};
struct Big : ezs::Skill<Big> {
  static constexpr std::string_view name = "big";
  EZS_REQUIRED(skiros::Container, Container);
  EZS_REQUIRED(skiros::Location, Spot);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += Container.contain(Object); }
  constexpr auto expand() const {
    return ezs::sequence(
HEAD
i=0
while [ "$i" -lt "$N" ]; do
  sep=","
  [ "$i" -eq $((N - 1)) ] && sep=""
  case $((i % 4)) in
    0) echo "      ezs::child<WmMoveObject>(ezs::remap<\"StartLocation\">(Container), ezs::remap<\"TargetLocation\">(Spot))$sep" ;;
    1) echo "      ezs::child<WmSetRelation>(ezs::remap<\"Src\">(Spot), ezs::specify<\"Relation\">(skiros::contain{}), ezs::remap<\"Dst\">(Container), ezs::specify<\"RelationState\">(true))$sep" ;;
    2) echo "      ezs::child<Grasp>()$sep" ;;
    3) echo "      ezs::child<Release>()$sep" ;;
  esac
  i=$((i + 1))
done
cat <<'TAIL'
    );
  }
};
EZS_SKILL_CHECK(Big);
TAIL
"$(dirname "$0")/registered.sh" Big

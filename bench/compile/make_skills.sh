#!/bin/sh
# Writes a translation unit of K skills with M conditions each over the project ontology, every skill
# checked with EZS_SKILL_CHECK; with EZS_BENCH_REGISTERED, each skill's record taken as a launcher's registry takes
# it (registered.sh). Usage: make_skills.sh K M > file.cpp
set -eu
K=$1
M=$2
cat <<'HEAD'
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>
HEAD
k=0
while [ "$k" -lt "$K" ]; do
  echo "struct Skill$k : ezs::Skill<Skill$k> {"
  echo "  static constexpr std::string_view name = \"skill$k\";"
  echo "  EZS_INFERRED(cora::Robot, Robot);"
  echo "  EZS_INFERRED(skiros::Location, ObjectLocation);"
  echo "  EZS_INFERRED(skiros::GraspingPose, GraspPose);"
  echo "  EZS_REQUIRED(skiros::Product, Object);"
  echo "  EZS_REQUIRED(rparts::GripperEffector, Gripper);"
  echo "  EZS_OPTIONAL(skiros::ApproachPose, ApproachPose);"
  echo "  constexpr void description() {"
  m=0
  while [ "$m" -lt "$M" ]; do
    case $((m % 10)) in
      0) echo "    pre += ObjectLocation.contain(Object);" ;;
      1) echo "    pre += Object.hasA(GraspPose);" ;;
      2) echo "    pre += ~Gripper.contain(Object);" ;;
      3) echo "    pre += Gripper.ContainerState() == \"Empty\";" ;;
      4) echo "    pre += skiros::at(Robot, ObjectLocation);" ;;
      5) echo "    hold += Robot.at(ObjectLocation);" ;;
      6) echo "    post += Gripper.contain(Object);" ;;
      7) echo "    post += Object.Weight() < $((m + 1)).5;" ;;
      8) echo "    pre += Object.hasA(ApproachPose);" ;;
      9) echo "    post += ~ObjectLocation.contain(Object);" ;;
    esac
    m=$((m + 1))
  done
  echo "  }"
  echo "};"
  echo "EZS_SKILL_CHECK(Skill$k);"
  k=$((k + 1))
done
"$(dirname "$0")/registered.sh" $(seq -f "Skill%g" 0 $((K - 1)))

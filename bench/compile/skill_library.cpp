// A fixed point of the compile-time benchmark: the project's own skill library (skills/library: the
// primitives, pick, place and the pick-and-place tree over the project ontology), every description checked.
#include <ezskiros/library/pick_place.hpp>

using namespace ezs::library;
static_assert(ezs::check_descriptions<MoveArm, GripperOpen, GripperClose, WmSetRelation, WmSetProperties, WmMoveObject,
                                      Pick, Place, PickAndPlace>());

#ifdef EZS_BENCH_REGISTERED  // the records a launcher's registry takes (bench/compile/registered.sh)
constexpr const ezs::skill_info* registered[] = {
    &ezs::skill_info_v<MoveArm>,       &ezs::skill_info_v<GripperOpen>,     &ezs::skill_info_v<GripperClose>,
    &ezs::skill_info_v<WmSetRelation>, &ezs::skill_info_v<WmSetProperties>, &ezs::skill_info_v<WmMoveObject>,
    &ezs::skill_info_v<Pick>,          &ezs::skill_info_v<Place>,           &ezs::skill_info_v<PickAndPlace>};
#endif

int main() {
  return 0;
}

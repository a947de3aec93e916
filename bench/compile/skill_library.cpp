// A fixed point of the compile-time benchmark: the project's own skill library (skills/library: the
// primitives, pick, place and the pick-and-place tree over the project ontology), every description checked.
#include <ezskiros/library/pick_place.hpp>

using namespace ezs::library;
static_assert(ezs::check_descriptions<MoveArm, GripperOpen, GripperClose, WmSetRelation, WmSetProperties, WmMoveObject,
                                      Pick, Place, PickAndPlace>());

int main() {
  return 0;
}

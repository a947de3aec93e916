// SkiROS2's frame tree: an element's pose (PositionX..Z, OrientationX..W) is given in the frame its
// skiros:BaseFrameId names; that name is another element's skiros:FrameId (SkiROS2 writes an element's own CURIE
// there, "skiros:Container-4"), or the element's CURIE or IRI. "", "world" and "map" are the world frame, as
// in SkiROS2's scenes, and so is a pose without BaseFrameId. The launch check reports a name no element has
// (unknown-frame) and a chain of frames that comes back to itself (frame-cycle); the simulation resolves world
// poses through the tree (sim_environment.cpp), so what is attached to an object moves with it.
#pragma once

#include <map>
#include <string>

#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// The frame an element's pose is given in.
struct BaseFrame {
  enum class Kind { world, element, unknown };
  Kind kind = Kind::world;
  std::string element;  // Kind::element: its id
  std::string name;     // the BaseFrameId as written
  int line = 0;         // where it was written (0: not written)
};

/// Frame names to elements, built once for a world model (a lookup per pose would be quadratic in big scenes).
class FrameIndex {
 public:
  explicit FrameIndex(const WorldModel& world);
  [[nodiscard]] BaseFrame base_frame(const Element& e) const;
  /// The element whose frame `e`'s pose is given in, or null (the world, or a name no element has).
  [[nodiscard]] const Element* parent(const WorldModel& world, const Element& e) const {
    const BaseFrame f = base_frame(e);
    return f.kind == BaseFrame::Kind::element ? world.find(f.element) : nullptr;
  }
  /// How many frames a walk up the tree follows at most: the launch check refuses cycles (frame-cycle); this
  /// only bounds the walk.
  static constexpr int max_depth = 64;
  /// The element a frame name stands for ("" when it is the world or no element).
  [[nodiscard]] std::string element_named(const std::string& name) const;
  /// Whether `name` is one of the names of the world frame ("", "world", "map").
  [[nodiscard]] static bool is_world(const std::string& name);

 private:
  std::map<std::string, std::string> by_name_;  // FrameId, CURIE and IRI -> element id
};

}  // namespace ezs::runtime

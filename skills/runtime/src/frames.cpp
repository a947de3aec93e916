#include "ezskiros/runtime/frames.hpp"

namespace ezs::runtime {

namespace {
const std::string kFrameId = "http://rvmi.aau.dk/ontologies/skiros.owl#FrameId";
const std::string kBaseFrameId = "http://rvmi.aau.dk/ontologies/skiros.owl#BaseFrameId";
}  // namespace

FrameIndex::FrameIndex(const WorldModel& world) {
  // An element's own names first; a FrameId another element also has as its CURIE names the element whose
  // FrameId it is (SkiROS2 keeps the two equal, so they agree in real scenes).
  for (const auto& [id, e] : world.elements()) {
    by_name_.emplace(id, id);
    by_name_.emplace(world.curie(id), id);
  }
  for (const auto& [id, e] : world.elements())
    for (const auto& d : e.data)
      if (d.property == kFrameId && !is_world(d.value.lexical)) by_name_[d.value.lexical] = id;
}

bool FrameIndex::is_world(const std::string& name) {
  return name.empty() || name == "world" || name == "map";
}

std::string FrameIndex::element_named(const std::string& name) const {
  if (is_world(name)) return {};
  auto it = by_name_.find(name);
  return it == by_name_.end() ? std::string() : it->second;
}

BaseFrame FrameIndex::base_frame(const Element& e) const {
  BaseFrame f;
  for (const auto& d : e.data)
    if (d.property == kBaseFrameId) {
      f.name = d.value.lexical;
      f.line = d.line;
      break;
    }
  if (is_world(f.name)) return f;
  f.element = element_named(f.name);
  f.kind = f.element.empty() ? BaseFrame::Kind::unknown : BaseFrame::Kind::element;
  return f;
}

}  // namespace ezs::runtime

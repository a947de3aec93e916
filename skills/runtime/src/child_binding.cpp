#include "ezskiros/runtime/child_binding.hpp"

#include "ezskiros/runtime/literals.hpp"

namespace ezs::runtime {

Binding bind_from_parent(const skill_info& skill, const binding_record* bindings, int binding_count,
                         const ParentValues& parent, const WorldModel& world) {
  Binding b(skill.param_count);
  auto value_of = [&](int parent_param) -> std::string {
    return parent.values != nullptr && parent_param >= 0 &&
                   static_cast<std::size_t>(parent_param) < parent.values->size()
               ? (*parent.values)[static_cast<std::size_t>(parent_param)]
               : std::string();
  };
  for (std::size_t p = 0; p < skill.param_count; ++p) {
    const std::string_view name = skill.params[p].name;
    const binding_record* rec = nullptr;
    for (int i = 0; i < binding_count; ++i)
      if (bindings[i].child_param == name) rec = &bindings[i];
    if (rec != nullptr) {
      switch (rec->kind) {
        case binding_kind::remap:
        case binding_kind::specify_param:
          b[p] = value_of(rec->parent_param);
          break;
        case binding_kind::specify_element:
          b[p] = world.expand(std::string(rec->element));
          break;
        case binding_kind::specify_term:
          b[p] = rec->term != nullptr ? std::string(rec->term->iri) : world.expand(std::string(rec->element));
          break;
        case binding_kind::specify_literal:
          b[p] = rec->element.empty() ? literal_text(rec->value) : std::string(rec->element);
          break;
      }
      continue;
    }
    for (std::size_t q = 0; q < parent.param_count; ++q)
      if (parent.params[q].name == name && !value_of(static_cast<int>(q)).empty()) b[p] = value_of(static_cast<int>(q));
    // What an earlier sibling grounded, except for an inferred parameter: the node grounds that from its own
    // pre-conditions (pick's ApproachPose is the cup's; place's, in the same tree, is the target's).
    if (!b[p].empty() || parent.shared == nullptr || skill.params[p].kind == param_kind::inferred) continue;
    if (auto it = parent.shared->find(std::string(name)); it != parent.shared->end()) b[p] = it->second;
  }
  return b;
}

}  // namespace ezs::runtime

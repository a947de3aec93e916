// The world-model utilities of the library, written as users write their primitives (ezs::runtime::PrimitiveOf<S>):
// each changes the world model in one step, through the context, which reports every change.
#include <ezskiros/library/primitives.hpp>
#include <ezskiros/library/world_model_primitives.hpp>

namespace ezs::library {

namespace {

using runtime::PrimitiveContext;
using runtime::PrimitiveOf;
using runtime::Status;

const std::string kContain(ezs::iri_v<skiros::contain>);

class WmMoveObjectImpl : public PrimitiveOf<WmMoveObject> {
 public:
  Status execute(PrimitiveContext& c) override {
    c.unrelate(c[skill.StartLocation], kContain, c[skill.Object]);
    c.relate(c[skill.TargetLocation], kContain, c[skill.Object]);
    return Status::success;
  }
};

class WmSetRelationImpl : public PrimitiveOf<WmSetRelation> {
 public:
  Status execute(PrimitiveContext& c) override {
    const bool set = c[skill.RelationState] != "false" && c[skill.RelationState] != "0";
    if (set)
      c.relate(c[skill.Src], c[skill.Relation], c[skill.Dst]);
    else
      c.unrelate(c[skill.Src], c[skill.Relation], c[skill.Dst]);
    return Status::success;
  }
};

class WmSetPropertiesImpl : public PrimitiveOf<WmSetProperties> {
 public:
  Status execute(PrimitiveContext& c) override {
    c.set_value(c[skill.Src], c[skill.Property], {c[skill.Value], ""});
    return Status::success;
  }
};

class WmAddElementImpl : public PrimitiveOf<WmAddElement> {
 public:
  Status execute(PrimitiveContext& c) override {
    const std::string element_class(ezs::iri_v<ezs::class_of_t<decltype(skill.Element)>>);
    if (!c[skill.Element].empty()) {
      failure = "Element is already bound to " + c.world.curie(c[skill.Element]) + "; wm_add_element adds a new one";
      return Status::failure;
    }
    if (!c.world.ontology().is_subclass(c[skill.Type], element_class)) {
      failure =
          c.world.curie(c[skill.Type]) + " is not a subclass of " + c.world.curie(element_class) + ", Element's class";
      return Status::failure;
    }
    c.create(skill.Element.ezs_index, c[skill.Type], c[skill.Container]);
    return Status::success;
  }
};

}  // namespace

std::map<std::string, runtime::PrimitiveFactory> world_model_primitives() {
  return {runtime::implementation_of<WmMoveObjectImpl>(), runtime::implementation_of<WmSetRelationImpl>(),
          runtime::implementation_of<WmSetPropertiesImpl>(), runtime::implementation_of<WmAddElementImpl>()};
}

}  // namespace ezs::library

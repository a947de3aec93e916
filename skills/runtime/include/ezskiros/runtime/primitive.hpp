// A primitive skill's implementation: what the executor calls while a primitive skill node runs.
#pragma once

#include <concepts>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include <ezskiros/dsl/skill_info.hpp>

#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/run_context.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// What a primitive sees: its parameters bound to elements, the world model, the environment.
struct PrimitiveContext {
  WorldModel& world;
  Environment& environment;
  ExecutionObserver& observer;
  const skill_info& skill;
  Binding& params;  // by parameter index: element IRIs, literal text, term IRIs (create() binds one)
  std::string path;
  /// The value of parameter `p`, a member of the skill's description: `c[skill.Target]` in a PrimitiveOf<S>
  /// (an element IRI, a literal's text or a term IRI; "" if unbound).
  template <class P>
  requires requires(const P& q) { q.ezs_index; }
  [[nodiscard]] const std::string& operator[](const P& p) const { return value_at(p.ezs_index); }
  /// The value of the parameter called `name` ("" if unbound): for code that has only the name.
  [[nodiscard]] const std::string& param(std::string_view name) const;
  [[nodiscard]] const std::string& value_at(int index) const;
  /// Applies world-model changes in one step and reports them.
  void relate(const std::string& s, const std::string& p, const std::string& o) const;
  void unrelate(const std::string& s, const std::string& p, const std::string& o) const;
  void set_value(const std::string& id, const std::string& p, const Literal& v) const;
  /// Adds an element of class `class_iri` (with the next SkiROS2-style id of its class) inside `container`
  /// (skiros:contain) and binds parameter `index` to it: how a primitive makes its post-condition
  /// `generate(P)` hold. Returns the new element's IRI.
  std::string create(int index, const std::string& class_iri, const std::string& container) const;
};

/// The calls, in order: on_start once; execute on every tick while it returns running; on_end once after
/// execute returned success or failure, or after on_preempt when its parent stops it.
class Primitive {
 public:
  virtual ~Primitive() = default;
  virtual Status on_start(PrimitiveContext&) { return Status::running; }
  virtual Status execute(PrimitiveContext&) = 0;
  virtual void on_preempt(PrimitiveContext&) {}
  virtual void on_end(PrimitiveContext&) {}
  /// Why it failed, when it did.
  std::string failure;
};

using PrimitiveFactory = std::function<std::unique_ptr<Primitive>()>;

/// The implementation of primitive skill S, written next to its description and passed to ezs::launch:
///
///   struct Inspect : ezs::Skill<Inspect> { ... EZS_REQUIRED(skiros::Product, Object); ... };
///   struct InspectImpl : ezs::runtime::PrimitiveOf<Inspect> {
///     Status execute(ezs::runtime::PrimitiveContext& c) override { ... c[skill.Object] ... }
///   };
///   int main(int argc, char** argv) { return ezs::launch<InspectImpl, Pick>(argc, argv); }
///
/// Its parameters are read through the description's members (`skill.Object`), so a misspelled one does not
/// compile.
template <class S>
class PrimitiveOf : public Primitive {
 public:
  using skill_type = S;

 protected:
  const S skill = S();  // value-initialized in place (no copy: its parameters know their owner)
};

template <class T>
concept primitive_implementation = std::derived_from<T, Primitive> && requires {
  typename T::skill_type;
} && std::derived_from<T, PrimitiveOf<typename T::skill_type>>;

/// The executor's entry for implementation I: its skill's name and a factory (Executor's primitives map).
template <primitive_implementation I>
std::pair<std::string, PrimitiveFactory> implementation_of() {
  return {std::string(I::skill_type::name), [] { return std::make_unique<I>(); }};
}

/// Sets a functional data value in the world model and reports it to the observer ("= id property \"value\""),
/// as every change the executor makes is reported: what a primitive's set_value and a lock do.
void set_value_reported(WorldModel& world, ExecutionObserver& observer, double time, const std::string& id,
                        const std::string& property, const Literal& value);

}  // namespace ezs::runtime

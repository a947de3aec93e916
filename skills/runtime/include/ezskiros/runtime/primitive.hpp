// A primitive skill's implementation: what the executor calls while a primitive skill node runs.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>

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
  const Binding& params;  // by parameter index: element IRIs, literal text, term IRIs
  std::string path;
  /// The value of the parameter called `name` ("" if unbound).
  [[nodiscard]] const std::string& param(std::string_view name) const;
  /// Applies world-model changes in one step and reports them.
  void relate(const std::string& s, const std::string& p, const std::string& o) const;
  void unrelate(const std::string& s, const std::string& p, const std::string& o) const;
  void set_value(const std::string& id, const std::string& p, const Literal& v) const;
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

}  // namespace ezs::runtime

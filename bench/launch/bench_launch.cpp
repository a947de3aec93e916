// Launch-time cost (Google Benchmark): the check pass over task trees against scenes, grounding, loading the
// SkiROS2 ontology set. Run by bench/run.sh; smoke-tested by ctest (bench.launch.smoke).
#include <benchmark/benchmark.h>

#include <ezskiros/library/compiled_ontology.hpp>
#include <ezskiros/library/registry.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "ezskiros/ontology/ontology_loader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/check_command.hpp"
#include "ezskiros/runtime/class_lattice.hpp"
#include "ezskiros/runtime/config_traces.hpp"
#include "ezskiros/runtime/grounding.hpp"
#include "ezskiros/runtime/scene_io.hpp"
#include "scene_gen.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Fixture {
  std::string dir;
  ezs::runtime::LoadedLaunch loaded;
  ezs::runtime::SkillRegistry skills = ezs::library::registry();
  ezs::LaunchConfig config;
  Fixture(int elements, int instances, bool stows = false) {
    dir = std::filesystem::temp_directory_path() /
          ("ezs_bench_" + std::to_string(elements) + "_" + std::to_string(instances));
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/scene.turtle") << ezs_bench::scene_text(slurp(std::string(EZS_DEMO_DIR) + "/workcell.turtle"),
                                                                  elements);
    std::ofstream(dir + "/task.xml") << (stows ? ezs_bench::stow_task_text(instances)
                                               : ezs_bench::task_text(instances));
    if (stows) config.set("stow.location", "skiros:TableSpot-7");
    ezs::runtime::LaunchOptions o;
    o.scene = dir + "/scene.turtle";
    o.task = dir + "/task.xml";
    loaded = ezs::runtime::load_launch(o, EZS_PROJECT_ONTOLOGY);
  }
  ezs::runtime::Report check() const {
    ezs::runtime::LaunchInputs in;
    in.skills = &skills;
    in.compiled = ezs::library::compiled_ontology();
    in.loaded = loaded.ontology.get();
    in.scene = loaded.scene.get();
    in.scene_file = dir + "/scene.turtle";
    in.task = &*loaded.task;
    in.config = config;
    return ezs::runtime::check_launch(in);
  }
};

/// The demo's pick, with Object and Gripper bound as the task binds them.
ezs::runtime::Binding pick_binding() {
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  ezs::runtime::Binding b(pick.param_count);
  b[static_cast<std::size_t>(pick.param_index("Object"))] = "http://rvmi.aau.dk/ontologies/skiros.owl#Product-9";
  b[static_cast<std::size_t>(pick.param_index("Gripper"))] =
      "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#GripperEffector-5";
  return b;
}

void BM_LaunchChecks(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    auto report = f.check();
    if (report.has_errors()) state.SkipWithError("the generated scene or task has errors");
    benchmark::DoNotOptimize(report);
  }
  state.counters["elements"] = static_cast<double>(f.loaded.scene->size());
}
BENCHMARK(BM_LaunchChecks)
    ->Args({100, 100})
    ->Args({10000, 100})
    ->Args({10000, 1000})
    ->Args({100000, 1000})
    ->Unit(benchmark::kMillisecond);

/// The same, the task made of the configured stow: its tree traced once per alternative of its choice, every
/// read solved, the configured place held against the scene (docs/launch-checks.md#configured-values).
void BM_LaunchChecksConfigured(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), /*stows=*/true);
  for (auto _ : state) {
    auto report = f.check();
    if (report.has_errors()) state.SkipWithError("the generated scene or task has errors");
    benchmark::DoNotOptimize(report);
  }
  state.counters["elements"] = static_cast<double>(f.loaded.scene->size());
}
BENCHMARK(BM_LaunchChecksConfigured)->Args({10000, 1000})->Unit(benchmark::kMillisecond);

/// The symbolic trace alone: stow's expand() once per alternative of its choice.
void BM_TraceStow(benchmark::State& state) {
  const ezs::runtime::SkillRegistry skills = ezs::library::registry();
  const ezs::runtime::RegisteredSkill& stow = *skills.find("stow");
  ezs::LaunchConfig config;
  config.set("stow.location", "skiros:TableSpot-7");
  for (auto _ : state) {
    auto traces = ezs::runtime::trace_configurations(stow, config, 64);
    benchmark::DoNotOptimize(traces);
  }
}
BENCHMARK(BM_TraceStow)->Unit(benchmark::kMicrosecond);

void BM_GroundPick(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)), 2);
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  const ezs::runtime::Binding b = pick_binding();
  for (auto _ : state) {
    auto r = ezs::runtime::ground(pick, *f.loaded.scene, b);
    if (!r.ok) state.SkipWithError("grounding failed");
    benchmark::DoNotOptimize(r);
  }
  state.counters["elements"] = static_cast<double>(f.loaded.scene->size());
}
BENCHMARK(BM_GroundPick)->Arg(100)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

/// The pick's pre-conditions evaluated with the grounded binding, as the skill manager does before it starts.
void BM_EvaluatePickPre(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)), 2);
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  const ezs::runtime::Binding b = pick_binding();
  const auto g = ezs::runtime::ground(pick, *f.loaded.scene, b);
  for (auto _ : state) {
    int holds = 0;
    for (std::size_t i = 0; i < pick.set_sizes[0]; ++i)
      holds += ezs::runtime::evaluate(*f.loaded.scene, pick.sets[0], i, g.binding) == ezs::runtime::Truth::yes;
    benchmark::DoNotOptimize(holds);
  }
  state.counters["elements"] = static_cast<double>(f.loaded.scene->size());
}
BENCHMARK(BM_EvaluatePickPre)->Arg(100)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

/// The same conditions checked the way SkiROS2's Python world model does per condition: CURIEs resolved by
/// string, the subject's class checked by a subclass query, the subject's relations scanned for the property.
void BM_EvaluatePickPreStringBaseline(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)), 2);
  const auto& pick = ezs::skill_info_v<ezs::library::Pick>;
  const ezs::runtime::Binding b = pick_binding();
  const auto g = ezs::runtime::ground(pick, *f.loaded.scene, b);
  const auto& world = *f.loaded.scene;
  const auto& onto = *f.loaded.ontology;
  std::vector<std::string> curies(g.binding.size());
  for (std::size_t i = 0; i < g.binding.size(); ++i) curies[i] = world.curie(g.binding[i]);
  for (auto _ : state) {
    int holds = 0;
    for (std::size_t i = 0; i < pick.set_sizes[0]; ++i) {
      const auto& c = pick.sets[0][i];
      if (c.kind != ezs::condition_kind::relation) continue;
      const std::string subject = onto.expand(curies[static_cast<std::size_t>(c.subject)]).value_or("");
      const std::string object = onto.expand(curies[static_cast<std::size_t>(c.object)]).value_or("");
      const std::string property = onto.expand(std::string(c.property->curie)).value_or("");
      const auto* e = world.find(subject);
      if (e == nullptr || !onto.is_subclass(e->type, std::string(pick.params[c.subject].cls->iri))) continue;
      for (const auto& r : world.relations())  // no index: a scan, as a triple-store query without one would
        if (r.subject == subject && r.object == object && onto.is_subproperty(r.property, property)) {
          ++holds;
          break;
        }
    }
    benchmark::DoNotOptimize(holds);
  }
  state.counters["elements"] = static_cast<double>(world.size());
}
BENCHMARK(BM_EvaluatePickPreStringBaseline)->Arg(100)->Arg(10000)->Unit(benchmark::kMicrosecond);

/// The six real SkiROS2 files (../shared/skiros2/owl), if this checkout sits next to them.
std::optional<ezs::ontology::LoadOptions> skiros2_set() {
  const std::string owl = EZS_SHARED_DIR "/owl";
  if (!std::filesystem::exists(owl + "/skiros.owl")) return std::nullopt;
  ezs::ontology::LoadOptions o;
  o.files = {owl + "/skiros.owl",
             owl + "/skirosExtra.owl",
             owl + "/IEEE-1872-2015/RParts.owl",
             owl + "/IEEE-1872-2015/cora.owl",
             owl + "/IEEE-1872-2015/coraX.owl",
             owl + "/IEEE-1872-2015/sumo.owl"};
  return o;
}

void BM_LoadSkirosOntology(benchmark::State& state) {
  const auto o = skiros2_set();
  if (!o) {
    state.SkipWithError("../shared/skiros2 is absent");
    return;
  }
  for (auto _ : state) {
    ezs::ontology::Diagnostics d;
    auto m = ezs::ontology::load_ontology(*o, d);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_LoadSkirosOntology)->Unit(benchmark::kMillisecond);

/// The subclass queries of bench/rdflib/skiros2_backend.py (rdflib, SkiROS2's back end) on the same set: every
/// class of the six SkiROS2 files against five common superclasses, through the launch-time lattice.
void BM_SkirosSubclassQuery(benchmark::State& state) {
  const auto o = skiros2_set();
  if (!o) {
    state.SkipWithError("../shared/skiros2 is absent");
    return;
  }
  ezs::ontology::Diagnostics d;
  const auto model = ezs::ontology::load_ontology(*o, d);
  const ezs::runtime::ClassLattice lattice(model);
  const char* supers[] = {"http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#Entity",
                          "http://www.inf.ufrgs.br/phi-group/ontologies/sumo.owl#Device",
                          "http://rvmi.aau.dk/ontologies/skiros.owl#Location",
                          "http://rvmi.aau.dk/ontologies/skiros.owl#Product",
                          "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#Robot"};
  std::vector<std::pair<std::string, std::string>> pairs;  // by IRI: a query starts from strings, as rdflib's do
  for (const auto& [iri, c] : model.classes)
    for (const char* super : supers) pairs.emplace_back(iri, super);
  int true_answers = 0;
  for (auto _ : state) {
    true_answers = 0;
    for (const auto& [sub, super] : pairs) true_answers += ezs::is_subclass(lattice.find(sub), lattice.find(super));
    benchmark::DoNotOptimize(true_answers);
  }
  state.counters["queries"] = static_cast<double>(pairs.size());
  state.counters["true"] = true_answers;
  state.counters["per_query"] = benchmark::Counter(
      static_cast<double>(pairs.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SkirosSubclassQuery)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

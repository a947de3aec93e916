#include "ezskiros/runtime/check_command.hpp"

#include <filesystem>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"
#include "ezskiros/runtime/config_file.hpp"
#include "ezskiros/runtime/scene_io.hpp"

namespace ezs::runtime {

LoadedLaunch load_launch(const LaunchOptions& o, const std::string& default_ontology) {
  LoadedLaunch l;
  ontology::Diagnostics diag;
  ontology::LoadOptions lo;
  lo.files = o.ontologies.empty() ? std::vector<std::string>{default_ontology} : o.ontologies;
  lo.search_path = o.search_path;
  std::vector<ontology::RdfGraph> graphs = ontology::load_graphs(lo, diag);
  ontology::RdfGraph scene_graph = ontology::read_rdf_file(o.scene);
  graphs.push_back(scene_graph);
  l.ontology = std::make_unique<ontology::OntologyModel>(ontology::build_model(graphs, diag));
  l.scene = std::make_unique<WorldModel>(*l.ontology);
  l.scene_file = o.scene;
  add_scene_graph(*l.scene, scene_graph);
  if (!o.task.empty()) l.task = read_task(o.task);
  l.load_warnings = diag.entries();
  if (!o.config_file.empty()) read_config_file(o.config_file, l.config);
  for (const auto& e : o.config.entries()) l.config.set(e.key, e.value, e.from);
  return l;
}

Report check(const LaunchOptions& o, const SkillRegistry& skills, const CompiledOntology& compiled,
             const std::string& default_ontology) {
  const LoadedLaunch l = load_launch(o, default_ontology);
  return check_loaded(l, skills, compiled, l.config).report;
}

CheckedLaunch check_loaded(const LoadedLaunch& l, const SkillRegistry& skills, const CompiledOntology& compiled,
                           const LaunchConfig& config) {
  LaunchInputs in;
  in.skills = &skills;
  in.compiled = compiled;
  in.loaded = l.ontology.get();
  in.scene = l.scene.get();
  in.scene_file = l.scene_file;
  in.task = l.task ? &*l.task : nullptr;
  in.config = config;
  CheckedLaunch checked = check_launch_trees(in);
  // What reading the files found comes first: it is about the input the other checks then read.
  std::vector<Problem> problems;
  for (const auto& w : l.load_warnings)
    problems.push_back({Severity::warning, "ontology-warning", w.where.file, w.where.line, w.message});
  checked.report.problems.insert(checked.report.problems.begin(), problems.begin(), problems.end());
  return checked;
}

std::string data_file(const std::string& name, const std::string& in_source) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "ezskiros" / name;
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
  }
  return in_source;
}

}  // namespace ezs::runtime

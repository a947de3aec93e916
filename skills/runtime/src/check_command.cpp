#include "ezskiros/runtime/check_command.hpp"

#include <iostream>

#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/ontology_loader.hpp"
#include "ezskiros/runtime/scene_io.hpp"

namespace ezs::runtime {

namespace {
constexpr const char* kCheckUsage =
    "usage: ezskiros check --scene FILE --task FILE [--ontology FILE...] [--search-path DIR]... [--config KEY=VALUE]...\n"
    "                      [--format text|json]\n"
    "  The launch-time checks only. Exit 0: clean; 1: problems found; 2: unusable input.\n";
}

std::string parse_launch_options(const std::vector<std::string>& args, LaunchOptions& o, std::vector<std::string>& rest) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) -> bool {
      if (i + 1 >= args.size()) return false;
      into = args[++i];
      return true;
    };
    std::string v;
    if (a == "--scene") {
      if (!value(o.scene)) return "--scene needs a file";
    } else if (a == "--task") {
      if (!value(o.task)) return "--task needs a file";
    } else if (a == "--format") {
      if (!value(o.format) || (o.format != "text" && o.format != "json")) return "--format is text or json";
    } else if (a == "--ontology") {
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) o.ontologies.push_back(args[++i]);
      if (o.ontologies.empty()) return "--ontology needs files";
    } else if (a == "--search-path") {
      if (!value(v)) return "--search-path needs a directory";
      o.search_path.push_back(v);
    } else if (a == "--config") {
      if (!value(v) || v.find('=') == std::string::npos) return "--config needs KEY=VALUE";
      o.config.set(v.substr(0, v.find('=')), v.substr(v.find('=') + 1));
    } else {
      rest.push_back(a);
    }
  }
  return {};
}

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
  return l;
}

int check_main(const std::vector<std::string>& args, const SkillRegistry& skills, const CompiledOntology& compiled,
               const std::string& default_ontology, std::ostream& out, std::ostream& err) {
  LaunchOptions o;
  std::vector<std::string> rest;
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    out << kCheckUsage;
    return 0;
  }
  if (const std::string e = parse_launch_options(args, o, rest); !e.empty() || !rest.empty() || o.scene.empty()) {
    err << "ezskiros check: " << (!e.empty() ? e : !rest.empty() ? "unknown argument '" + rest[0] + "'" : "--scene is required")
        << "\n" << kCheckUsage;
    return 2;
  }
  try {
    LoadedLaunch l = load_launch(o, default_ontology);
    LaunchInputs in;
    in.skills = &skills;
    in.compiled = compiled;
    in.loaded = l.ontology.get();
    in.scene = l.scene.get();
    in.scene_file = l.scene_file;
    in.task = l.task ? &*l.task : nullptr;
    in.config = o.config;
    const Report report = check_launch(in);
    out << (o.format == "json" ? format_json(report) : format_text(report));
    return report.has_errors() ? 1 : 0;
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
    return 2;
  }
}

}  // namespace ezs::runtime

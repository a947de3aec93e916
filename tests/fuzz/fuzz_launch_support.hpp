// What the launch fuzz targets share: a scene text and a task text loaded as `ezskiros check` loads them (the
// project's ontology plus the scene's own schema), checked, and kept for a target that goes on from there.
#pragma once

#include <ezskiros/library/registry.hpp>

#include <iterator>
#include <memory>
#include <string>

#include "ezskiros/library/compiled_ontology.hpp"
#include "ezskiros/ontology/ontology_builder.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/launch_checker.hpp"
#include "ezskiros/runtime/scene_io.hpp"

namespace ezs_fuzz {

struct CheckedLaunch {
  std::unique_ptr<ezs::ontology::OntologyModel> model;
  std::unique_ptr<ezs::runtime::WorldModel> world;
  std::unique_ptr<ezs::runtime::Task> task;  // the trees point into it
  ezs::runtime::CheckedLaunch checked;
};

/// Throws ezs::ontology::InputError for unusable input, as the commands would report it.
inline CheckedLaunch check_texts(const std::string& scene, const std::string& task) {
  static const ezs::ontology::RdfGraph ontology = ezs::ontology::read_turtle(EZS_PROJECT_ONTOLOGY);
  static const ezs::runtime::SkillRegistry skills = ezs::library::registry();
  CheckedLaunch c;
  ezs::ontology::Diagnostics diag;
  const auto scene_graph = ezs::ontology::read_turtle_text(scene, "fuzz.turtle");
  c.model = std::make_unique<ezs::ontology::OntologyModel>(ezs::ontology::build_model({ontology, scene_graph}, diag));
  c.world = std::make_unique<ezs::runtime::WorldModel>(*c.model);
  ezs::runtime::add_scene_graph(*c.world, scene_graph);
  c.task = std::make_unique<ezs::runtime::Task>(ezs::runtime::read_task_text(task, "fuzz.xml"));
  ezs::runtime::LaunchInputs in;
  in.skills = &skills;
  in.compiled = ezs::library::compiled_ontology();
  in.loaded = c.model.get();
  in.scene = c.world.get();
  in.scene_file = "fuzz.turtle";
  in.task = c.task.get();
  c.checked = ezs::runtime::check_launch_trees(in);
  return c;
}

}  // namespace ezs_fuzz

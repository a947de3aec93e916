// SkiROS2 Turtle scenes: the world model from a scene's triples, and back. Saving writes a temporary file
// and renames it over the target, so a crash mid-write leaves the previous scene intact.
#pragma once

#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"
#include "ezskiros/runtime/world_model.hpp"

namespace ezs::runtime {

/// The elements of a scene graph: every subject with an rdf:type other than owl:NamedIndividual and the
/// schema types (owl:Class, ...); its literals are data values, its other IRI objects relations.
void add_scene_graph(WorldModel& world, const ontology::RdfGraph& scene);

/// Turtle text of the world model: prefixes of the ontology, elements in id order; deterministic.
std::string scene_turtle(const WorldModel& world);

/// Writes scene_turtle(world) to `path` atomically (temporary file, flush, rename). Throws
/// ontology::InputError naming the path when it cannot.
void save_scene(const WorldModel& world, const std::string& path);

}  // namespace ezs::runtime

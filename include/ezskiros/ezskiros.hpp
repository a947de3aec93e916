// ezskiros: compile-time checked SkiROS2 skill descriptions. Header-only: the standard library only.
// Include a generated ontology header (<ezskiros/onto/NAME.hpp>) for the classes and properties.
#pragma once

#include <ezskiros/dsl/check.hpp>
#include <ezskiros/dsl/condition.hpp>
#include <ezskiros/dsl/conditions.hpp>
#include <ezskiros/dsl/param.hpp>
#include <ezskiros/dsl/param_options.hpp>
#include <ezskiros/dsl/skill_base.hpp>
#include <ezskiros/dsl/tree.hpp>
#include <ezskiros/onto/vocabulary.hpp>

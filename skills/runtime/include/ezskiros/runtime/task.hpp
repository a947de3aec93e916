// Task files (docs/architecture.md#public-surface): XML trees of skills, the run-time counterpart of expand().
//
//   <task name="tidy">
//     <param name="Cup" type="skiros:Product" value="skiros:Product-3"/>     (optional task parameters)
//     <sequence_star>
//       <skill type="pick" Object="$Cup" Gripper="rparts:GripperEffector-2"/>
//       <retry_on_fail n="2"><skill type="place" Object="$Cup" PlacingLocation="skiros:TableSpot-5"/></retry_on_fail>
//     </sequence_star>
//   </task>
//
// An argument is a task parameter ($Cup), a scene element id, a literal, or an ontology term, depending on the
// skill parameter it binds. Every node and argument keeps its line.
#pragma once

#include <string>
#include <vector>

#include <ezskiros/dsl/tree.hpp>

namespace ezs::runtime {

struct TaskArg {
  std::string name;
  std::string value;
  int line = 0;
};

/// The task-file spelling of a node kind ("sequence", "retry_on_fail", ..., "skill").
const char* processor_name(node_kind k);

struct TaskNode {
  node_kind kind = node_kind::sequence;
  int retries = 0;
  std::string skill;  // node_kind::skill
  std::vector<TaskArg> args;
  std::vector<TaskNode> children;
  int line = 0;
};

struct TaskParam {
  std::string name;
  std::string type;   // class CURIE
  std::string value;  // element id
  int line = 0;
};

struct Task {
  std::string file;
  std::string name;
  int line = 0;
  std::vector<TaskParam> params;
  TaskNode root;
};

/// Reads a task file. Throws ontology::InputError (file:line) for XML that is not well-formed, an unknown
/// element, a missing attribute, or nesting deeper than 64 levels.
Task read_task(const std::string& path);
Task read_task_text(const std::string& text, const std::string& name);

}  // namespace ezs::runtime

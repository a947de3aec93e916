// The trace: the same description as records at run time, and the same rules run on it.
#include <doctest/doctest.h>

#include <ezskiros/dsl/description_report.hpp>
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

#include <cstring>

namespace {

constexpr unsigned kPickLine = __LINE__ + 3;  // the line of the first parameter
struct Pick : ezs::Skill<Pick> {
  static constexpr std::string_view name = "pick";
  EZS_INFERRED(cora::Robot, Robot);
  EZS_INFERRED(skiros::Location, ObjectLocation);
  EZS_INFERRED(skiros::GraspingPose, GraspPose);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_OPTIONAL(skiros::ApproachPose, ApproachPose);

  constexpr void description() {
    pre += ObjectLocation.contain(Object);
    pre += Object.hasA(GraspPose);
    pre += ~Gripper.contain(Object);
    pre += Gripper.ContainerState() == "Empty";
    pre += skiros::at(Robot, ObjectLocation);
    pre += ezs::is_specified(ApproachPose) || Object.hasA(GraspPose);
    hold += Robot.at(ObjectLocation);
    post += Gripper.contain(Object);
  }
};
constexpr unsigned kPreLine = kPickLine + 8;  // the first pre-condition
EZS_SKILL_CHECK(Pick);

// Wrong on purpose, and not checked at compile time: the launch-time rules must find the same mistakes.
constexpr unsigned kSloppyLine = __LINE__ + 1;
struct Sloppy : ezs::Skill<Sloppy> {
  static constexpr std::string_view name = "sloppy";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Here);
  EZS_REQUIRED(skiros::Location, There);
  EZS_INFERRED(skiros::GraspingPose, Orphan);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);

  constexpr void description() {
    pre += Robot.at(Here);
    pre += Robot.at(There);
    pre += Gripper.ContainerState() == "Empty";
    pre += Gripper.ContainerState() != "Empty";
  }
};

bool ends_with(const char* s, const char* suffix) {
  const std::size_t n = std::strlen(s), m = std::strlen(suffix);
  return n >= m && std::strcmp(s + n - m, suffix) == 0;
}

}  // namespace

TEST_CASE("parameters: name, kind, class CURIE and IRI, source line, in declaration order") {
  const ezs::skill_info& t = ezs::trace_of<Pick>();
  CHECK(t.name == "pick");
  REQUIRE(t.parameters().size() == 6);
  CHECK(t.params[0].name == "Robot");
  CHECK(t.params[0].kind == ezs::param_kind::inferred);
  CHECK(t.params[0].cls->curie == "cora:Robot");
  CHECK(t.params[0].cls->iri == "http://www.inf.ufrgs.br/phi-group/ontologies/cora.owl#Robot");
  CHECK(t.params[3].name == "Object");
  CHECK(t.params[3].kind == ezs::param_kind::required);
  CHECK(t.params[5].kind == ezs::param_kind::optional);
  CHECK(t.params[0].at.line == kPickLine);
  CHECK(ends_with(t.params[0].at.file, "test_trace.cpp"));
  CHECK(t.param_index("Gripper") == 4);
  CHECK(t.param_index("Nope") == -1);
}

TEST_CASE("conditions: kind, property, subject and object, polarity, value, source line") {
  const ezs::skill_info& t = ezs::trace_of<Pick>();
  const auto pre = t.set(ezs::condition_set_id::pre);
  REQUIRE(pre.size() == 8);  // 5 plain, then an or-condition of 2 (a header and its alternatives)
  const auto& contain = pre[0];
  CHECK(contain.kind == ezs::condition_kind::relation);
  CHECK(contain.property->curie == "skiros:contain");
  CHECK(contain.subject == t.param_index("ObjectLocation"));
  CHECK(contain.object == t.param_index("Object"));
  CHECK(contain.positive);
  CHECK(contain.at.line == kPreLine);
  CHECK_FALSE(pre[2].positive);
  const auto& state = pre[3];
  CHECK(state.kind == ezs::condition_kind::data);
  CHECK(state.property->curie == "skiros:ContainerState");
  CHECK(state.op == ezs::compare_op::eq);
  CHECK(state.value.kind == ezs::value_kind::string);
  CHECK(state.value.text == "Empty");
  CHECK(state.functional);
  CHECK(pre[4].property->curie == "skiros:at");  // the free-call form records the same relation
  CHECK(pre[4].subject == t.param_index("Robot"));
  CHECK(pre[4].at.line == kPreLine + 4);
  CHECK(pre[5].kind == ezs::condition_kind::any_of);
  CHECK(pre[5].alternatives == 2);
  CHECK(pre[6].kind == ezs::condition_kind::is_specified);
  CHECK(pre[7].property->curie == "skiros:hasA");
  const auto hold = t.set(ezs::condition_set_id::hold);
  REQUIRE(hold.size() == 1);
  CHECK(hold[0].property->curie == "skiros:at");
  const auto post = t.set(ezs::condition_set_id::post);
  REQUIRE(post.size() == 1);
  CHECK(post[0].positive);
}

TEST_CASE("a clean skill has no problems at launch either") {
  CHECK(ezs::check_trace(ezs::trace_of<Pick>()).empty());
}

TEST_CASE("the launch-time rules find what the compile-time ones would, with messages naming skill and parameter") {
  const auto problems = ezs::check_trace(ezs::trace_of<Sloppy>());
  REQUIRE(problems.size() == 3);
  CHECK(problems[0].code == "unlinked-inferred");
  CHECK(problems[0].line == kSloppyLine + 5);
  CHECK(problems[0].message ==
        "skill 'sloppy': inferred parameter 'Orphan' (skiros:GraspingPose) is not linked to a required or optional "
        "parameter by any pre-condition; it cannot be grounded [docs/troubleshooting.md#unlinked-inferred]");
  CHECK(problems[1].code == "functional-conflict");
  CHECK(problems[1].message ==
        "skill 'sloppy': skiros:at is functional, but the pre-conditions give parameter 'Robot' two values: "
        "Robot.skiros:at(Here) (line " +
            std::to_string(kSloppyLine + 9) +
            ") and Robot.skiros:at(There) [docs/troubleshooting.md#functional-conflict]");
  CHECK(problems[2].code == "contradiction");
  CHECK(problems[2].line == kSloppyLine + 12);
  // One condition printer (ezs::condition_text): the message shows both conditions as written.
  CHECK(problems[2].message ==
        "skill 'sloppy': pre-condition Gripper.skiros:ContainerState() != \"Empty\" contradicts "
        "Gripper.skiros:ContainerState() == \"Empty\" (line " +
            std::to_string(kSloppyLine + 11) + ") [docs/troubleshooting.md#contradiction]");
}

// Compound skills at run time: the tree as records, a tree that depends on launch configuration, and the
// same tree rules the compiler runs, reporting through messages.
#include <doctest/doctest.h>

#include <ezskiros/dsl/launch_tree.hpp>
#include <ezskiros/dsl/tree_report.hpp>
#include <ezskiros/ezskiros.hpp>
#include <ezskiros/onto/skiros.hpp>

namespace {

struct MoveArm : ezs::Skill<MoveArm> {
  static constexpr std::string_view name = "move_arm";
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  EZS_REQUIRED(skiros::Location, Target);
  constexpr void description() {}
};
struct Grasp : ezs::Skill<Grasp> {
  static constexpr std::string_view name = "grasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {
    pre += ~Gripper.contain(Object);
    post += Gripper.contain(Object);
  }
};
struct Drop : ezs::Skill<Drop> {
  static constexpr std::string_view name = "drop";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {
    pre += Gripper.contain(Object);
    post += ~Gripper.contain(Object);
  }
};

// Sibling rules reason about elements: Leave's Foo and Arrive's Bar are different places (#21).
struct Leave : ezs::Skill<Leave> {
  static constexpr std::string_view name = "leave";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_INFERRED(skiros::Location, Foo);
  constexpr void description() {
    pre += Robot.at(Foo);
    post += ~Robot.at(Foo);
  }
};
struct Arrive : ezs::Skill<Arrive> {
  static constexpr std::string_view name = "arrive";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_INFERRED(skiros::Location, Bar);
  constexpr void description() { pre += Robot.at(Bar); }
};
struct ArriveAtFoo : ezs::Skill<ArriveAtFoo> {  // the same name as Leave's place: the same element
  static constexpr std::string_view name = "arrive_at_foo";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_INFERRED(skiros::Location, Foo);
  constexpr void description() { pre += Robot.at(Foo); }
};
struct Travel : ezs::Skill<Travel> {
  static constexpr std::string_view name = "travel";
  EZS_REQUIRED(cora::Robot, Robot);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<Leave>(), ezs::child<Arrive>()); }
};
EZS_SKILL_CHECK(Travel);  // compiles: the rule that once rejected it compared parameter positions
struct Bounce : ezs::Skill<Bounce> {
  static constexpr std::string_view name = "bounce";
  EZS_REQUIRED(cora::Robot, Robot);
  EZS_REQUIRED(skiros::Location, Home);
  constexpr void description() {}
  // Both children's place is the parent's Home: leaving it and then requiring to be there contradicts.
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Leave>(ezs::remap<"Foo">(Home)), ezs::child<Arrive>(ezs::remap<"Bar">(Home)));
  }
};

// A disjunction guarantees none of its alternatives, and requires none alone: neither sibling contradicts the
// other, although an alternative of each is the negation of the other's condition.
struct MaybeDrop : ezs::Skill<MaybeDrop> {
  static constexpr std::string_view name = "maybe_drop";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { post += ~Gripper.contain(Object) || Gripper.ContainerState() == "Empty"; }
};
struct HoldOrEmpty : ezs::Skill<HoldOrEmpty> {
  static constexpr std::string_view name = "hold_or_empty";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() { pre += ~Gripper.contain(Object) || Gripper.ContainerState() == "Empty"; }
};
struct Hedge : ezs::Skill<Hedge> {
  static constexpr std::string_view name = "hedge";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<MaybeDrop>(), ezs::child<Drop>(), ezs::child<Grasp>(), ezs::child<HoldOrEmpty>());
  }
};
EZS_SKILL_CHECK(Hedge);

// The latest earlier sibling that mentions a statement decides it: the second grasp needs the gripper empty,
// which the first grasp contradicts but the drop after it guarantees again.
struct Regrasp : ezs::Skill<Regrasp> {
  static constexpr std::string_view name = "regrasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<Grasp>(), ezs::child<Drop>(), ezs::child<Grasp>()); }
};
EZS_SKILL_CHECK(Regrasp);

// A child that may not have run (no_fail) guarantees nothing, but may change what its skills mention: the second
// grasp is not compared with the first. A nested sequence's children are compared as if written in its place:
// the drop under the sequence_star guarantees the gripper empty again. These compile.
struct MaybeRegrasp : ezs::Skill<MaybeRegrasp> {
  static constexpr std::string_view name = "maybe_regrasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Grasp>(), ezs::no_fail(ezs::child<Drop>()), ezs::child<Grasp>());
  }
};
EZS_SKILL_CHECK(MaybeRegrasp);
struct NestedRegrasp : ezs::Skill<NestedRegrasp> {
  static constexpr std::string_view name = "nested_regrasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Grasp>(), ezs::sequence_star(ezs::child<Drop>()), ezs::child<Grasp>());
  }
};
EZS_SKILL_CHECK(NestedRegrasp);
// A retried skill needs its pre-conditions each time it starts: compared as a child of the sequence.
struct RetriedRegrasp : ezs::Skill<RetriedRegrasp> {
  static constexpr std::string_view name = "retried_regrasp";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Grasp>(), ezs::retry_on_fail(2, ezs::child<Grasp>()));
  }
};

// The same grasp twice, once inside a nested sequence: not checked here (it does not compile), but by the test.
struct GraspIntoNested : ezs::Skill<GraspIntoNested> {
  static constexpr std::string_view name = "grasp_into_nested";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<Grasp>(), ezs::sequence(ezs::child<Grasp>())); }
};
struct GraspOutOfNested : ezs::Skill<GraspOutOfNested> {
  static constexpr std::string_view name = "grasp_out_of_nested";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    const auto drop_and_grasp = ezs::sequence_star(ezs::child<Drop>(), ezs::child<Grasp>());
    return ezs::sequence(drop_and_grasp, ezs::child<Grasp>());
  }
  static constexpr unsigned outer_grasp_line = __LINE__ - 2;
};

// After a grasp, every alternative of the selector needs the gripper empty: the selector always fails. Not checked
// here (it does not compile), but by the test.
struct GraspAgainSomehow : ezs::Skill<GraspAgainSomehow> {
  static constexpr std::string_view name = "grasp_again_somehow";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Grasp>(),
                         ezs::selector(ezs::child<Grasp>(), ezs::retry_on_fail(1, ezs::child<Grasp>())));
  }
  static constexpr unsigned alternatives_line = __LINE__ - 2;
};

// After a grasp, each alternative of the selector starts with a grasp: the first is a nested sequence, which fails
// as its first child does. Not checked here (it does not compile), but by the test.
struct GraspAgainInSteps : ezs::Skill<GraspAgainInSteps> {
  static constexpr std::string_view name = "grasp_again_in_steps";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Grasp>(),
                         ezs::selector(ezs::sequence(ezs::child<Grasp>(), ezs::child<Drop>()), ezs::child<Grasp>()));
  }
  static constexpr unsigned nested_grasp_line = __LINE__ - 2;
};

// The same, the nested sequence starting with an unset: it succeeds in the tick it starts, and the grasp after it
// starts in that tick. Not checked here either.
struct GraspAgainAfterUnset : ezs::Skill<GraspAgainAfterUnset> {
  static constexpr std::string_view name = "grasp_again_after_unset";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<Grasp>(),
                         ezs::selector(ezs::sequence(ezs::unset<"Object">(), ezs::child<Grasp>(), ezs::child<Drop>()),
                                       ezs::child<Grasp>()));
  }
  static constexpr unsigned nested_grasp_line = __LINE__ - 3;
};

// A grasp retried beside a drop: the drop, running in parallel, empties the gripper between the retries, so the
// grasp that fails as it first starts may succeed on a later start. It compiles, and runs so
// (tests/runtime/test_executor.cpp).
struct RegraspBesideDrop : ezs::Skill<RegraspBesideDrop> {
  static constexpr std::string_view name = "regrasp_beside_drop";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence_star(ezs::child<Grasp>(),
                              ezs::parallel_ff(ezs::retry_on_fail(3, ezs::child<Grasp>()), ezs::child<Drop>()));
  }
  static constexpr unsigned retried_grasp_line = __LINE__ - 2;
};
EZS_SKILL_CHECK(RegraspBesideDrop);

// The same inside one branch of a parallel: a sequence of a grasp and a retried grasp, beside a drop.
struct RegraspInBranch : ezs::Skill<RegraspInBranch> {
  static constexpr std::string_view name = "regrasp_in_branch";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::parallel_ff(ezs::sequence(ezs::child<Grasp>(), ezs::retry_on_fail(3, ezs::child<Grasp>())),
                            ezs::child<Drop>());
  }
  static constexpr unsigned retried_grasp_line = __LINE__ - 3;
};
EZS_SKILL_CHECK(RegraspInBranch);

// Classes neither of which subsumes the other can still have an element in common, of a class below both:
// cora:Robot is a sumo:Agent and a sumo:Device. A parent's agent binds a child's device, by remap and by name.
struct UseDevice : ezs::Skill<UseDevice> {
  static constexpr std::string_view name = "use_device";
  EZS_REQUIRED(sumo::Device, Device);
  constexpr void description() {}
};
struct UseWho : ezs::Skill<UseWho> {
  static constexpr std::string_view name = "use_who";
  EZS_REQUIRED(sumo::Device, Who);
  constexpr void description() {}
};
struct AgentUsesItself : ezs::Skill<AgentUsesItself> {
  static constexpr std::string_view name = "agent_uses_itself";
  EZS_REQUIRED(sumo::Agent, Who);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<UseDevice>(ezs::remap<"Device">(Who)), ezs::child<UseWho>());
  }
};
EZS_SKILL_CHECK(AgentUsesItself);
static_assert(ezs::detail::classes_can_coincide<sumo::Agent, sumo::Device>);
static_assert(ezs::detail::classes_can_coincide<sumo::Device, sumo::Agent>);
static_assert(!ezs::detail::classes_can_coincide<sumo::Agent, rparts::ArmDevice>);
static_assert(ezs::elements_can_be_both(&ezs::class_node_of<sumo::Agent>, &ezs::class_node_of<sumo::Device>));
static_assert(!ezs::elements_can_be_both(&ezs::class_node_of<sumo::Agent>, &ezs::class_node_of<rparts::ArmDevice>));
// The same by name with an arm: nothing is both an agent and an arm.
struct UseArm : ezs::Skill<UseArm> {
  static constexpr std::string_view name = "use_arm";
  EZS_REQUIRED(rparts::ArmDevice, Who);
  constexpr void description() {}
};
struct AgentUsesArm : ezs::Skill<AgentUsesArm> {
  static constexpr std::string_view name = "agent_uses_arm";
  EZS_REQUIRED(sumo::Agent, Who);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<UseArm>()); }
};

struct Fetch : ezs::Skill<Fetch> {
  static constexpr std::string_view name = "fetch";
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  EZS_REQUIRED(skiros::GraspingPose, GraspPose);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<MoveArm>(ezs::remap<"Target">(GraspPose)),
                         ezs::retry_on_fail(3, ezs::child<Grasp>()), ezs::no_fail(ezs::child<Drop>()));
  }
};
EZS_SKILL_CHECK(Fetch);

// The tree depends on configuration: careful mode grasps twice, which contradicts itself in a sequence.
struct Configured : ezs::Skill<Configured> {
  static constexpr std::string_view name = "configured";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  ezs::any_tree expand(const ezs::LaunchConfig& config) const {
    if (config.get("mode") == "careful") return ezs::sequence(ezs::child<Grasp>(), ezs::child<Grasp>());
    if (config.get("mode") == "sloppy") return ezs::sequence(ezs::child<MoveArm>());
    return ezs::sequence(ezs::child<Grasp>(), ezs::child<Drop>());
  }
};
EZS_SKILL_CHECK(Configured);  // its tree is not known here: checked at launch

}  // namespace

TEST_CASE("the tree as records: processors, pre-order layout, skills and bindings") {
  const ezs::any_tree t = ezs::tree_of<Fetch>();
  REQUIRE(t.nodes.size() == 6);
  CHECK(t.nodes[0].kind == ezs::node_kind::sequence);
  CHECK(t.nodes[0].first_child == 1);
  CHECK(t.nodes[1].kind == ezs::node_kind::skill);
  CHECK(t.nodes[1].skill->name == "move_arm");
  CHECK(t.nodes[1].next_sibling == 2);
  CHECK(t.nodes[2].kind == ezs::node_kind::retry_on_fail);
  CHECK(t.nodes[2].retries == 3);
  CHECK(t.nodes[3].skill->name == "grasp");
  CHECK(t.nodes[2].next_sibling == 4);
  CHECK(t.nodes[4].kind == ezs::node_kind::no_fail);
  CHECK(t.nodes[5].skill->name == "drop");
  REQUIRE(t.bindings.size() == 1);
  CHECK(t.bindings[0].child_param == "Target");
  CHECK(t.bindings[0].kind == ezs::binding_kind::remap);
  CHECK(t.bindings[0].parent_param == ezs::trace_of<Fetch>().param_index("GraspPose"));
  CHECK(ezs::check_tree(ezs::trace_of<Fetch>(), t.view()).empty());
}

TEST_CASE("sibling rules reason about elements, not parameter positions") {
  // Different unbound parameters of different children: different elements, no contradiction.
  CHECK(ezs::check_tree(ezs::trace_of<Travel>(), ezs::tree_of<Travel>().view()).empty());
  // The same element through a shared parent parameter: the contradiction stays.
  const auto bounce = ezs::check_tree(ezs::trace_of<Bounce>(), ezs::tree_of<Bounce>().view());
  REQUIRE(bounce.size() == 1);
  CHECK(bounce[0].code == "sibling-contradiction");
  CHECK(bounce[0].message.find("contradicts post-condition 1 of the earlier sibling 'leave'") != std::string::npos);
  // The same name, unbound in both: shared by name between siblings, the same element.
  ezs::any_tree same_name = ezs::tree_of<Travel>();
  same_name.nodes[2].skill = &ezs::trace_of<ArriveAtFoo>();
  const auto shared = ezs::check_tree(ezs::trace_of<Travel>(), same_name.view());
  REQUIRE(shared.size() == 1);
  CHECK(shared[0].code == "sibling-contradiction");
}

TEST_CASE("the sibling rule compares top-level conditions: a disjunction's alternatives are not facts") {
  CHECK(ezs::check_tree(ezs::trace_of<Hedge>(), ezs::tree_of<Hedge>().view()).empty());
  // Each disjunction replaced by its first alternative alone (MaybeDrop by Drop, HoldOrEmpty by Grasp), the same
  // children contradict each other: the second Drop requires what the first negates, and the second Grasp
  // negates what the first guarantees.
  ezs::any_tree plain = ezs::tree_of<Hedge>();
  plain.nodes[1].skill = &ezs::trace_of<Drop>();
  plain.nodes[4].skill = &ezs::trace_of<Grasp>();
  const auto problems = ezs::check_tree(ezs::trace_of<Hedge>(), plain.view());
  REQUIRE(problems.size() == 2);
  CHECK(problems[0].message.find("child 'drop' pre-condition 1 (on 'Gripper', line ") != std::string::npos);
  CHECK(problems[0].message.find("contradicts post-condition 1 of the earlier sibling 'drop'") != std::string::npos);
  CHECK(problems[1].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);
}

TEST_CASE("the sibling rule takes the latest earlier sibling that mentions the statement") {
  CHECK(ezs::check_tree(ezs::trace_of<Regrasp>(), ezs::tree_of<Regrasp>().view()).empty());
  // The drop replaced by one whose post-condition is a disjunction: it guarantees none of its alternatives, but
  // may empty the gripper, so the second grasp may start.
  ezs::any_tree maybe_drop = ezs::tree_of<Regrasp>();
  REQUIRE(maybe_drop.nodes.size() == 4);
  maybe_drop.nodes[2].skill = &ezs::trace_of<MaybeDrop>();
  CHECK(ezs::check_tree(ezs::trace_of<Regrasp>(), maybe_drop.view()).empty());
  // The drop replaced by one whose post-conditions do not mention the gripper: the first grasp is the latest to
  // mention the statement, a contradiction blamed on that sibling's post-condition.
  ezs::any_tree no_drop = ezs::tree_of<Regrasp>();
  no_drop.nodes[2].skill = &ezs::trace_of<HoldOrEmpty>();
  const auto problems = ezs::check_tree(ezs::trace_of<Regrasp>(), no_drop.view());
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "sibling-contradiction");
  CHECK(problems[0].message.rfind("skill 'regrasp': child 'grasp' pre-condition 1 (on 'Gripper', line ", 0) == 0);
  CHECK(problems[0].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);
}

TEST_CASE("the sibling rule: a no_fail or nested child may change what it mentions, a retried skill is compared") {
  CHECK(ezs::check_tree(ezs::trace_of<MaybeRegrasp>(), ezs::tree_of<MaybeRegrasp>().view()).empty());
  CHECK(ezs::check_tree(ezs::trace_of<NestedRegrasp>(), ezs::tree_of<NestedRegrasp>().view()).empty());
  // A nested child whose skills do not mention the gripper changes nothing there: the first grasp decides.
  ezs::any_tree plain = ezs::tree_of<MaybeRegrasp>();
  REQUIRE(plain.nodes.size() == 5);
  plain.nodes[2].kind = ezs::node_kind::sequence_star;
  plain.nodes[3].skill = &ezs::trace_of<HoldOrEmpty>();
  const auto nested = ezs::check_tree(ezs::trace_of<MaybeRegrasp>(), plain.view());
  REQUIRE(nested.size() == 1);
  CHECK(nested[0].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);
  const auto retried = ezs::check_tree(ezs::trace_of<RetriedRegrasp>(), ezs::tree_of<RetriedRegrasp>().view());
  REQUIRE(retried.size() == 1);
  CHECK(retried[0].code == "sibling-contradiction");
  CHECK(retried[0].message.rfind("skill 'retried_regrasp': child 'grasp' pre-condition 1 (on 'Gripper', line ", 0) ==
        0);
  CHECK(retried[0].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);
}

TEST_CASE("the sibling rule compares a nested sequence's children with the siblings around it") {
  const auto into = ezs::check_tree(ezs::trace_of<GraspIntoNested>(), ezs::tree_of<GraspIntoNested>().view());
  REQUIRE(into.size() == 1);
  CHECK(into[0].code == "sibling-contradiction");
  CHECK(into[0].message.rfind("skill 'grasp_into_nested': child 'grasp' pre-condition 1 (on 'Gripper', line ", 0) == 0);
  CHECK(into[0].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);
  const auto out = ezs::check_tree(ezs::trace_of<GraspOutOfNested>(), ezs::tree_of<GraspOutOfNested>().view());
  REQUIRE(out.size() == 1);
  CHECK(out[0].code == "sibling-contradiction");
  CHECK(out[0].line == GraspOutOfNested::outer_grasp_line);  // the grasp after the sequence_star
  CHECK(out[0].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);
  // Under a selector the nested grasp may not have run: it may change the statement, and is not blamed.
  ezs::any_tree maybe = ezs::tree_of<GraspOutOfNested>();
  maybe.nodes[1].kind = ezs::node_kind::selector;
  CHECK(ezs::check_tree(ezs::trace_of<GraspOutOfNested>(), maybe.view()).empty());
}

TEST_CASE(
    "the sibling rule: a selector whose every alternative is contradicted, a parallel_ff with one child that is") {
  const ezs::skill_info& parent = ezs::trace_of<GraspAgainSomehow>();
  const ezs::any_tree tree = ezs::tree_of<GraspAgainSomehow>();
  REQUIRE(tree.nodes.size() == 6);  // sequence, grasp, selector, grasp, retry_on_fail, grasp
  const std::string message = "skill 'grasp_again_somehow': child 'grasp' pre-condition 1 (on 'Gripper', line " +
                              std::to_string(ezs::trace_of<Grasp>().sets[0][0].at.line) +
                              ") contradicts post-condition 1 of the earlier sibling 'grasp' (line " +
                              std::to_string(ezs::trace_of<Grasp>().sets[2][0].at.line) +
                              ") [docs/troubleshooting.md#sibling-contradiction]";
  // Reported once, at the first alternative.
  const auto both = ezs::check_tree(parent, tree.view());
  REQUIRE(both.size() == 1);
  CHECK(both[0].code == "sibling-contradiction");
  CHECK(both[0].line == GraspAgainSomehow::alternatives_line);
  CHECK(both[0].message == message);
  ezs::any_tree star = tree;
  star.nodes[2].kind = ezs::node_kind::selector_star;
  CHECK(ezs::check_tree(parent, star.view()).size() == 1);
  // An alternative that may succeed: a drop (the gripper holds the object), or a no_fail.
  ezs::any_tree drop = tree;
  drop.nodes[5].skill = &ezs::trace_of<Drop>();
  CHECK(ezs::check_tree(parent, drop.view()).empty());
  ezs::any_tree no_fail = tree;
  no_fail.nodes[4].kind = ezs::node_kind::no_fail;
  CHECK(ezs::check_tree(parent, no_fail.view()).empty());
  // A parallel_ff fails with its first failing child. Its children start in order within one tick: the second
  // grasp is compared with what the first may change, and is not reported; after a drop it is not either.
  ezs::any_tree all = tree;
  all.nodes[2].kind = ezs::node_kind::parallel_ff;
  const auto parallel = ezs::check_tree(parent, all.view());
  REQUIRE(parallel.size() == 1);
  CHECK(parallel[0].line == GraspAgainSomehow::alternatives_line);
  CHECK(parallel[0].message == message);
  drop.nodes[2].kind = ezs::node_kind::parallel_ff;
  CHECK(ezs::check_tree(parent, drop.view()).size() == 1);  // the grasp, before the drop
  ezs::any_tree drop_first = all;
  drop_first.nodes[3].skill = &ezs::trace_of<Drop>();
  CHECK(ezs::check_tree(parent, drop_first.view()).empty());
  // A parallel_fs ends with whichever child finishes first, and ticks its first child first: that one fails as it
  // starts, and so does the parallel. A later child is not compared: the first may finish first.
  all.nodes[2].kind = ezs::node_kind::parallel_fs;
  const auto first_finishes = ezs::check_tree(parent, all.view());
  REQUIRE(first_finishes.size() == 1);
  CHECK(first_finishes[0].line == GraspAgainSomehow::alternatives_line);
  CHECK(first_finishes[0].message == message);
  drop_first.nodes[2].kind = ezs::node_kind::parallel_fs;
  CHECK(ezs::check_tree(parent, drop_first.view()).empty());
}

TEST_CASE("the sibling rule: a nested sequence fails as its first child does, under a selector, parallel or retry") {
  const ezs::skill_info& parent = ezs::trace_of<GraspAgainInSteps>();
  const ezs::any_tree tree = ezs::tree_of<GraspAgainInSteps>();
  REQUIRE(tree.nodes.size() == 7);  // sequence, grasp, selector, sequence, grasp, drop, grasp
  const std::string message = "skill 'grasp_again_in_steps': child 'grasp' pre-condition 1 (on 'Gripper', line " +
                              std::to_string(ezs::trace_of<Grasp>().sets[0][0].at.line) +
                              ") contradicts post-condition 1 of the earlier sibling 'grasp' (line " +
                              std::to_string(ezs::trace_of<Grasp>().sets[2][0].at.line) +
                              ") [docs/troubleshooting.md#sibling-contradiction]";
  // Every alternative fails as it starts: reported once, at the nested sequence's grasp.
  const auto selector = ezs::check_tree(parent, tree.view());
  REQUIRE(selector.size() == 1);
  CHECK(selector[0].code == "sibling-contradiction");
  CHECK(selector[0].line == GraspAgainInSteps::nested_grasp_line);
  CHECK(selector[0].message == message);
  // A nested sequence of a drop and a grasp may succeed: the selector is not reported.
  ezs::any_tree drop_first = tree;
  drop_first.nodes[4].skill = &ezs::trace_of<Drop>();
  drop_first.nodes[5].skill = &ezs::trace_of<Grasp>();
  CHECK(ezs::check_tree(parent, drop_first.view()).empty());
  // A parallel_ff fails with the nested sequence; the grasp after it is compared with what the sequence may change.
  ezs::any_tree parallel = tree;
  parallel.nodes[2].kind = ezs::node_kind::parallel_ff;
  const auto in_parallel = ezs::check_tree(parent, parallel.view());
  REQUIRE(in_parallel.size() == 1);
  CHECK(in_parallel[0].line == GraspAgainInSteps::nested_grasp_line);
  CHECK(in_parallel[0].message == message);
  // A retry_on_fail that starts the sequence again, with nothing else run in between, fails in the end.
  ezs::any_tree retried = tree;
  retried.nodes[2].kind = ezs::node_kind::retry_on_fail;
  retried.nodes[2].retries = 2;
  const auto in_retry = ezs::check_tree(parent, retried.view());
  REQUIRE(in_retry.size() == 1);
  CHECK(in_retry[0].line == GraspAgainInSteps::nested_grasp_line);
  CHECK(in_retry[0].message == message);
}

TEST_CASE("the sibling rule: an unset succeeds as it starts, and what follows it starts in the same tick") {
  const ezs::skill_info& parent = ezs::trace_of<GraspAgainAfterUnset>();
  const ezs::any_tree tree = ezs::tree_of<GraspAgainAfterUnset>();
  REQUIRE(tree.nodes.size() == 8);  // sequence, grasp, selector, sequence, unset, grasp, drop, grasp
  const std::string message = "skill 'grasp_again_after_unset': child 'grasp' pre-condition 1 (on 'Gripper', line " +
                              std::to_string(ezs::trace_of<Grasp>().sets[0][0].at.line) +
                              ") contradicts post-condition 1 of the earlier sibling 'grasp' (line " +
                              std::to_string(ezs::trace_of<Grasp>().sets[2][0].at.line) +
                              ") [docs/troubleshooting.md#sibling-contradiction]";
  for (const ezs::node_kind kind : {ezs::node_kind::sequence, ezs::node_kind::sequence_star,
                                    ezs::node_kind::parallel_ff, ezs::node_kind::retry_on_fail}) {
    CAPTURE(static_cast<int>(kind));
    ezs::any_tree nested = tree;
    nested.nodes[3].kind = kind;
    const auto found = ezs::check_tree(parent, nested.view());
    REQUIRE(found.size() == 1);
    CHECK(found[0].line == GraspAgainAfterUnset::nested_grasp_line);
    CHECK(found[0].message == message);
  }
  // A parallel_fs ends with its first child to finish: the unset, with success.
  ezs::any_tree first_stop = tree;
  first_stop.nodes[3].kind = ezs::node_kind::parallel_fs;
  CHECK(ezs::check_tree(parent, first_stop.view()).empty());
}

TEST_CASE("the sibling rule: a retry beside a parallel sibling may start again in another world") {
  const ezs::skill_info& beside = ezs::trace_of<RegraspBesideDrop>();
  const ezs::any_tree tree = ezs::tree_of<RegraspBesideDrop>();
  REQUIRE(tree.nodes.size() == 6);  // sequence_star, grasp, parallel_ff, retry_on_fail, grasp, drop
  CHECK(ezs::check_tree(beside, tree.view()).empty());
  // Without retries the grasp fails as it starts, and the parallel_ff with it.
  ezs::any_tree once = tree;
  once.nodes[3].retries = 0;
  const auto no_retry = ezs::check_tree(beside, once.view());
  REQUIRE(no_retry.size() == 1);
  CHECK(no_retry[0].code == "sibling-contradiction");
  CHECK(no_retry[0].line == RegraspBesideDrop::retried_grasp_line);
  // A parallel_fs: the retry is its first child, and still not alone.
  ezs::any_tree first_finishes = tree;
  first_finishes.nodes[2].kind = ezs::node_kind::parallel_fs;
  CHECK(ezs::check_tree(beside, first_finishes.view()).empty());
  // A selector of the retried grasp and another grasp: nothing runs between the retries, so the grasp fails every
  // time, and so does the other alternative.
  ezs::any_tree selector = tree;
  selector.nodes[2].kind = ezs::node_kind::selector;
  selector.nodes[5].skill = &ezs::trace_of<Grasp>();
  const auto alone = ezs::check_tree(beside, selector.view());
  REQUIRE(alone.size() == 1);
  CHECK(alone[0].line == RegraspBesideDrop::retried_grasp_line);

  // In one branch of a parallel, the sequence's retry is not alone either; without retries it is reported.
  const ezs::skill_info& branch = ezs::trace_of<RegraspInBranch>();
  ezs::any_tree in_branch = ezs::tree_of<RegraspInBranch>();
  REQUIRE(in_branch.nodes.size() == 6);  // parallel_ff, sequence, grasp, retry_on_fail, grasp, drop
  CHECK(ezs::check_tree(branch, in_branch.view()).empty());
  in_branch.nodes[3].retries = 0;
  const auto branch_once = ezs::check_tree(branch, in_branch.view());
  REQUIRE(branch_once.size() == 1);
  CHECK(branch_once[0].line == RegraspInBranch::retried_grasp_line);
}

TEST_CASE("classes that meet below both can be bound to each other, classes that do not cannot") {
  CHECK(ezs::check_tree(ezs::trace_of<AgentUsesItself>(), ezs::tree_of<AgentUsesItself>().view()).empty());
  const auto arm = ezs::check_tree(ezs::trace_of<AgentUsesArm>(), ezs::tree_of<AgentUsesArm>().view());
  REQUIRE(arm.size() == 1);
  CHECK(arm[0].code == "incompatible-classes");
  CHECK(arm[0].message ==
        "skill 'agent_uses_arm': child 'use_arm' parameter 'Who' (rparts:ArmDevice) is bound to the skill's 'Who' "
        "(sumo:Agent); no element can be both [docs/troubleshooting.md#incompatible-classes]");
}

TEST_CASE("a tree that depends on launch configuration is checked at launch, with the same rules") {
  const auto& parent = ezs::trace_of<Configured>();
  CHECK(ezs::check_tree(parent, ezs::tree_of<Configured>().view()).empty());

  ezs::LaunchConfig careful{{"mode", "careful"}};
  const auto careful_tree = ezs::tree_of<Configured>(careful);
  const auto problems = ezs::check_tree(parent, careful_tree.view());
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].code == "sibling-contradiction");
  CHECK(problems[0].message.rfind("skill 'configured': child 'grasp' pre-condition 1 (on 'Gripper', line ", 0) == 0);
  CHECK(problems[0].message.find("contradicts post-condition 1 of the earlier sibling 'grasp'") != std::string::npos);

  ezs::LaunchConfig sloppy{{"mode", "sloppy"}};
  const auto sloppy_problems = ezs::check_tree(parent, ezs::tree_of<Configured>(sloppy).view());
  REQUIRE(sloppy_problems.size() == 2);
  CHECK(sloppy_problems[0].message ==
        "skill 'configured': child 'move_arm' required parameter 'Arm' is not provided: the skill has no parameter "
        "of that name, and no remap, specify or earlier sibling provides it "
        "[docs/troubleshooting.md#unprovided-parameter]");
  CHECK(sloppy_problems[1].code == "unprovided-parameter");
}

// The parent's parameter is a typo away from the child's: not checked (EZS_SKILL_CHECK would stop the build), so
// its record shows what the compile-time check finds, and check_tree what the launch says.
struct ReachTypo : ezs::Skill<ReachTypo> {
  static constexpr std::string_view name = "reach_typo";
  EZS_REQUIRED(rparts::ArmDevice, Arm);
  EZS_REQUIRED(skiros::Location, Targets);
  constexpr void description() {}
  constexpr auto expand() const { return ezs::sequence(ezs::child<MoveArm>()); }
  static constexpr unsigned child_line = __LINE__ - 1;
};

TEST_CASE("an unprovided child parameter: the record keeps the finding, and both stages name the close parent name") {
  constexpr const ezs::tree_problem& found = ezs::skill_info_v<ReachTypo>.tree;
  static_assert(found.rule == ezs::tree_rule::unprovided);
  CHECK(found.child == &ezs::skill_info_v<MoveArm>);
  CHECK(found.child->params[found.param].name == "Target");
  CHECK(found.line == ReachTypo::child_line);
  CHECK(ezs::skill_info_v<ReachTypo>.params[found.parent_param].name == "Targets");
  // Clean skills keep no finding.
  static_assert(ezs::skill_info_v<Fetch>.tree.rule == ezs::tree_rule::none);

  const auto problems = ezs::check_tree(ezs::trace_of<ReachTypo>(), ezs::tree_of<ReachTypo>().view());
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].line == ReachTypo::child_line);
  CHECK(problems[0].message ==
        "skill 'reach_typo': child 'move_arm' required parameter 'Target' is not provided: the skill has no parameter "
        "of that name (did you mean 'Targets'?), and no remap, specify or earlier sibling provides it "
        "[docs/troubleshooting.md#unprovided-parameter]");
}

// Two findings: MoveArm's Arm and Target are not provided (node 1), and the inner sequence grasps twice (node 2).
struct GraspTwiceUnarmed : ezs::Skill<GraspTwiceUnarmed> {
  static constexpr std::string_view name = "grasp_twice_unarmed";
  EZS_REQUIRED(rparts::GripperEffector, Gripper);
  EZS_REQUIRED(skiros::Product, Object);
  constexpr void description() {}
  constexpr auto expand() const {
    return ezs::sequence(ezs::child<MoveArm>(), ezs::sequence(ezs::child<Grasp>(), ezs::child<Grasp>()));
  }
};

TEST_CASE("the record keeps the first tree finding whole: a later one changes none of its fields") {
  constexpr const ezs::tree_problem& found = ezs::skill_info_v<GraspTwiceUnarmed>.tree;
  CHECK(found.rule == ezs::tree_rule::unprovided);
  CHECK(found.child == &ezs::skill_info_v<MoveArm>);
  CHECK(found.child->params[found.param].name == "Arm");
  CHECK(found.condition == -1);  // the contradiction found later did not write its pre-condition here
  CHECK(found.other == nullptr);
  const auto problems = ezs::check_tree(ezs::trace_of<GraspTwiceUnarmed>(), ezs::tree_of<GraspTwiceUnarmed>().view());
  REQUIRE(problems.size() == 3);
  CHECK(problems[2].code == "sibling-contradiction");
}

TEST_CASE("launch-time trees may name parameters that do not exist: did-you-mean and the list") {
  // As a task file would: a binding record built at run time, of a name that is no parameter (index -1).
  ezs::any_tree t = ezs::tree_of<Fetch>();
  t.bindings[0].child_param = "Targt";
  t.bindings[0].child_index = -1;
  const auto problems = ezs::check_tree(ezs::trace_of<Fetch>(), t.view());
  REQUIRE(problems.size() == 2);
  CHECK(problems[0].message ==
        "skill 'fetch': child 'move_arm' has no parameter 'Targt' (did you mean 'Target'?); its parameters: Arm, "
        "Target [docs/troubleshooting.md#unknown-child-parameter]");
  CHECK(problems[1].code == "unprovided-parameter");  // and Target is then not provided
}

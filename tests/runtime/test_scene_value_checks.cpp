// Scene values the simulation could not use are refused at launch, each with its code and exact message
// (docs/troubleshooting.md, one section each): the demo workcell with one seeded mistake per case.
#include <doctest/doctest.h>

#include "launch_fixture.hpp"

using ezs_test::demo_scene;
using ezs_test::demo_task;
using ezs_test::replaced;
using ezs_test::run_checks;

namespace {
const std::string kCupWeight = "skiros:Weight \"0.2\"^^xsd:float";
}

TEST_CASE("numbers: NaN, infinities and overflow are not finite, hex floats and 'inf' are no XSD numbers") {
  for (const char* value : {"NaN", "INF", "-INF", "1e309"}) {
    CAPTURE(value);
    const auto r =
        run_checks(replaced(demo_scene(), kCupWeight, std::string("skiros:Weight \"") + value + "\"^^xsd:float"),
                   demo_task(), "nan");
    const auto& p = r.only("non-finite-number");
    CHECK(p.line == 62);
    CHECK(p.message == std::string("skiros:Product-9 skiros:Weight \"") + value +
                           "\" is not a finite number (NaN, infinite or out of range)");
  }
  for (const char* value : {"0x1p3", "inf", "nan", "infinity", " 1.0"}) {
    CAPTURE(value);
    const auto r =
        run_checks(replaced(demo_scene(), kCupWeight, std::string("skiros:Weight \"") + value + "\"^^xsd:float"),
                   demo_task(), "hex");
    REQUIRE_FALSE(r.report.problems.empty());
    CHECK(r.report.problems[0].code == "literal-datatype");
    CHECK(r.report.problems[0].message ==
          std::string("skiros:Product-9 skiros:Weight \"") + value + "\" is not a number (xsd:float)");
  }
}

TEST_CASE("sizes and weights are positive") {
  const auto size =
      run_checks(replaced(demo_scene(), "skiros:SizeZ \"0.1\"^^xsd:float", "skiros:SizeZ \"-0.1\"^^xsd:float"),
                 demo_task(), "size");
  CHECK(size.only("non-positive-size").message == "skiros:Product-9 skiros:SizeZ is -0.1: sizes are positive (metres)");
  CHECK(size.only("non-positive-size").line == 61);
  for (const char* w : {"0", "-5"}) {
    const auto weight = run_checks(
        replaced(demo_scene(), kCupWeight, std::string("skiros:Weight \"") + w + "\"^^xsd:float"), demo_task(), "w");
    CHECK(weight.only("non-positive-weight").message ==
          std::string("skiros:Product-9 skiros:Weight is ") + w + ": a weight is positive (kilograms)");
  }
}

TEST_CASE("orientations: a zero quaternion is an error, a non-unit one a warning") {
  const std::string from = "skiros:OrientationX \"1.0\"^^xsd:float";
  const auto zero =
      run_checks(replaced(demo_scene(), from, "skiros:OrientationX \"0.0\"^^xsd:float"), demo_task(), "q0");
  const auto& z = zero.only("orientation-not-unit");
  CHECK(z.severity == ezs::runtime::Severity::error);
  CHECK(z.line == 35);
  CHECK(z.message.ends_with("has the orientation quaternion (0, 0, 0, 0), which is no rotation"));
  const auto half =
      run_checks(replaced(demo_scene(), from, "skiros:OrientationX \"0.5\"^^xsd:float"), demo_task(), "q5");
  const auto& h = half.only("orientation-not-unit");
  CHECK(h.severity == ezs::runtime::Severity::warning);
  CHECK(h.message.ends_with(
      "has an orientation quaternion of norm 0.5; it is normalised (write a unit quaternion to silence this)"));
  CHECK_FALSE(half.report.has_errors());
}

TEST_CASE("shapes the simulation does not have are refused, not simulated as boxes") {
  const auto r =
      run_checks(replaced(demo_scene(), "skiros:Shape \"cylinder\"", "skiros:Shape \"mesh\""), demo_task(), "shape");
  CHECK(r.only("unknown-shape").message ==
        "skiros:Product-9 skiros:Shape \"mesh\" is no shape the simulation has (box, cylinder or sphere)");
}

TEST_CASE("the scene tree: one container per element, no element inside itself") {
  const auto two = run_checks(replaced(demo_scene(), "skiros:contain skiros:TableSpot-6, skiros:TableSpot-7,",
                                       "skiros:contain skiros:Product-9, skiros:TableSpot-6, skiros:TableSpot-7,"),
                              demo_task(), "two");
  CHECK(two.only("two-containers").message ==
        "skiros:Product-9 is contained by skiros:TableSpot-6 and by skiros:Workstation-1: an element is in one place "
        "(SkiROS2's scene tree)");
  const auto self = run_checks(replaced(demo_scene(), "    skiros:contain skiros:Product-9 .",
                                        "    skiros:contain skiros:TableSpot-6, skiros:Product-9 ."),
                               demo_task(), "self");
  CHECK(self.only("containment-cycle").message ==
        "skiros:TableSpot-6 is inside itself: skiros:TableSpot-6 in skiros:TableSpot-6");
  const auto loop = run_checks(replaced(demo_scene(), "skiros:Weight \"0.2\"^^xsd:float ;",
                                        "skiros:Weight \"0.2\"^^xsd:float ;\n    skiros:contain skiros:TableSpot-6 ;"),
                               demo_task(), "loop");
  CHECK(loop.only("containment-cycle").message.find(" is inside itself: ") != std::string::npos);
}

TEST_CASE("a scene without an arm cannot run a task, an empty processor does nothing") {
  const auto arm =
      run_checks(replaced(demo_scene(), "rparts:ArmDevice-3 a rparts:ArmDevice,", "rparts:ArmDevice-3 a sumo:Device,"),
                 demo_task(), "arm");
  CHECK(arm.only("no-arm").message == "the scene has no rparts:ArmDevice: there is no arm to run the task with");
  for (const char* p : {"selector", "parallel_fs", "sequence"}) {
    CAPTURE(p);
    const auto r = run_checks(
        demo_scene(), replaced(demo_task(), "  <sequence_star>", std::string("  <sequence_star>\n    <") + p + "/>"),
        "empty");
    CHECK(r.only("empty-processor").message ==
          std::string("<") + p + "> has no children: it would end at once, without doing anything");
    CHECK(r.only("empty-processor").line == 4);
  }
}

TEST_CASE("sizes, weights and positions past what ODE can simulate are refused (ODE aborted on 1e-300 kg)") {
  const auto tiny =
      run_checks(replaced(demo_scene(), kCupWeight, "skiros:Weight \"1e-300\"^^xsd:float"), demo_task(), "tiny");
  CHECK(tiny.only("weight-out-of-range").message ==
        "skiros:Product-9 skiros:Weight is 1e-300 kg: weights are from 0.0001 to 10000 kg");
  const auto huge =
      run_checks(replaced(demo_scene(), "skiros:SizeZ \"0.1\"^^xsd:float", "skiros:SizeZ \"1e300\"^^xsd:float"),
                 demo_task(), "huge");
  CHECK(huge.only("size-out-of-range").message ==
        "skiros:Product-9 skiros:SizeZ is 1e+300 m: sizes are from 0.0001 to 100 m");
  const auto far = run_checks(replaced(demo_scene(), "skiros:PositionY \"0.3\"^^xsd:float ; skiros:PositionZ \"0.05\"",
                                       "skiros:PositionY \"1e300\"^^xsd:float ; skiros:PositionZ \"0.05\""),
                              demo_task(), "far");
  CHECK(far.only("position-out-of-range").message ==
        "skiros:Product-9 skiros:PositionY is 1e+300 m: positions are within 10000 m of the origin");
  // The bounds themselves are simulated (the run may fail physically, but ODE does not abort: measured).
  const auto edge =
      run_checks(replaced(demo_scene(), kCupWeight, "skiros:Weight \"0.0001\"^^xsd:float"), demo_task(), "edge");
  CHECK_FALSE(edge.report.has_errors());
}

TEST_CASE("frames: a BaseFrameId that names no element, and frames that contain themselves") {
  const std::string grasp = "rdfs:label \"grasp_cup\" ; skiros:BaseFrameId \"skiros:Product-9\"^^xsd:string ;";
  const auto unknown = run_checks(
      replaced(demo_scene(), grasp, "rdfs:label \"grasp_cup\" ; skiros:BaseFrameId \"skiros:Cup-1\"^^xsd:string ;"),
      demo_task(), "frame");
  const auto& u = unknown.only("unknown-frame");
  CHECK(u.line == 75);
  CHECK(u.message ==
        "skiros:GraspingPose-12's skiros:BaseFrameId \"skiros:Cup-1\" names no element (no "
        "skiros:FrameId, CURIE or IRI is that; \"\", \"world\" and \"map\" are the world frame)");
  // The cup in the frame of its own grasp pose, which is in the cup's: one error, at the BaseFrameId that closes it.
  const auto cycle = run_checks(
      replaced(demo_scene(), kCupWeight, kCupWeight + " ; skiros:BaseFrameId \"skiros:GraspingPose-12\"^^xsd:string"),
      demo_task(), "cycle");
  const auto& c = cycle.only("frame-cycle");
  CHECK(c.line == 62);  // the cup's BaseFrameId
  CHECK(c.message ==
        "frames form a cycle: skiros:GraspingPose-12 in skiros:Product-9 in skiros:GraspingPose-12 "
        "(each pose is given in the frame its skiros:BaseFrameId names)");
  for (const char* world : {"", "world", "map"}) {
    const auto ok = run_checks(
        replaced(demo_scene(), grasp,
                 std::string("rdfs:label \"grasp_cup\" ; skiros:BaseFrameId \"") + world + "\"^^xsd:string ;"),
        demo_task(), "world");
    for (const auto& p : ok.report.problems) CHECK(p.code != "unknown-frame");
  }
}

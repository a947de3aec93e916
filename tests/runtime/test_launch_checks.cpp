// A test per launch-time check: the demo workcell and task with one seeded mistake, and the exact problem.
#include <doctest/doctest.h>

#include "launch_fixture.hpp"

using ezs_test::demo_scene;
using ezs_test::demo_task;
using ezs_test::replaced;
using ezs_test::run_checks;

TEST_CASE("the demo scene and task are clean") {
  const auto r = run_checks(demo_scene(), demo_task(), "clean");
  CHECK(r.report.problems.empty());
  CHECK(ezs::runtime::format_text(r.report) == "0 error(s), 0 warning(s)\n");
}

TEST_CASE("scene: an element of a class the ontology does not declare") {
  const auto r =
      run_checks(replaced(demo_scene(), "skiros:Obstacle-8 a skiros:Obstacle,", "skiros:Obstacle-8 a skiros:Obstacel,"),
                 demo_task(), "unknown_class");
  const auto& p = r.only("unknown-class");
  CHECK(p.file == r.scene_file);
  CHECK(p.line == 54);
  CHECK(p.message == "skiros:Obstacle-8 is of class skiros:Obstacel, which the ontology does not declare");
}

TEST_CASE("scene: a relation whose object is outside the range (hasA: a pose or a device)") {
  const auto r = run_checks(replaced(demo_scene(), "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13",
                                     "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13, skiros:TableSpot-6"),
                            demo_task(), "range");
  const auto& p = r.only("scene-range");
  CHECK(p.line == 64);
  CHECK(p.message ==
        "skiros:TableSpot-6 (skiros:TableSpot) is outside the range of skiros:hasA "
        "(skiros:TransformationPose or sumo:Device), as the object of skiros:Product-9");
}

TEST_CASE("scene: a value the subject's class restricts (owl:allValuesFrom: a product hasA only poses)") {
  const auto r =
      run_checks(replaced(demo_scene(), "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13",
                          "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13, rparts:GripperEffector-5"),
                 demo_task(), "restriction");
  const auto& p = r.only("scene-restriction");
  CHECK(p.line == 64);
  CHECK(p.message ==
        "rparts:GripperEffector-5 (rparts:GripperEffector) cannot be the skiros:hasA of skiros:Product-9: a "
        "skiros:Product has only skiros:TransformationPose as its skiros:hasA");
}

TEST_CASE("scene: what SkiROS2's own scenes state is legal: a robot hasA its parts") {
  // pyrobosim_p1_scene.turtle and skill_learning_simulation.turtle (../shared/skiros2/scenes) write these.
  const auto r = run_checks(replaced(demo_scene(), "cora:Robot-2 a cora:Robot, owl:NamedIndividual ;",
                                     "cora:Robot-2 a cora:Robot, owl:NamedIndividual ;\n    skiros:hasA "
                                     "rparts:GripperEffector-5, rparts:ArmDevice-3 ;"),
                            demo_task(), "skiros2_idioms");
  CHECK(r.report.problems.empty());
}

TEST_CASE("scene: a relation whose subject is outside the domain (robotPart: sumo:Device)") {
  const auto r = run_checks(
      replaced(demo_scene(), "skiros:Reachable true ;\n    skiros:contain skiros:Product-9 .",
               "skiros:Reachable true ;\n    cora:robotPart cora:Robot-2 ;\n    skiros:contain skiros:Product-9 ."),
      demo_task(), "domain");
  const auto& p = r.only("scene-domain");
  CHECK(p.message == "skiros:TableSpot-6 (skiros:TableSpot) is outside the domain of cora:robotPart (sumo:Device)");
}

TEST_CASE("scene: a functional property with two values") {
  const auto r = run_checks(replaced(demo_scene(), "skiros:at skiros:Workstation-1 .",
                                     "skiros:at skiros:Workstation-1, skiros:TableSpot-7 ."),
                            demo_task(), "functional");
  const auto& p = r.only("functional-property");
  CHECK(p.message == "cora:Robot-2 has two values of the functional property skiros:at");
}

TEST_CASE("scene: a literal that does not parse as its datatype") {
  const auto r =
      run_checks(replaced(demo_scene(), "skiros:Weight \"0.2\"^^xsd:float", "skiros:Weight \"light\"^^xsd:float"),
                 demo_task(), "literal");
  REQUIRE(r.report.problems.size() == 2);  // against the property's range, and against its own ^^datatype
  CHECK(r.report.problems[0].code == "literal-datatype");
  CHECK(r.report.problems[0].message == "skiros:Product-9 skiros:Weight \"light\" is not a number (xsd:float)");
}

TEST_CASE("task: an unknown skill, with did-you-mean") {
  const auto r = run_checks(demo_scene(), replaced(demo_task(), "type=\"place\"", "type=\"plcae\""), "unknown_skill");
  const auto& p = r.only("unknown-skill");
  CHECK(p.file == r.task_file);
  CHECK(p.line == 5);
  CHECK(p.message == "unknown skill 'plcae' (did you mean 'place'?)");
}

TEST_CASE("task: an unknown parameter, with did-you-mean and the skill's parameters") {
  const auto r =
      run_checks(demo_scene(), replaced(demo_task(), "PlacingLocation=", "PlacingLocaton="), "unknown_param");
  const auto& p = r.only("unknown-child-parameter");
  CHECK(p.line == 5);
  CHECK(p.message ==
        "task 'demo': child 'place' has no parameter 'PlacingLocaton' (did you mean 'PlacingLocation'?); its "
        "parameters: Robot, Arm, PlacingPose, ApproachPose, PlacingLocation, Object, Gripper "
        "[docs/troubleshooting.md#unknown-child-parameter]");
  CHECK(r.only("unprovided-parameter").message.find("required parameter 'PlacingLocation' is not provided") !=
        std::string::npos);
}

TEST_CASE("task: an element that is not in the scene") {
  const auto r = run_checks(
      demo_scene(), replaced(demo_task(), "Object=\"skiros:Product-9\"", "Object=\"skiros:Product-90\""), "missing");
  const auto& p = r.only("missing-element");
  CHECK(p.line == 4);
  CHECK(p.message == "skill 'pick' parameter 'Object' is skiros:Product-90, which is not in the scene");
}

TEST_CASE("task: an element of the wrong class") {
  const auto r = run_checks(
      demo_scene(),
      replaced(demo_task(), "PlacingLocation=\"skiros:TableSpot-7\"", "PlacingLocation=\"skiros:Product-9\""),
      "wrong_class");
  const auto& p = r.only("element-class");
  CHECK(p.message ==
        "skill 'place' parameter 'PlacingLocation' is skiros:Product-9, a skiros:Product; it needs a skiros:Location");
}

TEST_CASE("task: a literal of the wrong datatype") {
  const std::string task =
      "<task name=\"mark\">\n  <skill type=\"wm_set_relation\" Src=\"skiros:TableSpot-6\" Relation=\"skiros:contain\"\n"
      "         Dst=\"skiros:Product-9\" RelationState=\"maybe\"/>\n</task>\n";
  const auto r = run_checks(demo_scene(), task, "literal_task");
  const auto& p = r.only("literal-datatype");
  CHECK(p.line == 3);  // libxml2 gives an element the line its start tag ends on
  CHECK(p.message ==
        "skill 'wm_set_relation' parameter 'RelationState' is \"maybe\", which is not a boolean (xsd:boolean)");
}

TEST_CASE("task: a relation given as a term is held against its domain and range (the EzSkiROS paper's example)") {
  const std::string task =
      "<task name=\"mark\">\n  <skill type=\"wm_set_relation\" Src=\"skiros:Product-9\" Relation=\"cora:robotPart\"\n"
      "         Dst=\"skiros:TableSpot-6\"/>\n</task>\n";
  const auto r = run_checks(demo_scene(), task, "term_relation");
  std::vector<std::string> found;
  for (const auto& p : r.report.problems)
    if (p.code == "term-relation") {
      CHECK(p.line == 3);
      found.push_back(p.message);
    }
  CHECK(found == std::vector<std::string>{
                     "skill 'wm_set_relation': Src skiros:Product-9 (a skiros:Product) is outside the domain of "
                     "Relation cora:robotPart (sumo:Device)",
                     "skill 'wm_set_relation': Dst skiros:TableSpot-6 (a skiros:TableSpot) is outside the range of "
                     "Relation cora:robotPart (cora:Robot)"});
  // The relation the task means is clean.
  const auto fine = run_checks(
      demo_scene(),
      "<task name=\"mark\">\n  <skill type=\"wm_set_relation\" Src=\"skiros:TableSpot-6\" Relation=\"skiros:contain\" "
      "Dst=\"skiros:Product-9\"/>\n</task>\n",
      "term_relation_fine");
  for (const auto& p : fine.report.problems) CHECK(p.code != "term-relation");
}

TEST_CASE("task: a data property given as a term: the value must be of its datatype") {
  const std::string task =
      "<task name=\"weigh\">\n  <skill type=\"wm_set_properties\" Src=\"skiros:Product-9\" Property=\"skiros:Weight\" "
      "Value=\"heavy\"/>\n</task>\n";
  const auto r = run_checks(demo_scene(), task, "term_data");
  const auto& p = r.only("term-relation");
  CHECK(p.line == 2);
  CHECK(p.message ==
        "skill 'wm_set_properties': Value is \"heavy\", which is not a number (the range of Property skiros:Weight, "
        "xsd:float)");
}

TEST_CASE("a line break in a value from the task cannot forge a line of the text report") {
  const std::string task =
      "<task name=\"weigh\">\n  <skill type=\"wm_set_properties\" Src=\"skiros:Product-9\" Property=\"skiros:Weight\" "
      "Value=\"x&#10;/etc/passwd:1: error: forged\"/>\n</task>\n";
  const auto r = run_checks(demo_scene(), task, "forged");
  const std::string text = ezs::runtime::format_text(r.report);
  CHECK(text.find("\n/etc/passwd") == std::string::npos);
  CHECK(text.find("Value is \"x<U+000A>/etc/passwd:1: error: forged\", which is not a number") != std::string::npos);
  CHECK(r.only("term-relation").message.find("x\n/etc/passwd") != std::string::npos);  // the JSON keeps it exact
}

TEST_CASE("task: the compound-skill tree rules apply to task trees (remapped twice)") {
  const std::string task =
      "<task name=\"t\">\n  <param name=\"Cup\" type=\"skiros:Product\" value=\"skiros:Product-9\"/>\n"
      "  <skill type=\"pick\" Object=\"$Cup\" Object=\"skiros:Product-9\" "
      "Gripper=\"rparts:GripperEffector-5\"/>\n</task>\n";
  // Duplicate attributes are not well-formed XML: the reader refuses the file.
  CHECK_THROWS_WITH_AS(run_checks(demo_scene(), task, "dup"), doctest::Contains("Attribute Object redefined"),
                       ezs::ontology::InputError);
}

TEST_CASE("task: a required parameter nothing provides") {
  const auto r = run_checks(demo_scene(),
                            replaced(demo_task(), " Gripper=\"rparts:GripperEffector-5\"/>\n    <skill type=\"place\"",
                                     "/>\n    <skill type=\"place\""),
                            "unprovided");
  const auto& p = r.only("unprovided-parameter");
  CHECK(p.line == 4);
  CHECK(p.message ==
        "task 'demo': child 'pick' required parameter 'Gripper' is not provided: the task has no parameter of that "
        "name, and no remap, specify or earlier sibling provides it [docs/troubleshooting.md#unprovided-parameter]");
}

// The demo task with a third child after its place (libxml2 numbers it line 6).
static std::string with_third_child(const std::string& child) {
  return replaced(demo_task(), "\n  </sequence_star>", "\n    " + child + "\n  </sequence_star>");
}
// A place of `object` with `gripper` onto spot_b, as a task file's child.
static std::string place(const std::string& object, const std::string& gripper = "rparts:GripperEffector-5") {
  return "<skill type=\"place\" Object=\"" + object + "\" Gripper=\"" + gripper +
         "\" PlacingLocation=\"skiros:TableSpot-7\"/>";
}

// The one problem of a task whose second place of the cup, at task line `line`, comes after the first: the
// first place leaves the gripper empty.
static void check_place_after_place(const ezs_test::LaunchRun& r, int line) {
  const auto& p = r.only("sibling-contradiction");
  CHECK(p.file == r.task_file);
  CHECK(p.line == line);
  CHECK(p.message ==
        "task 'demo': child 'place' pre-condition 5 (on 'Gripper', line 63) contradicts post-condition 2 of the "
        "earlier sibling 'place' (line 66) [docs/troubleshooting.md#sibling-contradiction]");
  CHECK(r.report.problems.size() == 1);
}

TEST_CASE("task: an earlier sibling's post-condition contradicts a pre-condition, on elements the task names") {
  // place, then place the same cup with the same gripper again: the first place leaves the gripper empty.
  check_place_after_place(run_checks(demo_scene(), with_third_child(place("skiros:Product-9")), "sibling_named"), 6);
}

TEST_CASE("task: the sibling rule compares named elements by id, and the latest earlier sibling decides") {
  // A pick in between holds the cup again: the latest sibling that mentions the statement decides.
  const auto again = run_checks(
      demo_scene(),
      with_third_child("<skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>\n    " +
                       place("skiros:Product-9")),
      "sibling_again");
  CHECK(again.report.problems.empty());
  // Other elements: the first place emptied the gripper of the cup, not of a plate, and not a spare gripper.
  const std::string plate = "\nskiros:Product-20 a skiros:Product, owl:NamedIndividual ;\n    rdfs:label \"plate\" .\n";
  const auto other_object =
      run_checks(demo_scene() + plate, with_third_child(place("skiros:Product-20")), "sibling_object");
  // No contradiction; but no skill held the plate (test_task_state.cpp).
  CHECK(other_object.only("unmet-pre-condition").line == 6);
  CHECK(other_object.report.problems.size() == 1);
  const std::string spare =
      "\nrparts:GripperEffector-21 a rparts:GripperEffector, owl:NamedIndividual ;\n    rdfs:label \"spare\" ;\n"
      "    sumo:part rparts:ArmDevice-3 ;\n    skiros:ContainerState \"Empty\"^^xsd:string .\n";
  const auto other_subject =
      run_checks(demo_scene() + spare, with_third_child(place("skiros:Product-9", "rparts:GripperEffector-21")),
                 "sibling_subject");
  // No contradiction; but the spare gripper never held the cup.
  CHECK(other_subject.only("unmet-pre-condition").line == 6);
  CHECK(other_subject.report.problems.size() == 1);
}

TEST_CASE("task: the sibling rule compares the children of a nested sequence with the siblings before it") {
  // The second place inside a sequence of its own (libxml2 numbers it line 7): it runs right after the first.
  const auto nested =
      run_checks(demo_scene(), with_third_child("<sequence>\n      " + place("skiros:Product-9") + "\n    </sequence>"),
                 "sibling_nested");
  check_place_after_place(nested, 7);
}

TEST_CASE("task: a tree of more than 512 nodes is compared as a small one: a nested sequence once") {
  // 300 picks and places of the cup, a pick, then a sequence_star of two places (node 603 on): the second place
  // comes after the first. The rules once knew the parents of the first 512 nodes only, took that sequence_star
  // for an outermost sequence, compared it again and reported its problem twice.
  const std::string pick = "<skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>";
  std::string children;
  for (int i = 0; i < 300; ++i) children += pick + "\n    " + place("skiros:Product-9") + "\n    ";
  children += pick + "\n    <sequence_star>\n      " + place("skiros:Product-9") + "\n      " +
              place("skiros:Product-9") + "\n    </sequence_star>";
  check_place_after_place(run_checks(demo_scene(), with_third_child(children), "sibling_large"), 609);
}

TEST_CASE("task: a selector whose every alternative an earlier sibling contradicts always fails") {
  // Two places of the cup just placed (libxml2 numbers the first line 7): neither can start, reported once.
  const auto both = run_checks(demo_scene(),
                               with_third_child("<selector>\n      " + place("skiros:Product-9") + "\n      " +
                                                place("skiros:Product-9") + "\n    </selector>"),
                               "sibling_selector");
  check_place_after_place(both, 7);
  // A pick as the second alternative can start: the selector may succeed.
  const auto either = run_checks(
      demo_scene(),
      with_third_child("<selector>\n      " + place("skiros:Product-9") +
                       "\n      <skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"rparts:GripperEffector-5\"/>"
                       "\n    </selector>"),
      "sibling_selector_pick");
  CHECK(ezs::runtime::format_text(either.report) == "0 error(s), 0 warning(s)\n");
}

TEST_CASE("task: the sibling rule takes a task parameter, its value and the value's IRI for one element") {
  // The gripper of the second place written three ways: as the element id, as another task parameter with
  // the same value, as the id's IRI. Each is the gripper the first place (given $Hand, after a pick on its line)
  // left empty, at line 6.
  const auto task = [](const std::string& second) {
    return "<task name=\"demo\">\n"
           "  <param name=\"Hand\" type=\"rparts:GripperEffector\" value=\"rparts:GripperEffector-5\"/>\n"
           "  <param name=\"Also\" type=\"rparts:GripperEffector\" value=\"rparts:GripperEffector-5\"/>\n"
           "  <sequence_star>\n"
           "    <skill type=\"pick\" Object=\"skiros:Product-9\" Gripper=\"$Hand\"/>" +
           place("skiros:Product-9", "$Hand") + "\n    " + second +
           "\n  </sequence_star>\n"
           "</task>\n";
  };
  check_place_after_place(run_checks(demo_scene(), task(place("skiros:Product-9")), "sibling_value"), 6);
  check_place_after_place(run_checks(demo_scene(), task(place("skiros:Product-9", "$Also")), "sibling_same_value"), 6);
  // The first place with the id and the second with its IRI, no task parameter involved.
  const std::string iri = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#GripperEffector-5";
  check_place_after_place(run_checks(demo_scene(), with_third_child(place("skiros:Product-9", iri)), "sibling_iri"), 6);
  // Another gripper, by parameter: no contradiction.
  const std::string spare =
      "\nrparts:GripperEffector-21 a rparts:GripperEffector, owl:NamedIndividual ;\n    rdfs:label \"spare\" ;\n"
      "    sumo:part rparts:ArmDevice-3 ;\n    skiros:ContainerState \"Empty\"^^xsd:string .\n";
  const auto other = run_checks(
      demo_scene() + spare,
      replaced(task(place("skiros:Product-9", "$Also")), "value=\"rparts:GripperEffector-5\"/>\n  <sequence_star>",
               "value=\"rparts:GripperEffector-21\"/>\n  <sequence_star>"),
      "sibling_other_value");
  // No contradiction; but the spare gripper never held the cup.
  CHECK(other.only("unmet-pre-condition").line == 6);
  CHECK(other.report.problems.size() == 1);
}

TEST_CASE("task: a task parameter of an incompatible class") {
  const std::string task =
      "<task name=\"t\">\n  <param name=\"Gripper\" type=\"skiros:Location\" value=\"skiros:TableSpot-6\"/>\n"
      "  <skill type=\"pick\" Object=\"skiros:Product-9\"/>\n</task>\n";
  const auto r = run_checks(demo_scene(), task, "incompatible");
  const auto& p = r.only("incompatible-classes");
  CHECK(p.message ==
        "task 't': child 'pick' parameter 'Gripper' (rparts:GripperEffector) is bound to the task's 'Gripper' "
        "(skiros:Location); no element can be both [docs/troubleshooting.md#incompatible-classes]");
}

TEST_CASE("task: a task that references itself") {
  const auto r = run_checks(demo_scene(), replaced(demo_task(), "type=\"place\"", "type=\"demo\""), "self");
  CHECK(r.only("task-cycle").message == "task 'demo' references itself");
}

TEST_CASE("task: an inferred parameter with no grounding in the scene is a warning naming the condition") {
  const auto r = run_checks(replaced(demo_scene(), "skiros:hasA skiros:GraspingPose-12, skiros:ApproachPose-13",
                                     "skiros:hasA skiros:ApproachPose-13"),
                            demo_task(), "grounding");
  const auto& p = r.only("no-grounding");
  CHECK(p.severity == ezs::runtime::Severity::warning);
  CHECK(p.line == 4);
  CAPTURE(p.message);
  CHECK(p.message.rfind("skill 'pick': no skiros:GraspingPose for inferred parameter 'GraspPose' satisfies "
                        "Object.skiros:hasA(GraspPose) (line ",
                        0) == 0);
  CHECK(p.message.find("): the elements it relates to are of other classes") != std::string::npos);
  CHECK_FALSE(r.report.has_errors());
}

TEST_CASE("every problem is reported, not just the first") {
  const auto r =
      run_checks(replaced(demo_scene(), "skiros:Obstacle-8 a skiros:Obstacle,", "skiros:Obstacle-8 a skiros:Obstacel,"),
                 replaced(demo_task(), "type=\"place\"", "type=\"plcae\""), "many");
  CAPTURE(ezs::runtime::format_text(r.report));
  CHECK(r.report.count(ezs::runtime::Severity::error) == 2);
  CHECK(r.report.count(ezs::runtime::Severity::warning) == 0);
  const std::string text = ezs::runtime::format_text(r.report);
  CHECK(text.find(r.scene_file + "\n  " + r.scene_file + ":54: error: ") != std::string::npos);
  CHECK(text.find(r.task_file + "\n  " + r.task_file + ":5: error: unknown skill 'plcae'") != std::string::npos);
}

TEST_CASE("a 100,000-element scene loads and is checked without a crash") {
  std::string scene = demo_scene();
  std::string extra;
  for (int i = 0; i < 100000; ++i)
    extra += "skiros:Product-" + std::to_string(1000 + i) + " a skiros:Product ; skiros:Weight \"0.1\"^^xsd:float .\n";
  const auto r = run_checks(scene + extra, demo_task(), "huge");
  CHECK(r.report.problems.empty());
}

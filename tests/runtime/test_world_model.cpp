// The world model: elements, relations, indexes by class (subclass closure) and property (sub-properties),
// SkiROS2 scenes in and out.
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <csignal>

#include "ezskiros/ontology/ontology_loader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/runtime/scene_io.hpp"
#include "launch_fixture.hpp"

using namespace ezs::runtime;

namespace {
const std::string S = "http://rvmi.aau.dk/ontologies/skiros.owl#";
const std::string R = "http://www.inf.ufrgs.br/phi-group/ontologies/RParts.owl#";

struct Demo {
  ezs::ontology::OntologyModel onto;
  std::unique_ptr<WorldModel> world;
  Demo() {
    LaunchOptions o;
    o.scene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
    auto l = load_launch(o, EZS_PROJECT_ONTOLOGY);
    onto = std::move(*l.ontology);
    world = std::make_unique<WorldModel>(onto);
    add_scene_graph(*world, ezs::ontology::read_turtle(o.scene));
  }
};
}  // namespace

TEST_CASE("a scene loads into typed elements with labels, data values and relations") {
  Demo d;
  const WorldModel& w = *d.world;
  CHECK(w.size() == 14);
  const Element* cup = w.find(S + "Product-9");
  REQUIRE(cup != nullptr);
  CHECK(cup->type == S + "Product");
  CHECK(cup->label == "cup");
  REQUIRE(w.values(*cup, S + "Weight").size() == 1);
  CHECK(w.values(*cup, S + "Weight")[0]->value == Literal{"0.2", "http://www.w3.org/2001/XMLSchema#float"});
  CHECK(w.holds(S + "TableSpot-6", S + "contain", S + "Product-9"));
  CHECK(w.curie(cup->id) == "skiros:Product-9");
}

TEST_CASE("an element id written as a CURIE, an IRI or an IRI in angle brackets is one IRI") {
  Demo d;
  const WorldModel& w = *d.world;
  CHECK(w.expand("skiros:Product-9") == S + "Product-9");
  CHECK(w.expand(S + "Product-9") == S + "Product-9");
  CHECK(w.expand("<" + S + "Product-9>") == S + "Product-9");
  CHECK(w.expand("nope:Product-9").empty());  // an unknown prefix
}

TEST_CASE("queries by class include subclasses, by property include sub-properties") {
  Demo d;
  const WorldModel& w = *d.world;
  std::vector<std::string> locations;
  for (const Element* e : w.of_class(S + "TransformationPose")) locations.push_back(w.curie(e->id));
  CHECK(locations == std::vector<std::string>{"skiros:ApproachPose-11", "skiros:ApproachPose-13",
                                              "skiros:GraspingPose-12", "skiros:PlacingPose-10",
                                              "skiros:TransformationPose-4"});
  // skiros:hasA and skiros:contain are sub-properties of skiros:spatiallyRelated.
  CHECK(w.objects(S + "Product-9", S + "spatiallyRelated") ==
        std::vector<std::string>{S + "ApproachPose-13", S + "GraspingPose-12"});
  CHECK(w.subjects(S + "contain", S + "Product-9") == std::vector<std::string>{S + "TableSpot-6"});
  CHECK(w.holds(S + "Product-9", S + "spatiallyRelated", S + "GraspingPose-12"));
}

TEST_CASE("add, update, relate, unrelate, remove keep the indexes right") {
  Demo d;
  WorldModel& w = *d.world;
  Element box;
  box.type = S + "Product";
  box.label = "box";
  const std::string id = w.add(box).id;
  CHECK(id == S + "Product-14");  // the next SkiROS2 id after the loaded ones
  CHECK(w.relate(S + "TableSpot-7", S + "contain", id));
  CHECK(w.subjects(S + "contain", id) == std::vector<std::string>{S + "TableSpot-7"});
  CHECK(w.of_class(S + "Product").size() == 2);
  CHECK(w.unrelate(S + "TableSpot-7", S + "contain", id));
  CHECK_FALSE(w.holds(S + "TableSpot-7", S + "contain", id));
  CHECK(w.relate(S + "TableSpot-7", S + "contain", id));
  CHECK(w.remove(id));
  CHECK(w.find(id) == nullptr);
  CHECK(w.subjects(S + "contain", id).empty());
  CHECK(w.of_class(S + "Product").size() == 1);
  CHECK(w.set_value(R + "GripperEffector-5", S + "ContainerState", {"Full", ""}));
  CHECK(w.values(*w.find(R + "GripperEffector-5"), S + "ContainerState")[0]->value.lexical == "Full");
}

TEST_CASE("saving a scene and loading it back gives the same world model, saving is atomic") {
  Demo d;
  ezs_test::TempDir dir("scene_save");
  const std::string path = dir.file("saved.turtle");
  save_scene(*d.world, path);
  CHECK(ezs_test::temporaries_of(path).empty());
  WorldModel again(d.onto);
  add_scene_graph(again, ezs::ontology::read_turtle(path));
  CHECK(again == *d.world);
  // Saving twice gives the same bytes.
  const std::string first = ezs_test::slurp(path);
  save_scene(again, path);
  CHECK(ezs_test::slurp(path) == first);
  // A directory that does not exist: an error naming the file, nothing left behind.
  CHECK_THROWS_AS(save_scene(again, dir.file("missing/dir/x.turtle")), ezs::ontology::InputError);
}

TEST_CASE("literals with quotes, backslashes and newlines survive a round trip") {
  Demo d;
  d.world->set_value(S + "Product-9", S + "Shape", {"a \"quoted\"\\ line\nnext\ttab", ""});
  ezs_test::TempDir dir("scene_escape");
  save_scene(*d.world, dir.file("s.turtle"));
  WorldModel again(d.onto);
  add_scene_graph(again, ezs::ontology::read_turtle(dir.file("s.turtle")));
  CHECK(again == *d.world);
}

TEST_CASE("the real SkiROS2 scenes load (and round-trip)") {
  ezs_test::require_shared();
  ezs::ontology::Diagnostics diag;
  std::vector<std::string> owl = {ezs_test::shared("owl/skiros.owl"), ezs_test::shared("owl/skirosExtra.owl")};
  for (const char* f : {"RParts.owl", "cora.owl", "coraX.owl", "sumo.owl"})
    owl.push_back(ezs_test::shared(std::string("owl/IEEE-1872-2015/") + f));
  const auto onto = ezs::ontology::load_ontology({owl, {}}, diag);
  for (const char* scene :
       {"examples_planning_scene.turtle", "pyrobosim_p1_scene.turtle", "skill_learning_simulation.turtle"}) {
    CAPTURE(std::string(scene));
    WorldModel w(onto);
    add_scene_graph(w, ezs::ontology::read_turtle(ezs_test::shared(std::string("scenes/") + scene)));
    CHECK(w.size() >= 5);
    // SkiROS2 writes its skill classes as `a owl:class` (lower case): schema, not elements of a class "owl:class".
    for (const auto& [id, e] : w.elements()) CHECK(e.type != "http://www.w3.org/2002/07/owl#class");
    CHECK(w.find("http://rvmi.aau.dk/ontologies/skiros.owl#Pick") == nullptr);
    ezs_test::TempDir dir("real_scene");
    save_scene(w, dir.file("s.turtle"));
    WorldModel again(onto);
    add_scene_graph(again, ezs::ontology::read_turtle(dir.file("s.turtle")));
    CHECK(again == w);
  }
}

TEST_CASE("a writer killed mid-save leaves the previous scene intact") {
  Demo d;
  ezs_test::TempDir dir("scene_kill");
  const std::string path = dir.file("scene.turtle");
  save_scene(*d.world, path);
  const std::string before = ezs_test::slurp(path);
  // A much larger world, so that saving takes a while; the child saves it and is killed while it does. Below
  // the scene limit, so that a save that finished before the kill reads back (a slow, loaded machine).
  for (int i = 0; i < 190000; ++i) {
    Element e;
    e.type = S + "Product";
    e.label = "filler";
    d.world->add(e);
  }
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    save_scene(*d.world, path);
    ::_exit(0);
  }
  // Kill it while it writes: once its temporary file exists (or after 10 s, whichever comes first).
  for (int i = 0; i < 10000 && ezs_test::temporaries_of(path).empty(); ++i) ::usleep(1000);
  const bool caught_writing = !ezs_test::temporaries_of(path).empty();
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  // Either the save finished before the kill (a whole new scene) or the old file is untouched: never half of one.
  const std::string after = ezs_test::slurp(path);
  if (after != before) {
    WorldModel again(d.onto);
    add_scene_graph(again, ezs::ontology::read_turtle(path));
    CHECK(again == *d.world);
  } else {
    CHECK(after == before);
  }
  const std::string when = caught_writing ? "while writing its temporary file" : "before it wrote";
  const std::string message = "the writer was killed " + when;
  MESSAGE(message);
}

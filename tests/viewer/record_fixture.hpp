// Small run records for the viewer's tests, written to files in the test's build directory.
#pragma once

#include <fstream>
#include <string>

namespace ezs_test {

// A valid record: one link, one object, two samples, one plan, in the layout Recorder writes (one key per line
// where the tests point at lines).
inline std::string minimal_record(const std::string& sample_links = "[[0,0,0,0,0,0,1]]",
                                  const std::string& shape_type = "box") {
  return std::string("{\n") +                                                                                      // 1
         "\"format\": \"ezskiros-record/2\",\n" +                                                                  // 2
         "\"seed\": 1,\n" +                                                                                        // 3
         "\"outcome\": \"success\",\n" +                                                                           // 4
         "\"report\": null,\n" +                                                                                   // 5
         "\"scene\": {\"links\": [{\"name\": \"base_link\", \"finger\": false,\n" +                                // 6
         "  \"shapes\": [{\"type\": \"" + shape_type + "\", \"size\": [1,1,1], \"radius\": 1, \"length\": 1,\n" +  // 7
         "  \"pose\": [0,0,0,0,0,0,1]}]}],\n" +                                                                    // 8
         "  \"objects\": [{\"id\": \"http://x/a#Cup-1\", \"label\": \"x:Cup-1\", \"dynamic\": true,\n" +           // 9
         "  \"shape\": {\"type\": \"cylinder\", \"radius\": 0.03, \"length\": 0.1, \"pose\": [0,0,0,0,0,0,1]}}],\n" +  // 10
         "  \"joints\": [{\"name\": \"j1\", \"lower\": -3, \"upper\": 3}]},\n" +                               // 11
         "\"events\": [{\"t\": 0, \"node\": \"demo/pick@4\", \"state\": \"running\", \"detail\": \"\"}],\n" +  // 12
         "\"messages\": [],\n" +                                                                               // 13
         "\"trajectories\": [{\"t\": 0, \"node\": \"demo/pick@4/move_arm#2\", \"planning_ms\": 1.5, \"duration\": "
         "1,\n" +                                                                                 // 14
         "  \"waypoints\": [[0]], \"tcp_path\": [[0,0,0]]}],\n" +                                 // 15
         "\"world_changes\": [{\"t\": 0.5, \"change\": \"+ x:Gripper x:contain x:Cup-1\"}],\n" +  // 16
         "\"samples\": [\n" +                                                                     // 17
         "  {\"t\": 0, \"joints\": [0.5], \"gripper\": 0.04, \"held\": \"\", \"objects\": {\"http://x/a#Cup-1\": "
         "[0,0,0,0,0,0,1]},\n" +                                                                     // 18
         "   \"links\": [[0,0,0,0,0,0,1]]},\n" +                                                     // 19
         "  {\"t\": 0.1, \"joints\": [0.6], \"gripper\": 0.03, \"held\": \"http://x/a#Cup-1\",\n" +  // 20
         "   \"objects\": {\"http://x/a#Cup-1\": [0,0,0,0,0,0,1]},\n" +                              // 21
         "   \"links\": " +
         sample_links + "}\n" +  // 22
         "]\n" +                 // 23
         "}\n";
}

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(EZS_VIEWER_TEST_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

}  // namespace ezs_test

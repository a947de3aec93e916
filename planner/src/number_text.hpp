// Numbers in the planner's messages as people write them: "2 s", "0.85 m" (printf's %g, six significant digits),
// where std::to_string would print "2.000000 s".
#pragma once

#include <cstdio>
#include <string>

namespace ezs::planner {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace ezs::planner

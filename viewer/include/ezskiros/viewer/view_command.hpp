// What `ezskiros view` and `ezskiros plot` do (their command line is skills/app's): the replay page of a
// recorded run, one self-contained HTML file; PNG plots of a run (joint positions with their limits, planning
// time per motion), drawn by gnuplot.
#pragma once

#include <string>
#include <vector>

namespace ezs::viewer {

/// Reads and checks `record_path`, writes the page to `html_path` (atomically). Throws ontology::InputError.
void write_view(const std::string& record_path, const std::string& html_path);

/// `record.json` -> `record.html`; other names get ".html" appended.
std::string default_html_path(const std::string& record_path);

/// Reads and checks `record_path`, writes `<dir>/<stem>-joints.png` and `<dir>/<stem>-planning.png`; returns
/// them. Throws ontology::InputError (a bad record, gnuplot missing or failing).
std::vector<std::string> write_record_plots(const std::string& record_path, const std::string& dir,
                                            const std::string& stem);

}  // namespace ezs::viewer

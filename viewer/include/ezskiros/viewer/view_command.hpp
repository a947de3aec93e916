// `ezskiros view RECORD [--out FILE.html]`: the replay page of a recorded run, one self-contained HTML file.
// `ezskiros plot RECORD [--out-dir DIR]`: PNG plots of a run (joint positions with their limits, planning time
// per motion), drawn by gnuplot.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace ezs::viewer {

/// Reads and checks `record_path`, writes the page to `html_path` (atomically). Throws ontology::InputError.
void write_view(const std::string& record_path, const std::string& html_path);

/// `record.json` -> `record.html`; other names get ".html" appended.
std::string default_html_path(const std::string& record_path);

int view_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int plot_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace ezs::viewer

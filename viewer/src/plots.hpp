// PNG plots of a recorded run, drawn by gnuplot: the joints against time with their limits, and the planning
// time of each motion.
#pragma once

#include <string>
#include <vector>

#include "record_file.hpp"

namespace ezs::viewer {

/// The gnuplot script drawing `record` into `<dir>/<stem>-joints.png` and `<dir>/<stem>-planning.png`, with
/// its data inline (datablocks): also what `ezskiros plot --script` prints.
std::string plot_script(const RecordFile& record, const std::string& dir, const std::string& stem);

/// Runs gnuplot on plot_script(); returns the files written. Throws codegen::InputError when gnuplot is
/// missing or fails (naming the record).
std::vector<std::string> write_plots(const RecordFile& record, const std::string& dir, const std::string& stem);

}  // namespace ezs::viewer

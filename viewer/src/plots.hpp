// PNG plots of a recorded run, drawn by gnuplot: the joints against time with their limits, and the planning
// time of each motion.
#pragma once

#include <string>
#include <vector>

#include "record_file.hpp"

namespace ezs::viewer {

/// The gnuplot script drawing `record` into the two PNG files, with its numbers inline (datablocks) and every
/// string from the record as a gnuplot single-quoted string (never program text: a record cannot run
/// anything through gnuplot).
std::string plot_script(const RecordFile& record, const std::string& joints_png, const std::string& planning_png);

/// Runs gnuplot (no shell) on plot_script() in a private directory under `dir`, then moves the PNGs to
/// `<dir>/<stem>-joints.png` and `<dir>/<stem>-planning.png`; returns them. Throws ontology::InputError when
/// gnuplot is missing or fails (naming the record).
std::vector<std::string> write_plots(const RecordFile& record, const std::string& dir, const std::string& stem);

}  // namespace ezs::viewer

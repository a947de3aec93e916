#include "ezskiros/app/view_commands.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/viewer/view_command.hpp"

namespace ezs::app {

namespace {
/// Runs `f`; a bad record is exit 2 with its message, never an exception out of the program.
template <class F>
int guarded(const std::string& record, std::ostream& err, F&& f) {
  try {
    f();
    return exit_code::ok;
  } catch (const ontology::InputError& e) {
    err << e.what() << "\n";
  } catch (const nlohmann::json::exception& e) {  // a shape the record check missed: still an error, not a crash
    err << ontology::one_line(record + ": error: not a usable run record: " + e.what()) << "\n";
  }
  return exit_code::unusable_input;
}
}  // namespace

Subcommand view_command() {
  return {"view", "the replay page of a recorded run", [](CLI::App& sub, Streams io, auto code) {
            sub.footer(
                "The replay page of a run recorded with `ezskiros run --record` or `ezskiros demo`: one HTML file "
                "that needs no network (three.js is inside). Exit 0: written; 2: unusable record; 64: usage error.");
            auto record = std::make_shared<std::string>(), html = std::make_shared<std::string>();
            sub.add_option("RECORD", *record, "the run record (JSON)")->required();
            sub.add_option("--out", *html, "the page to write (default: RECORD with .html for .json)");
            sub.callback([record, html, io, code] {
              if (html->empty()) *html = viewer::default_html_path(*record);
              *code = guarded(*record, io.err, [&] { viewer::write_view(*record, *html); });
              if (*code == exit_code::ok)
                io.out << "viewer written to " << ontology::one_line(*html)
                       << " (open it in a browser; it needs no network)\n";
            });
          }};
}

Subcommand plot_command() {
  return {"plot", "PNG plots of a recorded run", [](CLI::App& sub, Streams io, auto code) {
            sub.footer(
                "PNG plots of a recorded run with gnuplot: DIR/<name>-joints.png (joint positions against time, with "
                "the limits) and DIR/<name>-planning.png (planning time per motion). Exit 0: written; 2: unusable "
                "record or gnuplot missing; 64: usage error.");
            auto record = std::make_shared<std::string>(), dir = std::make_shared<std::string>();
            sub.add_option("RECORD", *record, "the run record (JSON)")->required();
            sub.add_option("--out-dir", *dir, "where to write the plots (default: the record's directory)");
            sub.callback([record, dir, io, code] {
              const std::filesystem::path path(*record);
              if (dir->empty()) *dir = path.has_parent_path() ? path.parent_path().string() : ".";
              *code = guarded(*record, io.err, [&] {
                for (const auto& file : viewer::write_record_plots(*record, *dir, path.stem().string()))
                  io.out << "plot written to " << ontology::one_line(file) << "\n";
              });
            });
          }};
}

}  // namespace ezs::app

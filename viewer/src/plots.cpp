#include "plots.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ezskiros/codegen/diagnostics.hpp"

namespace ezs::viewer {

namespace {
std::string quoted(const std::string& s) {  // a gnuplot single-quoted string
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}
// The last two segments of a node path: "pick@4/move_arm#2".
std::string short_node(const std::string& path) {
  const auto last = path.rfind('/');
  if (last == std::string::npos || last == 0) return path;
  const auto before = path.rfind('/', last - 1);
  return before == std::string::npos ? path : path.substr(before + 1);
}
}  // namespace

std::string plot_script(const RecordFile& record, const std::string& dir, const std::string& stem) {
  const nlohmann::json& j = record.json;
  std::ostringstream g;
  g.precision(6);
  g << "# ezskiros plot " << record.path << "\n";
  g << "$joints << EOD\n";
  for (const auto& s : j["samples"]) {
    g << s["t"].get<double>();
    for (const auto& q : s["joints"]) g << ' ' << q.get<double>();
    g << '\n';
  }
  g << "EOD\n";
  g << "$plans << EOD\n";
  int n = 0;
  for (const auto& p : j["trajectories"]) {
    const std::string label =
        p.contains("node") ? short_node(p["node"].get<std::string>()) : "motion " + std::to_string(n + 1);
    g << n++ << ' ' << p["planning_ms"].get<double>() << ' ' << p["duration"].get<double>() << " \"" << label << "\"\n";
  }
  g << "EOD\n";
  const nlohmann::json& joints =
      j.contains("scene") && !j["scene"].is_null() ? j["scene"]["joints"] : nlohmann::json::array();
  g << "set terminal pngcairo size 960,640 font 'DejaVu Sans,9'\n";
  g << "set output " << quoted(dir + "/" + stem + "-joints.png.tmp") << "\n";
  g << "set multiplot layout 2,3 title "
    << quoted("joint positions (rad) against time (s); dashed: the limits; shaded: an object held. " + record.path +
              ": " + j["outcome"].get<std::string>())
    << "\n";
  g << "set termoption noenhanced\nset grid\nset key off\nset xlabel 't (s)'\n";
  // Shaded: while an object is held (from the samples' "held").
  double held_from = -1;
  const auto& samples = j["samples"];
  for (std::size_t i = 0; i <= samples.size(); ++i) {
    const bool held = i < samples.size() && !samples[i]["held"].get<std::string>().empty();
    const double t = i < samples.size() ? samples[i]["t"].get<double>()
                     : samples.empty()  ? 0
                                        : samples.back()["t"].get<double>();
    if (held && held_from < 0) held_from = t;
    if (!held && held_from >= 0) {
      g << "set object rect from " << held_from << ", graph 0 to " << t
        << ", graph 1 fc rgb '#fff3c4' fs solid noborder behind\n";
      held_from = -1;
    }
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const double lo = joints[k]["lower"], hi = joints[k]["upper"];
    const double pad = (hi - lo) * 0.08;
    g << "set title " << quoted(joints[k]["name"].get<std::string>()) << "\n";
    g << "set yrange [" << lo - pad << ":" << hi + pad << "]\n";
    g << "plot $joints using 1:" << k + 2 << " with lines lw 2 lc rgb '#1f4fbf', " << lo
      << " with lines dt 2 lc rgb '#d7263d', " << hi << " with lines dt 2 lc rgb '#d7263d'\n";
  }
  g << "unset multiplot\nset output\n";
  g << "reset\nset terminal pngcairo size 720,400 font 'DejaVu Sans,9'\n";
  g << "set termoption noenhanced\n";
  g << "set output " << quoted(dir + "/" + stem + "-planning.png.tmp") << "\n";
  g << "set title " << quoted("planning time per motion, " + record.path) << "\n";
  g << "set style fill solid 0.8\nset boxwidth 0.6\nset grid y\nset key off\nset ylabel 'planning time (ms)'\n";
  g << "set yrange [0:*]\nset bmargin 6\nset rmargin 10\nset xtics rotate by -30\nset xrange [-0.6:"
    << (n > 0 ? n : 1) - 0.4 << "]\n";
  g << "plot $plans using 1:2:xtic(4) with boxes lc rgb '#18a558'\n";
  g << "set output\n";
  return g.str();
}

std::vector<std::string> write_plots(const RecordFile& record, const std::string& dir, const std::string& stem) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw codegen::InputError({record.path, 0}, "cannot plot: gnuplot is not installed (Debian: gnuplot-nox)");
  const std::string script_path = dir + "/." + stem + "-plots.gp";
  // The path goes to the shell in double quotes: refuse the characters that would end or expand them.
  if (script_path.find_first_of("\"$`\\") != std::string::npos)
    throw codegen::InputError({dir, 0}, "cannot plot into a directory whose name contains \", $, ` or \\");
  {
    std::ofstream out(script_path, std::ios::binary | std::ios::trunc);
    out << plot_script(record, dir, stem);
    if (!out) throw codegen::InputError({script_path, 0}, "cannot write the plot script");
  }
  const int status = std::system(("gnuplot \"" + script_path + "\"").c_str());
  std::remove(script_path.c_str());
  if (status != 0) throw codegen::InputError({record.path, 0}, "gnuplot failed to draw the plots");
  std::vector<std::string> written;
  for (const char* name : {"-joints.png", "-planning.png"}) {
    const std::string file = dir + "/" + stem + name;
    if (std::rename((file + ".tmp").c_str(), file.c_str()) != 0)
      throw codegen::InputError({file, 0}, "gnuplot did not write the plot");
    written.push_back(file);
  }
  return written;
}

}  // namespace ezs::viewer

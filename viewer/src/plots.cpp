#include "plots.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::viewer {

namespace {
// Lexical rules of gnuplot 5.4 (its manual, "quote marks" and "substitution"): a single-quoted string is
// taken literally, with '' for a quote, and is the one place where neither backquote command substitution
// nor @macro expansion happens; a line break ends the command. So every string from a record reaches the
// script as a single-quoted string with its line breaks and other control characters replaced, and no
// record string is ever written outside one (the datablocks hold numbers only).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\'') {
      out += "''";
    } else if (c < 0x20 || c == 0x7f) {
      out += ' ';
    } else {
      out += ch;
    }
  }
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

std::string plot_script(const RecordFile& record, const std::string& joints_png, const std::string& planning_png) {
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
  std::string xtics;  // the plans' labels: strings, so program text in quoted(), never datablock text
  for (const auto& p : j["trajectories"]) {
    const std::string label =
        p.contains("node") ? short_node(p["node"].get<std::string>()) : "motion " + std::to_string(n + 1);
    xtics += (xtics.empty() ? "" : ", ") + quoted(label) + " " + std::to_string(n);
    g << n++ << ' ' << p["planning_ms"].get<double>() << ' ' << p["duration"].get<double>() << "\n";
  }
  g << "EOD\n";
  const nlohmann::json& joints =
      j.contains("scene") && !j["scene"].is_null() ? j["scene"]["joints"] : nlohmann::json::array();
  g << "set terminal pngcairo size 960,640 font 'DejaVu Sans,9'\n";
  g << "set output " << quoted(joints_png) << "\n";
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
  g << "set output " << quoted(planning_png) << "\n";
  g << "set title " << quoted("planning time per motion, " + record.path) << "\n";
  g << "set style fill solid 0.8\nset boxwidth 0.6\nset grid y\nset key off\nset ylabel 'planning time (ms)'\n";
  g << "set yrange [0:*]\nset bmargin 6\nset rmargin 10\nset xtics rotate by -30\nset xrange [-0.6:"
    << (n > 0 ? n : 1) - 0.4 << "]\n";
  if (!xtics.empty()) g << "set xtics (" << xtics << ")\n";
  g << "plot $plans using 1:2 with boxes lc rgb '#18a558'\n";
  g << "set output\n";
  return g.str();
}

namespace {

/// Runs gnuplot on `script` (no shell: the arguments go to exec as they are). Returns its exit status, or
/// -1 when gnuplot cannot be started.
int run_gnuplot(const std::string& script) {
  const char* argv[] = {"gnuplot", script.c_str(), nullptr};
  pid_t pid = 0;
  // posix_spawnp takes char* const[]; gnuplot does not write to its arguments.
  if (::posix_spawnp(&pid, "gnuplot", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A private directory for gnuplot's output beside the final files: nobody else can plant a file or a
/// symlink in it, and it is removed (with whatever is left in it) at scope exit.
struct PrivateDir {
  std::string path;
  explicit PrivateDir(const std::string& parent) {
    std::string pattern = parent + "/.ezskiros-plot-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (::mkdtemp(name.data()) == nullptr)
      throw ontology::InputError({parent, 0}, std::string("cannot plot into this directory: ") + std::strerror(errno));
    path = name.data();
  }
  ~PrivateDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  PrivateDir(const PrivateDir&) = delete;
  PrivateDir& operator=(const PrivateDir&) = delete;
};

}  // namespace

std::vector<std::string> write_plots(const RecordFile& record, const std::string& dir, const std::string& stem) {
  for (const unsigned char c : dir + stem)
    if (c < 0x20 || c == 0x7f)
      throw ontology::InputError({dir, 0}, "cannot plot into a path that contains a control character");
  const PrivateDir work(dir);
  const std::string joints = work.path + "/joints.png", planning = work.path + "/planning.png";
  ontology::write_atomically(work.path + "/plots.gp", plot_script(record, joints, planning), "the plot script");
  const int status = run_gnuplot(work.path + "/plots.gp");
  if (status < 0)
    throw ontology::InputError({record.path, 0}, "cannot plot: gnuplot is not installed (Debian: gnuplot-nox)");
  if (status != 0) throw ontology::InputError({record.path, 0}, "gnuplot failed to draw the plots");
  std::vector<std::string> written;
  for (const auto& [from, name] : {std::pair{joints, "-joints.png"}, std::pair{planning, "-planning.png"}}) {
    const std::string file = dir + "/" + stem + name;
    if (std::rename(from.c_str(), file.c_str()) != 0)
      throw ontology::InputError({file, 0}, "gnuplot did not write the plot");
    written.push_back(file);
  }
  return written;
}

}  // namespace ezs::viewer

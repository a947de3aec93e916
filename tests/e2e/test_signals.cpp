// SIGINT/SIGTERM during `ezskiros run`, sent mid-motion to the real command: every running skill is
// preempted, the record is written with outcome "preempted", progress arrives line by line through a pipe,
// and the exit code is 128 + the signal. A second signal ends the process at once (128 + that signal).
#include <doctest/doctest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

struct Child {
  pid_t pid = -1;
  int out = -1;  // its stdout and stderr
};

Child spawn(const std::vector<std::string>& args) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  return {pid, fds[0]};
}

/// Reads from the child until `text` has appeared (true) or it closed its output / 60 s passed (false).
bool read_until(const Child& c, std::string& seen, const std::string& text) {
  char buf[4096];
  for (int waited_ms = 0; waited_ms < 60000 && seen.find(text) == std::string::npos;) {
    pollfd p{c.out, POLLIN, 0};
    if (::poll(&p, 1, 100) == 0) {
      waited_ms += 100;
      continue;
    }
    const ssize_t n = ::read(c.out, buf, sizeof buf);
    if (n <= 0) return false;
    seen.append(buf, static_cast<std::size_t>(n));
  }
  return seen.find(text) != std::string::npos;
}

void read_all(const Child& c, std::string& seen) {
  char buf[4096];
  for (ssize_t n; (n = ::read(c.out, buf, sizeof buf)) > 0;) seen.append(buf, static_cast<std::size_t>(n));
}

int exit_code(const Child& c) {
  int status = 0;
  ::waitpid(c.pid, &status, 0);
  ::close(c.out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

const std::string kScene = std::string(EZS_DEMO_DIR) + "/workcell.turtle";
const std::string kTask = std::string(EZS_DEMO_DIR) + "/pick_and_place.xml";

}  // namespace

TEST_CASE("a signal mid-motion preempts the run, writes the record and exits 128 + the signal") {
  for (const int sig : {SIGINT, SIGTERM}) {
    CAPTURE(sig);
    const std::string record = std::string(EZS_E2E_WORK) + "/signal-" + std::to_string(sig) + ".json";
    std::filesystem::remove(record);
    const Child c = spawn({EZS_APP, "run", "--scene", kScene, "--task", kTask, "--record", record});
    std::string seen;
    // The first motion of pick has started: the arm is moving when the signal arrives.
    REQUIRE(read_until(c, seen, "move_arm"));
    ::kill(c.pid, sig);
    read_all(c, seen);
    CAPTURE(seen);
    CHECK(exit_code(c) == 128 + sig);
    CHECK(seen.find("task 'demo' preempted by signal " + std::to_string(sig)) != std::string::npos);
    CHECK(seen.find("record written to " + record) != std::string::npos);
    std::ifstream in(record);
    const nlohmann::json j = nlohmann::json::parse(in);
    CHECK(j["outcome"] == "preempted");
    // Every node that was running got its preempt: the running skill, its parents, the task's root.
    int preempted = 0;
    for (const auto& e : j["events"])
      if (e["detail"] == "preempted: stopped from outside") ++preempted;
    CHECK(preempted >= 3);
    CHECK(j["samples"].size() > 1);
  }
}

TEST_CASE("a second signal ends the run at once, with 128 + its number") {
  const Child c = spawn({EZS_APP, "run", "--scene", kScene, "--task", kTask});
  std::string seen;
  REQUIRE(read_until(c, seen, "move_arm"));
  // Both before the executor's next tick can act on the first. Two of the same signal sent this fast are
  // one pending signal to the kernel (standard signals do not queue), so the second is another one.
  ::kill(c.pid, SIGINT);
  ::kill(c.pid, SIGTERM);
  read_all(c, seen);
  CHECK(exit_code(c) == 128 + SIGTERM);
  CHECK(seen.find("preempted by signal") == std::string::npos);  // it did not wait for the preemption
}

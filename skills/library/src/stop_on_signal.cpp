#include "ezskiros/library/stop_on_signal.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace ezs::library {

namespace {

std::atomic<runtime::Executor*> g_executor{nullptr};
volatile std::sig_atomic_t g_received = 0;
struct sigaction g_previous_int {
}, g_previous_term{};

// Async-signal-safe: an atomic load, a lock-free atomic store (request_stop), _exit.
extern "C" void on_signal(int sig) {
  if (g_received != 0) ::_exit(128 + sig);
  g_received = sig;
  if (runtime::Executor* e = g_executor.load()) e->request_stop();
}

}  // namespace

StopOnSignal::StopOnSignal(runtime::Executor& executor) {
  g_received = 0;
  g_executor.store(&executor);
  struct sigaction action {};
  action.sa_handler = on_signal;
  // Each handler runs with both signals blocked, so two signals are handled one after the other, in order.
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  ::sigaction(SIGINT, &action, &g_previous_int);
  ::sigaction(SIGTERM, &action, &g_previous_term);
}

StopOnSignal::~StopOnSignal() {
  ::sigaction(SIGINT, &g_previous_int, nullptr);
  ::sigaction(SIGTERM, &g_previous_term, nullptr);
  g_executor.store(nullptr);
}

int StopOnSignal::received() const {
  return g_received;
}

}  // namespace ezs::library

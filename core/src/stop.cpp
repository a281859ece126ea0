#include "haif/core/stop.hpp"

#include <signal.h>

#include <atomic>

namespace haif {
namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_stop_signal(int signal_number) {
  int none = 0;
  if (!requested.compare_exchange_strong(none, signal_number)) {
    // The second signal: stop now, with the signal's own default action.
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
  }
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes in flight finish; the loops check the flag
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGINT, &action, nullptr);
}

bool stop_requested() { return requested.load() != 0; }

int stop_signal() { return requested.load(); }

std::string signal_name(int signal_number) {
  switch (signal_number) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return "signal " + std::to_string(signal_number);
  }
}

void throw_if_stop_requested(const std::string& message) {
  if (stop_requested()) throw Stopped(stop_signal(), message);
}

}  // namespace haif

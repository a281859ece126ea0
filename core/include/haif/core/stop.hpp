#pragma once
// Stopping a long command cleanly on SIGTERM (what a cluster's time limit sends first) or SIGINT
// (Ctrl-C): the handler only records the signal; the command's loops ask stop_requested() at
// their safe points (between episodes, shards or training steps), leave resumable state and
// throw Stopped, which the command line prints as one line. A second signal ends the process at
// once, as if no handler were installed.
#include <string>

#include "haif/core/error.hpp"

namespace haif {

// Installs the handlers for SIGTERM and SIGINT (idempotent). Only commands that check
// stop_requested() install them: any other command keeps the default, immediate stop.
void install_stop_handlers();
bool stop_requested();
// The signal that asked to stop (SIGTERM or SIGINT), 0 when none did.
int stop_signal();
// "SIGTERM", "SIGINT".
std::string signal_name(int signal_number);

// A command stopped at a safe point on a signal; its message says what state it left and how to
// resume. The command line prints "haif: stopped by <signal>: <message>" and exits 128 + signal.
class Stopped : public Error {
 public:
  Stopped(int signal_number, const std::string& message) : Error(message), signal_(signal_number) {}
  int signal_number() const { return signal_; }

 private:
  int signal_;
};

// Throws Stopped(stop_signal(), message) when a stop was requested.
void throw_if_stop_requested(const std::string& message);

}  // namespace haif

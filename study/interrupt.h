#pragma once
/// Stopping a run from outside: SIGINT (Ctrl-C, a closed terminal's
/// SIGHUP is not taken) and SIGTERM (kill, a batch scheduler at its time
/// limit) are noted by a handler and acted on at the next accepted
/// integrator step of a launch, which then stops as a run that went wrong
/// does, keeping what it computed (study/launch.h). A second signal while
/// the first is pending ends the process at once (the default action).
#include <string>

#include "study/run_error.h"

namespace catapult {

/// Installs the handlers for SIGINT and SIGTERM (once; catapult's main).
void installInterruptHandlers();

/// The signal that arrived and is not yet acted on, or 0.
int pendingInterrupt();

/// "SIGINT", "SIGTERM" (or "signal N").
std::string signalName(int signal);

/// A run stopped by a signal: a RunError whose exit status is 128 + signal.
struct Interrupted : RunError {
    Interrupted(int signal_, const std::string& what) : RunError(what), signal(signal_) {}
    int signal;
};

/// Throws Interrupted, naming the signal and the simulated time t (s), if a
/// signal is pending.
void throwIfInterrupted(double t);

}  // namespace catapult

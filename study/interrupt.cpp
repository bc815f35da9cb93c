#include "study/interrupt.h"

#include <fmt/format.h>

#include <csignal>

namespace catapult {
namespace {

volatile std::sig_atomic_t g_pending = 0;

extern "C" void onInterrupt(int signal) {
    if (g_pending != 0) {  // a second one: the default action, at once
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    g_pending = signal;
}

}  // namespace

void installInterruptHandlers() {
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
}

int pendingInterrupt() { return g_pending; }

std::string signalName(int signal) {
    if (signal == SIGINT) return "SIGINT";
    if (signal == SIGTERM) return "SIGTERM";
    return fmt::format("signal {}", signal);
}

void throwIfInterrupted(double t) {
    const int signal = g_pending;
    if (signal == 0) return;
    throw Interrupted(signal, fmt::format("interrupted by {} at t = {:.4f} s", signalName(signal), t));
}

}  // namespace catapult

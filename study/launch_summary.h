#pragma once
/// The summary of a finished launch (summary.json's keys, interfaces.md):
/// its events, peaks, attitude, energy books and, at full fidelity, the FE
/// participants' figures and the wall time of each phase.
#include <map>
#include <optional>
#include <string>

#include "model/builder.h"
#include "study/cosim/fe_pin_link.h"
#include "study/cosim/fe_tyre_set.h"
#include "study/energy_books.h"
#include "study/launch_events.h"
#include "study/recorder.h"

namespace catapult {

using Summary = std::map<std::string, std::optional<double>>;

/// What a finished launch's summary is made from.
struct FinishedLaunch {
    const LaunchModel& model;
    const Hookup& hook;
    const EventLog& log;
    const Recorder& recorder;
    EnergyBooks books;   ///< at the end
    double balance0;     ///< the books' balance at the start, J
    const cosim::FeTyreSet* tyres = nullptr;  ///< full fidelity
    const cosim::FePinLink* pin = nullptr;    ///< full fidelity
    double simulated_time = 0;  ///< s
    int steps = 0, realizations = 0;  ///< the integrator's
};

/// Every key but the wall times.
Summary summarise(const FinishedLaunch& r);

/// The wall time of each phase of a run, s.
struct WallTimes {
    double total = 0, hookup = 0;
    double fe_calibration = 0, fe_setup = 0, fe = 0;  ///< full fidelity
    double pin_setup = 0, pin = 0;                    ///< full fidelity
};
void addWallTimes(Summary& S, const WallTimes& w, bool full);

}  // namespace catapult

#pragma once
/// Drives a Simbody integrator through a run with dense output.
///
/// SimTK::TimeStepper ends an integrator step at every report time, so a
/// 1 ms output interval caps the step at 1 ms. Here the integrator takes the
/// steps its error control allows, and each report is a cubic Hermite
/// interpolant of the step that contains it (from y and ẏ at both ends, the
/// same order as Simbody's own interpolation), written into one reusable
/// report State instead of a fresh copy of the whole State per report.
/// Triggered events are handled as TimeStepper does.
#include <functional>

#include <Simbody.h>

namespace catapult {

struct StepperHooks {
    /// At each report time k·dt (k ≥ 1), with the interpolated state.
    std::function<void(const SimTK::State&)> report;
    /// After each accepted step (and each event), with the advanced state,
    /// realized through Acceleration.
    std::function<void(const SimTK::State&)> step;
    /// Copy the discrete variables that change at every step (auto-update
    /// variables) from the advanced state to the report state.
    std::function<void(const SimTK::State& advanced, SimTK::State& report)> sync;
    /// The report state has been restarted as a copy of the advanced state
    /// (at the start, and after events and exchanges): for a recorder that
    /// keeps a report state of its own (BackgroundRows).
    std::function<void(const SimTK::State& advanced)> restart;
    /// Multirate coupling: at the start and then at every boundary the
    /// integrator ends a step exactly on the boundary and exchange() may
    /// change the advanced state's discrete variables there (the held loads
    /// of the FE tyres for the coming macro step); it returns the length of
    /// that macro step (s, > 0), which puts the next boundary. The integrator
    /// is then re-initialized from Dynamics stage. Without exchange(), the
    /// boundaries are every macro_step (s; 0: none).
    double macro_step = 0;
    std::function<double(SimTK::State& advanced)> exchange;
};

/// Run the initialized integrator to t_end (the integrator's final time is
/// set to it); reports at k·dt up to t_end.
void runWithDenseOutput(const SimTK::System& system, SimTK::Integrator& integ, double t_end,
                        double dt, const StepperHooks& hooks);

}  // namespace catapult

#pragma once
/// The launch driver: from the tensioned hook-up at t = 0 to the end of the
/// run, with error-controlled integration and events located by witness
/// functions (release, end of power stroke, launch bar separation, lift-off).
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/spec.h"
#include "study/run_error.h"

namespace catapult {

struct TimeSeries {
    std::vector<std::string> columns;           ///< names with units, e.g. "t_s"
    std::vector<std::vector<double>> rows;
    std::size_t index(const std::string& name) const;
    std::vector<double> column(const std::string& name) const;
};

struct LaunchResult {
    TimeSeries series;
    /// Summary values by key (std::nullopt: did not happen); see interfaces.md.
    std::map<std::string, std::optional<double>> summary;
    std::string fidelity;
    std::string cpu;                            ///< the processor it ran on (fe::cpuModel)
    std::string simd_target;                    ///< the FE kernels' instruction set (fe::simdTarget)
    std::vector<std::string> events;            ///< "t name" in order of occurrence
    /// "ok"; for a run that stopped early (StoppedRun) "failed" (it went
    /// wrong: a RunError) or "interrupted" (SIGINT or SIGTERM), with the
    /// message and the simulated time it stopped at, the series then holding
    /// the rows recorded up to there and the summary only what needs no
    /// finished run.
    std::string status = "ok";
    std::string message;
    std::optional<double> stopped_at_s;
};

/// A run that stopped early, with what it had computed (LaunchResult::status
/// "failed" or "interrupted"); what() is the cause's. signal: the signal that
/// interrupted it, 0 for a failure.
struct StoppedRun : RunError {
    StoppedRun(const std::string& what, LaunchResult partial_, int signal_)
        : RunError(what), partial(std::move(partial_)), signal(signal_) {}
    LaunchResult partial;
    int signal;
};

/// The sink off the bow (summary sink_off_bow_m) is the CG's fall below its
/// height at lift-off over this long after it, s.
constexpr double kSinkOffBowWindow = 3.0;

struct LaunchOptions {
    bool progress = false;                      ///< progress on stderr
    /// Full fidelity: write the FE tyre meshes as a ParaView series (.pvd of
    /// .vtu) into this folder every vtk_interval (empty: none).
    std::string vtk_dir;
    double vtk_interval = 0.01;                 ///< s
    /// Full fidelity: a pair of like FE tyres whose wheels move as mirror
    /// images through the deck's plane y = 0 (a symmetric aircraft launched
    /// on the centreline) is integrated once, the second tyre the image of
    /// the first, for as long as their wheels' motions stay images (checked at
    /// every coupling step); from the first step they do not, both are
    /// integrated. The same result to round-off at half the FE work; false
    /// integrates every tyre (for tests).
    bool mirror_tyres = true;
    /// Reduced fidelity: the time series' rows realized and recorded on a
    /// second thread beside the integrator (BackgroundRows), the same rows;
    /// false records them in line. Off by default: sweeps and optimisations
    /// keep the cores busy with cases; `catapult run` turns it on.
    bool background_rows = false;
};

/// Simulate the launch; throws RunError when the run fails and InputError
/// (model/errors.h) when the model cannot be set up.
LaunchResult runLaunch(const ModelSpec& spec, const LaunchOptions& options = {});

}  // namespace catapult

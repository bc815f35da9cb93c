#pragma once
/// `catapult optimize`: an optimisation study (study/optimization_file.h)
/// solved by Ipopt (study/fd_nlp.h) over launches of the model.
///
/// The problem, for design variables x (model attributes: orifice areas,
/// the launch bar angle, ...):
///   min  f(x) = Σ objective terms of the run at x
///   s.t. lower_j ≤ m_j(x) ≤ upper_j   for each constraint's metric m_j
///        x_L ≤ x ≤ x_U
/// one launch per evaluation, gradients by finite differences over `jobs`
/// launches at once. The integrator's accuracy is tightened to 1e-7 (unless
/// the study sets simulation@accuracy itself) so that the metrics are smooth
/// enough in x for the differences. The run at the start is made first: a metric it cannot
/// produce (an event that does not happen, a window past its end) is bad
/// input (InputError, exit 2), a start that does not run is a failed run
/// (RunError, exit 1). Later failed launches return false to Ipopt, which
/// shortens its step.
///
/// The folder (interfaces.md "An optimisation folder"): history.csv (every
/// evaluation: purpose, variables, objective, metrics, message), rewritten
/// atomically as evaluations end; launches.json (the same launches with
/// every number exact, under a fingerprint of the problem: what --resume
/// serves the solver from); result.json (Ipopt's status, the
/// variables, objective and constraints at the optimum, evaluations, wall
/// time, the optimum's summary as predicted at the study's fidelity and as
/// verified); optimum.xml (the base model with the study's overrides and
/// the optimum written in, comments kept); verify/ (a run folder of the
/// optimum at the study's verify fidelity, full by default).
#include <string>

#include "study/fd_nlp.h"
#include "study/optimization_file.h"

namespace catapult {

struct OptimizeOptions {
    std::string out;            ///< the folder
    int jobs = 1;               ///< launches at once
    std::string fidelity;       ///< overrides the study's ("" keeps it)
    std::string verify;         ///< overrides the study's verify ("" keeps it)
    bool progress = false;      ///< a line per evaluation on stderr
    /// Go on with the interrupted optimisation in `out`: the points its
    /// launches.json holds are served from it (InputError when it was made
    /// for another problem; nothing there: a fresh start).
    bool resume = false;
};

struct OptimizeResult {
    NlpResult nlp;
    bool verified = false;      ///< verify/ was written
    std::string verify_error;   ///< why the verification run failed (empty: it did not)
};

/// Interrupted by SIGINT or SIGTERM (study/interrupt.h), the launches
/// running stop at their next step and are not kept; result.json says
/// "status": "interrupted" with the way to go on, history.csv and
/// launches.json hold the launches that ended, and Interrupted is thrown.
/// With options.resume the solver retraces the interrupted solve from
/// launches.json (the same values at the same points take it along the same
/// path: launches are repeatable bit for bit) and goes on from where it
/// stopped, so a resumed optimisation ends where an uninterrupted one would.
///
/// Runs the study into options.out. Throws InputError (bad study),
/// RunError (the start does not run) and Interrupted.
OptimizeResult runOptimization(const OptimizationStudy& study, const OptimizeOptions& options);

}  // namespace catapult

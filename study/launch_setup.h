#pragma once
/// Setting a launch up, before t = 0: the model as run (the lumped release
/// element following the FE pin, the hook-up's tyres following the FE
/// tyres' static curves at full fidelity), the tensioned hook-up, and at full
/// fidelity the FE tyres placed on its wheels.
#include <memory>
#include <string>
#include <vector>

#include "model/builder.h"
#include "model/spec.h"
#include "study/cosim/fe_tyre_set.h"

namespace catapult {

struct LaunchSetup {
    ModelSpec spec;               ///< the model as run
    Hookup hook;                  ///< solved on spec
    BuildOptions build;           ///< for the launch model (FE tyres: the wheels carry the rest)
    std::unique_ptr<cosim::FeTyreSet> tyres;  ///< full fidelity: placed on hook's wheels
    std::vector<std::string> notes;           ///< for the run's events at t = 0
    double calibration_wall = 0;  ///< s: the FE tyres inflated (and pressed, without rows) and the pin pulled
    double hookup_wall = 0;       ///< s
    double recalibration_wall = 0;  ///< s: stale rows replaced, the hook-up solved and the tyres placed again
};

/// Throws RunError when the release element cannot be calibrated from the
/// FE pin, InputError when the model cannot be set up (model/errors.h).
/// mirror_tyres: see LaunchOptions.
LaunchSetup setUpLaunch(const ModelSpec& spec, bool mirror_tyres);

}  // namespace catapult

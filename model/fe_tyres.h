#pragma once
/// The finite-element tyres of the full-fidelity model, one per wheel: their
/// parameters from the model file, the wheels' motions as the FE tyres see
/// them, and the static load–deflection curve that calibrates the reduced
/// model's analytic tyre so that the two fidelities agree.
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/builder.h"
#include "model/spec.h"
#include "subsystems/fe/fe_tyre.h"

namespace catapult {

/// The FE tyre of gear `gear` as the model file describes it.
fe::FeTyreParams feTyreParams(const ModelSpec& spec, std::size_t gear);

/// Pose and velocity of wheel `wheel` of gear `gear` (the wheel frame: axle
/// along its z), needs Velocity stage.
fe::RigidMotion wheelMotion(const LaunchModel& m, const SimTK::State& s, std::size_t gear, int wheel);

/// An inflated tyre of gear `gear`, in the air above the deck, at rest.
/// Throws InputError naming the gear for a tyre that cannot be meshed.
fe::FeTyre inflatedTyre(const ModelSpec& spec, std::size_t gear);

/// The static load–deflection curve of an inflated tyre pressed onto the flat
/// deck, deflection measured from its inflated radius: rows at the given
/// fractions of the section height (R − r_rim), the origin first.
struct TyreCurve {
    double inflated_radius = 0;  ///< m
    std::vector<double> deflection, load;  ///< m, N
};
TyreCurve staticCurve(const fe::FeTyre& inflated, const std::vector<double>& fractions);

/// The fractions of the section height at which calibration presses the FE
/// tyre p: dense where the static loads are, on to 0.68, past the deepest
/// deflection a default launch reaches at its release peak (about 0.65 on
/// the nose tyres), so the reduced tyre never extrapolates in a launch; and
/// for a tyre with a bead region (p.bead_height > 0), which survives a press
/// to its rim, on through 0.76 and 0.84 to 0.90, so that the reduced tyre
/// follows it to bottoming (tests/fe/test_tyre_deep_press).
const std::vector<double>& calibrationFractions(const fe::FeTyreParams& p);

/// The same rows to a chosen depth instead, for any tyre (catapult calibrate
/// --depth): the fractions of the deeper list above below `depth`, then
/// `depth` itself. Throws std::invalid_argument unless 0 < depth < 1.
std::vector<double> calibrationFractions(double depth);

/// A key naming an FE tyre by everything that shapes its static curve (two
/// gears with equal keys have the same tyre: one calibration serves both).
std::string feTyreKey(const fe::FeTyreParams& p);

}  // namespace catapult

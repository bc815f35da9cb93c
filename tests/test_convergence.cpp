// Verification: the launch converges with the integrator's accuracy.
#include <cmath>

#include <gtest/gtest.h>

#include "model/reader.h"
#include "study/launch.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

LaunchResult launchAt(double accuracy) {
    ModelSpec spec = loadModel(kModel, {"simulation@fidelity=reduced"});
    spec.simulation.accuracy = accuracy;
    return runLaunch(spec);
}

TEST(IntegratorConvergence, TenfoldTighterAccuracyChangesEndSpeedAndPeakNoseLoadLittle) {
    const ModelSpec spec = loadModel(kModel);
    const LaunchResult a = launchAt(spec.simulation.accuracy);
    const LaunchResult b = launchAt(spec.simulation.accuracy / 10);
    const double va = *a.summary.at("end_speed_mps"), vb = *b.summary.at("end_speed_mps");
    const double na = *a.summary.at("max_nlg_force_N"), nb = *b.summary.at("max_nlg_force_N");
    EXPECT_LT(std::abs(va - vb) / vb, 1e-3) << va << " vs " << vb;  // 0.1 %: issue bound
    EXPECT_LT(std::abs(na - nb) / nb, 1e-2) << na << " vs " << nb;  // 1 %: issue bound
}

}  // namespace
}  // namespace catapult

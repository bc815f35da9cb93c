// Integration: the launch with FE tyres (full fidelity). The multirate
// coupling converges with its macro step.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "model/reader.h"
#include "study/launch.h"

namespace catapult {
namespace {

const std::string kModel = std::string(CATAPULT_SOURCE_DIR) + "/data/models/uav20t.xml";

double peak(const LaunchResult& r, const std::string& column) {
    const auto c = r.series.column(column);
    return *std::max_element(c.begin(), c.end());
}

// Through the holdback's release and the nose gear's load build-up after
// it (0.38 s, the nose tyres then deflected about 80 mm), with H and H/2.
TEST(FeCoupling, HalvingTheMacroStepChangesThePeakNoseLoadByLessThanOnePercent) {
    auto launch = [](const std::string& H) {
        const ModelSpec spec = loadModel(kModel, {"simulation@fidelity=full", "simulation@t_end=0.38",
                                                  "simulation@coupling_step=" + H});
        return runLaunch(spec);
    };
    const LaunchResult a = launch("0.1 ms"), b = launch("0.05 ms");
    ASSERT_TRUE(a.summary.at("release_time_s").has_value()) << "the release is inside the window";
    const double na = peak(a, "nlg_force_N"), nb = peak(b, "nlg_force_N");
    EXPECT_NEAR(na, nb, 0.01 * nb) << "1 %: the issue's bound";
    EXPECT_GT(nb, 2.0 * a.series.rows.front()[a.series.index("nlg_force_N")]) << "the window holds the load build-up";
    // The energy books close to a small fraction of the catapult's work so far.
    EXPECT_LT(*b.summary.at("energy_residual"), 1e-3);
}

}  // namespace
}  // namespace catapult

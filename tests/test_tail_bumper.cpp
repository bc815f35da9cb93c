// Unit: the tail bumper's contact law against its closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "subsystems/tail_bumper.h"

namespace catapult {
namespace {

constexpr double K = 5e6, C = 5e4, MU = 0.4, V0 = 0.1;

TailBumper bumper() {
    TailBumperParams p;
    p.present = true;
    p.stiffness = K;
    p.damping = C;
    p.friction = MU;
    p.friction_velocity = V0;
    return TailBumper(p);
}

TEST(TailBumper, ClearOfTheDeckCarriesNothing) {
    const TailBumperContact c = bumper().contact(0.01, -1.0, 70.0);
    EXPECT_EQ(c.normal, 0.0);
    EXPECT_EQ(c.friction, 0.0);
    EXPECT_EQ(c.stored_energy, 0.0);
    EXPECT_EQ(c.dissipation_rate, 0.0);
}

TEST(TailBumper, PressedInIsSpringDashpotWithSmoothCoulombFriction) {
    const double p = 0.01, p_dot = 0.5, v = 60.0;
    const TailBumperContact c = bumper().contact(-p, -p_dot, v);
    const double N = K * p + C * p_dot;
    EXPECT_NEAR(c.normal, N, 1e-9 * N);  // 1e-9: arithmetic only
    const double Ft = -MU * N * v / std::sqrt(v * v + V0 * V0);
    EXPECT_NEAR(c.friction, Ft, 1e-9 * std::abs(Ft));
    EXPECT_NEAR(c.stored_energy, 0.5 * K * p * p, 1e-9);
    // Dissipation: the damper's C·ṗ² and the friction's −F_t·v.
    EXPECT_NEAR(c.dissipation_rate, C * p_dot * p_dot - Ft * v, 1e-6 * (C * p_dot * p_dot - Ft * v));
}

TEST(TailBumper, LeavingFastNeverPulls) {
    // k·p + c·ṗ = 5e4 − 1e5 < 0: the deck does not hold the tail down.
    const TailBumperContact c = bumper().contact(-0.01, 2.0, 0.0);
    EXPECT_EQ(c.normal, 0.0);
    // The spring's energy still leaves at −k·p·ṗ > 0 (dissipated by the clipped damper).
    EXPECT_NEAR(c.dissipation_rate, K * 0.01 * 2.0, 1e-6);
    EXPECT_GE(c.dissipation_rate, 0.0);
}

}  // namespace
}  // namespace catapult

// Unit tests of the analytic tyre (subsystems/analytic_tyre.h) against the laws
// its header states, evaluated by hand:
//   δ = R − h, δ̇ = −ḣ, N = max(0, F_el(δ) + c·δ̇) for δ > 0, F_el = k·δ·(1 + δ/δ_s)
//   (or a load–deflection table, linear, extrapolated with the last slope);
//   σ·κ̇ = v_slip − |v_x|·κ, v_slip = v_x − ω·R_e, R_e = R − δ/3,
//   F_x = −μ·N·(2/π)·atan(π·C·κ/(2μ)); lateral alike with C_α and α;
//   spin torque −F_x·R_e − f_rr·N·R_e·ω/√(ω² + ω₀²), ω₀ = 0.1 rad/s.
#include "subsystems/analytic_tyre.h"

#include <gtest/gtest.h>

#include <cmath>

namespace catapult {
namespace {

constexpr double kPi = 3.14159265358979323846;
// AnalyticTyreParams defaults restated.
constexpr double R = 0.279, K = 2.5e6, DS = 0.05, C_DAMP = 3.0e3, FRR = 0.02, MU = 0.8;
constexpr double C_SLIP = 10.0, C_ALPHA = 8.0, SIGMA = 0.3, V_ROLL0 = 0.3;

// Closed forms of a few products and one atan: 1e-9 relative covers any
// operation order.
double tol(double expected) { return 1e-9 * std::abs(expected) + 1e-9; }

double Fel(double d) { return K * d * (1.0 + d / DS); }
double Fx(double N, double kappa) {
    return -MU * N * (2.0 / kPi) * std::atan(kPi * C_SLIP * kappa / (2.0 * MU));
}
double Fy(double N, double alpha) {
    return -MU * N * (2.0 / kPi) * std::atan(kPi * C_ALPHA * alpha / (2.0 * MU));
}

TEST(AnalyticTyre, ElasticLoadStiffensWithDeflection) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    for (double d : {0.005, 0.02, 0.06}) {
        EXPECT_NEAR(tyre.elasticLoad(d), Fel(d), tol(Fel(d))) << "δ = " << d;
    }
    // δ = 0.02 m: 2.5e6·0.02·1.4 = 70 kN.
    EXPECT_NEAR(tyre.elasticLoad(0.02), 70.0e3, tol(70.0e3));
    EXPECT_EQ(tyre.elasticLoad(0.0), 0.0);
    EXPECT_EQ(tyre.elasticLoad(-0.01), 0.0);
}

TEST(AnalyticTyre, ElasticEnergyIsClosedFormIntegral) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    for (double d : {0.005, 0.02, 0.06}) {
        // ∫₀^δ k·x·(1 + x/δ_s) dx = k·δ²/2 + k·δ³/(3·δ_s)
        const double U = K * d * d / 2.0 + K * d * d * d / (3.0 * DS);
        EXPECT_NEAR(tyre.elasticEnergy(d), U, tol(U)) << "δ = " << d;
    }
    EXPECT_EQ(tyre.elasticEnergy(0.0), 0.0);
    EXPECT_EQ(tyre.elasticEnergy(-0.01), 0.0);
}

AnalyticTyreParams tableTyre() {
    AnalyticTyreParams p;
    p.table_deflection = {0.0, 0.01, 0.03, 0.06};
    p.table_load = {0.0, 20e3, 70e3, 160e3};
    return p;
}

TEST(AnalyticTyre, LoadTableIsInterpolatedAndExtrapolatedWithLastSlope) {
    const AnalyticTyre tyre{tableTyre()};
    EXPECT_NEAR(tyre.elasticLoad(0.005), 10e3, tol(10e3));
    EXPECT_NEAR(tyre.elasticLoad(0.02), 45e3, tol(45e3));
    EXPECT_NEAR(tyre.elasticLoad(0.05), 130e3, tol(130e3));
    EXPECT_NEAR(tyre.elasticLoad(0.06), 160e3, tol(160e3));
    // Past the table: last slope 90 kN / 0.03 m = 3 MN/m.
    EXPECT_NEAR(tyre.elasticLoad(0.08), 220e3, tol(220e3));
    EXPECT_EQ(tyre.elasticLoad(-0.01), 0.0);
}

TEST(AnalyticTyre, LoadTableEnergyIsExactIntegralOfPiecewiseLinearLoad) {
    const AnalyticTyre tyre{tableTyre()};
    // Trapezoids are exact for a piecewise-linear load.
    EXPECT_NEAR(tyre.elasticEnergy(0.02), 100.0 + 325.0, tol(425.0));
    EXPECT_NEAR(tyre.elasticEnergy(0.06), 100.0 + 900.0 + 3450.0, tol(4450.0));
    EXPECT_NEAR(tyre.elasticEnergy(0.08), 4450.0 + 3800.0, tol(8250.0));
}

TEST(AnalyticTyre, AirborneTyreCarriesNothing) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    // The brief asks "zero everything"; the header pins the loads (N = 0 for
    // δ ≤ 0, and every force and moment scales with N). It does not say what the
    // slip-state rates do off the deck, so only finiteness is required of them.
    for (double h : {R, R + 0.01, R + 1.0}) {
        const TyreContact c = tyre.contact(h, -3.0, 70.0, 2.0, 150.0, 0.05, 0.02);
        EXPECT_EQ(c.normal, 0.0) << "h = " << h;
        EXPECT_EQ(c.normal_elastic, 0.0) << "h = " << h;
        EXPECT_EQ(c.fx, 0.0) << "h = " << h;
        EXPECT_EQ(c.fy, 0.0) << "h = " << h;
        EXPECT_EQ(c.spin_torque, 0.0) << "h = " << h;
        EXPECT_TRUE(std::isfinite(c.kappa_dot)) << "h = " << h;
        EXPECT_TRUE(std::isfinite(c.alpha_dot)) << "h = " << h;
    }
}

TEST(AnalyticTyre, DampingAddsToNormalLoadButNeverPulls) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    const double d = 0.02, h = R - d;
    // Compressing at 0.5 m/s (ḣ = −0.5): N = F_el + c·0.5 = 70 kN + 1.5 kN.
    const TyreContact a = tyre.contact(h, -0.5, 0.0, 0.0, 0.0, 0.0, 0.0);
    EXPECT_NEAR(a.deflection, d, 1e-12);
    EXPECT_NEAR(a.normal_elastic, Fel(d), tol(Fel(d)));
    EXPECT_NEAR(a.normal, Fel(d) + C_DAMP * 0.5, tol(Fel(d)));
    // Extending at 10 m/s: F_el + c·δ̇ = 70 kN − 30 kN, still pushing.
    const TyreContact b = tyre.contact(h, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    EXPECT_NEAR(b.normal, Fel(d) - C_DAMP * 10.0, tol(Fel(d)));
    // Extending at 50 m/s: 70 kN − 150 kN < 0 would pull the tyre to the deck: N = 0.
    const TyreContact c = tyre.contact(h, 50.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    EXPECT_EQ(c.normal, 0.0);
    EXPECT_NEAR(c.normal_elastic, Fel(d), tol(Fel(d)));
}

TEST(AnalyticTyre, LongitudinalForceHasSlopeMinusCNAtSmallSlip) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    const double d = 0.02, h = R - d, N = Fel(d);
    const double kappa = 1e-6;
    const TyreContact c = tyre.contact(h, 0.0, 0.0, 0.0, 0.0, kappa, 0.0);
    // Slope −C·N; atan(x) = x − x³/3: at π·C·κ/(2μ) ≈ 2e-5 the cubic is 1e-10 relative.
    EXPECT_NEAR(c.fx / kappa, -C_SLIP * N, 1e-9 * C_SLIP * N);
    for (double k : {-0.05, 0.01, 0.1, 1.0}) {
        const TyreContact ck = tyre.contact(h, 0.0, 0.0, 0.0, 0.0, k, 0.0);
        EXPECT_NEAR(ck.fx, Fx(N, k), tol(Fx(N, k))) << "κ = " << k;
    }
}

TEST(AnalyticTyre, LongitudinalForceSaturatesAtCoulombLimit) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    const double d = 0.02, h = R - d, N = Fel(d);
    for (double k : {100.0, -100.0}) {
        const TyreContact c = tyre.contact(h, 0.0, 0.0, 0.0, 0.0, k, 0.0);
        EXPECT_LE(std::abs(c.fx), MU * N) << "κ = " << k;
        // (2/π)·atan(π·10·100/1.6) = 1 − 3.2e-4: within 1e-3 of μ·N.
        EXPECT_NEAR(std::abs(c.fx), MU * N, 1e-3 * MU * N) << "κ = " << k;
        EXPECT_LT(c.fx * k, 0.0) << "κ = " << k;  // opposes the slip
    }
}

TEST(AnalyticTyre, SlipRelaxationRateFollowsFirstOrderBrush) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    const double d = 0.02, h = R - d;
    const double Re = R - d / 3.0;  // 0.272333 m
    for (double vx : {20.0, -5.0}) {
        const double omega = 70.0, kappa = 0.01;
        const TyreContact c = tyre.contact(h, 0.0, vx, 0.0, omega, kappa, 0.0);
        EXPECT_NEAR(c.rolling_radius, Re, 1e-12);
        const double vslip = vx - omega * Re;
        const double kdot = (vslip - std::abs(vx) * kappa) / SIGMA;
        EXPECT_NEAR(c.kappa_dot, kdot, tol(kdot)) << "v_x = " << vx;
    }
    // Free rolling with no slip state: v_x = ω·R_e gives κ̇ = 0.
    const TyreContact r = tyre.contact(h, 0.0, 30.0, 0.0, 30.0 / Re, 0.0, 0.0);
    EXPECT_NEAR(r.kappa_dot, 0.0, 1e-9);
}

TEST(AnalyticTyre, SpinTorqueIsFrictionMomentPlusRollingResistance) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    const double d = 0.02, h = R - d, N = Fel(d), Re = R - d / 3.0;
    for (double omega : {70.0, 0.05, -20.0}) {
        const double kappa = 0.01;
        const TyreContact c = tyre.contact(h, 0.0, 20.0, 0.0, omega, kappa, 0.0);
        const double fx = Fx(N, kappa);
        const double w0 = V_ROLL0 / Re;  // the regularisation's rolling speed, 0.3 m/s
        const double Mroll = -FRR * N * Re * omega / std::sqrt(omega * omega + w0 * w0);
        const double T = -fx * Re + Mroll;
        EXPECT_NEAR(c.fx, fx, tol(fx)) << "ω = " << omega;
        EXPECT_NEAR(c.spin_torque, T, tol(std::abs(fx * Re) + std::abs(Mroll))) << "ω = " << omega;
    }
    // Rolling resistance alone (no slip): it opposes the spin.
    const TyreContact f = tyre.contact(h, 0.0, 20.0, 0.0, 20.0 / Re, 0.0, 0.0);
    EXPECT_LT(f.spin_torque, 0.0);
    const double w = 20.0 / Re;
    const double Mr = -FRR * N * Re * w / std::sqrt(w * w + (V_ROLL0 / Re) * (V_ROLL0 / Re));
    EXPECT_NEAR(f.spin_torque, Mr, tol(Mr));
}

TEST(AnalyticTyre, LateralForceAndRelaxationAreTheAnalogue) {
    const AnalyticTyre tyre{AnalyticTyreParams{}};
    const double d = 0.02, h = R - d, N = Fel(d);
    // Small α: slope −C_α·N (cubic term of atan ≈ 1e-10 relative at α = 1e-6).
    const TyreContact s = tyre.contact(h, 0.0, 20.0, 0.0, 20.0 / (R - d / 3.0), 0.0, 1e-6);
    EXPECT_NEAR(s.fy / 1e-6, -C_ALPHA * N, 1e-9 * C_ALPHA * N);
    for (double a : {-0.02, 0.05, 0.3}) {
        const double vy = 1.5, vx = 20.0;
        const TyreContact c = tyre.contact(h, 0.0, vx, vy, 0.0, 0.0, a);
        EXPECT_NEAR(c.fy, Fy(N, a), tol(Fy(N, a))) << "α = " << a;
        const double adot = (vy - std::abs(vx) * a) / SIGMA;
        EXPECT_NEAR(c.alpha_dot, adot, tol(adot)) << "α = " << a;
    }
    // Saturation at μ·N.
    const TyreContact big = tyre.contact(h, 0.0, 20.0, 0.0, 0.0, 0.0, 100.0);
    EXPECT_LE(std::abs(big.fy), MU * N);
    EXPECT_NEAR(std::abs(big.fy), MU * N, 1e-3 * MU * N);  // 1 − 4e-4 at π·8·100/1.6
}

}  // namespace
}  // namespace catapult

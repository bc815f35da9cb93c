// Unit tests of the aerodynamic loads and engine thrust (subsystems/aerodynamics.h)
// against Eq. 18 as the header states it, evaluated by hand:
//   V = |(u, v, w)|, α = atan2(−w, u), q = ½ρV²,
//   L = q·S·(C_L(α) + C_Lδe·δe), D = q·S·C_D(α),
//   M = q·S·c·(C_m(α) + C_mq·q_B·c/(2V) + C_mδe·δe),
//   X = −D·cosα + L·sinα, Z = L·cosα + D·sinα;
//   F_T = T₀·(1 − lapse·V) along α_T through (x_T, z_T), M_T = x_T·F_z − z_T·F_x.
#include "subsystems/aerodynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace catapult {
namespace {

// Loads are products of a few doubles and one linear interpolation: 1e-9
// relative allows any operation order.
double tol(double expected) { return 1e-9 * std::abs(expected) + 1e-9; }

// A small hand table: α = −0.1, 0, 0.1, 0.2 rad.
AeroParams handParams() {
    AeroParams p;
    p.table.alpha = {-0.1, 0.0, 0.1, 0.2};
    p.table.CL = {-0.27, 0.05, 0.37, 0.60};
    p.table.CD = {0.040, 0.035, 0.045, 0.075};
    p.table.Cm = {0.02, 0.0, -0.02, -0.05};
    p.elevator = -0.1;  // trailing edge up
    return p;
}

TEST(Aerodynamics, CoefficientsInterpolateLinearlyInsideTheTable) {
    const Aerodynamics aero(handParams());
    // α = 0.05, halfway between 0 and 0.1.
    EXPECT_NEAR(aero.CL(0.05), 0.21, 1e-12);   // (0.05 + 0.37)/2
    EXPECT_NEAR(aero.CD(0.05), 0.040, 1e-12);  // (0.035 + 0.045)/2
    EXPECT_NEAR(aero.Cm(0.05), -0.01, 1e-12);
    // α = 0.175, three quarters of the way from 0.1 to 0.2.
    EXPECT_NEAR(aero.CL(0.175), 0.37 + 0.75 * (0.60 - 0.37), 1e-12);
    EXPECT_NEAR(aero.CD(0.175), 0.045 + 0.75 * (0.075 - 0.045), 1e-12);
    EXPECT_NEAR(aero.Cm(0.175), -0.02 + 0.75 * (-0.05 + 0.02), 1e-12);
    // At a node: the tabulated value.
    EXPECT_NEAR(aero.CL(0.1), 0.37, 1e-12);
    EXPECT_NEAR(aero.CL(-0.1), -0.27, 1e-12);
}

TEST(Aerodynamics, CoefficientsAreHeldConstantOutsideTheTable) {
    const Aerodynamics aero(handParams());
    for (double a : {-0.5, -0.1000001, -3.0}) {
        EXPECT_NEAR(aero.CL(a), -0.27, 1e-6) << "α = " << a;  // 1e-7 rad past the end at most
        EXPECT_NEAR(aero.CD(a), 0.040, 1e-6) << "α = " << a;
        EXPECT_NEAR(aero.Cm(a), 0.02, 1e-6) << "α = " << a;
    }
    for (double a : {0.5, 1.5, 3.0}) {
        EXPECT_EQ(aero.CL(a), 0.60) << "α = " << a;
        EXPECT_EQ(aero.CD(a), 0.075) << "α = " << a;
        EXPECT_EQ(aero.Cm(a), -0.05) << "α = " << a;
    }
}

TEST(Aerodynamics, InterpolateHelperIsLinearAndClamped) {
    const std::vector<double> x = {0.0, 1.0, 3.0};
    const std::vector<double> y = {2.0, 4.0, 0.0};
    EXPECT_NEAR(interpolate(x, y, 0.5), 3.0, 1e-12);
    EXPECT_NEAR(interpolate(x, y, 2.0), 2.0, 1e-12);
    EXPECT_EQ(interpolate(x, y, -1.0), 2.0);
    EXPECT_EQ(interpolate(x, y, 10.0), 0.0);
}

// Eq. 18 by hand.
struct HandLoads {
    double V, alpha, q, L, D, M, X, Z;
};
HandLoads handLoads(const AeroParams& p, double CL, double CD, double Cm, double u, double v,
                    double w, double qB) {
    HandLoads h{};
    h.V = std::sqrt(u * u + v * v + w * w);
    h.alpha = std::atan2(-w, u);
    h.q = 0.5 * p.air_density * h.V * h.V;
    h.L = h.q * p.area * (CL + p.CLde * p.elevator);
    h.D = h.q * p.area * CD;
    h.M = h.q * p.area * p.chord * (Cm + p.Cmq * qB * p.chord / (2.0 * h.V) + p.Cmde * p.elevator);
    h.X = -h.D * std::cos(h.alpha) + h.L * std::sin(h.alpha);
    h.Z = h.L * std::cos(h.alpha) + h.D * std::sin(h.alpha);
    return h;
}

TEST(Aerodynamics, LoadsMatchEq18AtModerateAngleOfAttack) {
    const AeroParams p = handParams();
    const Aerodynamics aero(p);
    // α = 0.05 rad: w = −u·tan(0.05); coefficients from the table by hand.
    const double u = 70.0, w = -70.0 * std::tan(0.05), qB = 0.1;
    const HandLoads h = handLoads(p, 0.21, 0.040, -0.01, u, 0.0, w, qB);
    const AeroLoads a = aero.loads(u, 0.0, w, qB);
    EXPECT_NEAR(a.alpha, 0.05, 1e-12);
    EXPECT_NEAR(a.airspeed, h.V, tol(h.V));
    EXPECT_NEAR(a.dynamic_pressure, h.q, tol(h.q));
    EXPECT_NEAR(a.lift, h.L, tol(h.L));
    EXPECT_NEAR(a.drag, h.D, tol(h.D));
    EXPECT_NEAR(a.X, h.X, tol(h.L));  // X is a difference of terms of size L·sinα, D
    EXPECT_NEAR(a.Z, h.Z, tol(h.Z));
    EXPECT_NEAR(a.M, h.M, tol(h.M));
    EXPECT_NEAR(a.Y, 0.0, 1e-9);
    EXPECT_NEAR(a.L, 0.0, 1e-9);
    EXPECT_NEAR(a.N, 0.0, 1e-9);
    // Spot value: q = ½·1.225·(70/cos0.05)² ≈ 3008.8 Pa; L = q·90·(0.21 − 0.05) ≈ 43.33 kN.
    EXPECT_NEAR(a.lift, 43.33e3, 20.0);  // 4-digit hand arithmetic
}

TEST(Aerodynamics, LoadsMatchEq18AtHighAngleOfAttackWithSideslip) {
    const AeroParams p = handParams();
    const Aerodynamics aero(p);
    // α = 0.175 rad, and a side velocity so that V = |(u, v, w)| includes v.
    const double u = 60.0, v = 5.0, w = -60.0 * std::tan(0.175), qB = -0.2;
    const double CL = 0.37 + 0.75 * 0.23, CD = 0.045 + 0.75 * 0.030, Cm = -0.02 - 0.75 * 0.03;
    const HandLoads h = handLoads(p, CL, CD, Cm, u, v, w, qB);
    const AeroLoads a = aero.loads(u, v, w, qB);
    EXPECT_NEAR(a.alpha, 0.175, 1e-12);
    EXPECT_NEAR(a.airspeed, h.V, tol(h.V));
    EXPECT_NEAR(a.dynamic_pressure, h.q, tol(h.q));
    EXPECT_NEAR(a.lift, h.L, tol(h.L));
    EXPECT_NEAR(a.drag, h.D, tol(h.D));
    EXPECT_NEAR(a.X, h.X, tol(h.L));
    EXPECT_NEAR(a.Z, h.Z, tol(h.Z));
    EXPECT_NEAR(a.M, h.M, tol(h.M));
    // Lift tilts forward in body axes at positive α: X > −D.
    EXPECT_GT(a.X, -a.drag);
}

TEST(Aerodynamics, PitchDampingOpposesPitchRate) {
    const AeroParams p = handParams();
    const Aerodynamics aero(p);
    const double u = 70.0, w = -70.0 * std::tan(0.05);
    const AeroLoads a0 = aero.loads(u, 0.0, w, 0.0);
    const AeroLoads a1 = aero.loads(u, 0.0, w, 0.3);
    // ΔM = q·S·c·C_mq·q_B·c/(2V), negative for a nose-up rate (C_mq < 0).
    const double V = std::hypot(u, w);
    const double dM = 0.5 * 1.225 * V * V * 90.0 * 5.3 * (-2.0) * 0.3 * 5.3 / (2.0 * V);
    EXPECT_NEAR(a1.M - a0.M, dM, 1e-8 * std::abs(a0.M) + tol(dM));
    EXPECT_LT(a1.M, a0.M);
}

TEST(Aerodynamics, ZeroAirspeedGivesZeroLoads) {
    const Aerodynamics aero(handParams());
    const AeroLoads a = aero.loads(0.0, 0.0, 0.0, 0.5);
    for (double x : {a.X, a.Y, a.Z, a.L, a.M, a.N, a.lift, a.drag, a.dynamic_pressure, a.airspeed}) {
        EXPECT_TRUE(std::isfinite(x));
        EXPECT_EQ(x, 0.0);
    }
    EXPECT_TRUE(std::isfinite(a.alpha));
}

TEST(Aerodynamics, EngineThrustWithLapseTiltAndMoment) {
    EngineParams p;
    p.static_thrust = 71.2e3;
    p.lapse = 1.0e-3;
    p.thrust_angle = 0.05;
    p.x = -5.0;
    p.z = 0.5;
    const double V = 60.0;
    const double F = 71.2e3 * (1.0 - 1.0e-3 * V);  // 66.928 kN
    const double Fx = F * std::cos(0.05), Fz = F * std::sin(0.05);
    const double M = -5.0 * Fz - 0.5 * Fx;  // x_T·F_z − z_T·F_x: both nose down here
    const ThrustLoads t = engineThrust(p, V);
    EXPECT_NEAR(t.thrust, F, tol(F));
    EXPECT_NEAR(t.Fx, Fx, tol(Fx));
    EXPECT_NEAR(t.Fz, Fz, tol(F));
    EXPECT_NEAR(t.M, M, tol(M));
    EXPECT_LT(t.M, 0.0);
    // Static: the full T₀ along the body axis for the default engine (α_T = 0, z_T = 0).
    const ThrustLoads s = engineThrust(EngineParams{}, 0.0);
    EXPECT_NEAR(s.thrust, 71.2e3, tol(71.2e3));
    EXPECT_NEAR(s.Fx, 71.2e3, tol(71.2e3));
    EXPECT_NEAR(s.Fz, 0.0, 1e-9);
    EXPECT_NEAR(s.M, 0.0, 1e-9);
}

}  // namespace
}  // namespace catapult

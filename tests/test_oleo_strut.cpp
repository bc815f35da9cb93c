// Unit tests of the oleo-pneumatic strut (subsystems/oleo_strut.h) against the
// closed forms stated in its header: Eq. 20 read as a two-stage strut with a
// common-pressure second stage, Eq. 21 orifice damping, regularised bearing
// friction and one-sided end stops. Expectations are evaluated by hand here
// from the header's equations, never by calling the implementation (except
// where a test checks one method of the class against another, as stated).
#include "subsystems/oleo_strut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace catapult {
namespace {

// Closed forms are the same few pow() and products as the implementation; a
// relative 1e-9 leaves room for a different but equivalent operation order
// (≈ 1e-15 per operation) while catching any wrong constant or exponent.
constexpr double kRel = 1e-9;

double tol(double expected) { return kRel * std::abs(expected) + 1e-9; }

// The default nose strut of the brief: OleoStrutParams defaults with the
// second stage of parameters.md (12 MPa, 2.0 L, γ = 1.1).
OleoStrutParams noseStrut() {
    OleoStrutParams p;
    p.p0_high = 12.0e6;
    p.V0_high = 2.0e-3;
    p.gamma = 1.1;
    return p;
}

// Single-stage main strut of parameters.md.
OleoStrutParams mainStrut() {
    OleoStrutParams p;
    p.piston_area = 0.0143;
    p.stroke = 0.40;
    p.p0 = 1.46e6;
    p.V0 = 6.25e-3;
    p.p0_high = 0.0;
    p.V0_high = 0.0;
    p.gamma = 1.1;
    return p;
}

// Eq. 20 by hand, as the header reads it.
struct HandAirSpring {
    double A, p0, V0, p0h, V0h, g, patm;
    explicit HandAirSpring(const OleoStrutParams& p)
        : A(p.piston_area), p0(p.p0), V0(p.V0), p0h(p.p0_high), V0h(p.V0_high),
          g(p.gamma), patm(p.p_atm) {}
    double sh0() const { return V0 * (1.0 - std::pow(p0 / p0h, 1.0 / g)) / A; }
    double pressure(double s) const {
        if (V0h <= 0.0 || s <= sh0()) return p0 * std::pow(V0 / (V0 - A * s), g);
        const double Vs = (V0 - A * sh0()) + V0h;
        return p0h * std::pow(Vs / (Vs - A * (s - sh0())), g);
    }
    double force(double s) const { return A * (pressure(s) - patm); }
};

TEST(OleoStrut, SecondStageStrokeIsWhereLowChamberReachesHighPrecharge) {
    const OleoStrutParams p = noseStrut();
    const OleoStrut strut(p);
    // S_H0 = V0·(1 − (p0/p0_high)^(1/γ))/A = 3e-3·(1 − 0.075^(1/1.1))/0.0113
    const double expected = 3.0e-3 * (1.0 - std::pow(0.9e6 / 12.0e6, 1.0 / 1.1)) / 0.0113;
    EXPECT_NEAR(strut.secondStageStroke(), expected, tol(expected));
    // Sanity of the hand value itself: about 0.240 m, inside the 0.45 m stroke.
    EXPECT_NEAR(expected, 0.2403, 5e-4);  // 4-digit hand arithmetic
}

TEST(OleoStrut, SingleStageStrutHasNoSecondStage) {
    const OleoStrut strut(mainStrut());
    EXPECT_TRUE(std::isinf(strut.secondStageStroke()));
    EXPECT_GT(strut.secondStageStroke(), 0.0);
}

TEST(OleoStrut, AirSpringFirstStageMatchesPolytropicLowChamber) {
    const OleoStrutParams p = noseStrut();
    const OleoStrut strut(p);
    const double A = 0.0113, p0 = 0.9e6, V0 = 3.0e-3, g = 1.1, patm = 101325.0;
    for (double s : {0.05, 0.15, 0.23}) {
        // p = p0·(V0/(V0 − A·s))^γ ; F_a = A·(p − p_atm)
        const double pr = p0 * std::pow(V0 / (V0 - A * s), g);
        const double F = A * (pr - patm);
        EXPECT_NEAR(strut.gasPressure(s), pr, tol(pr)) << "s = " << s;
        EXPECT_NEAR(strut.airForce(s), F, tol(F)) << "s = " << s;
    }
}

TEST(OleoStrut, AirSpringSecondStageMatchesCommonPressureLaw) {
    const OleoStrutParams p = noseStrut();
    const OleoStrut strut(p);
    const double A = 0.0113, p0 = 0.9e6, V0 = 3.0e-3, p0h = 12.0e6, V0h = 2.0e-3, g = 1.1,
                 patm = 101325.0;
    const double sh0 = V0 * (1.0 - std::pow(p0 / p0h, 1.0 / g)) / A;
    const double Vs = (V0 - A * sh0) + V0h;  // V_L(S_H0) + V0_high
    // The common-pressure chamber closes at s = S_H0 + V_s/A ≈ 0.4425 m; stay below it.
    for (double s : {0.26, 0.33, 0.40}) {
        ASSERT_GT(s, sh0);
        const double pr = p0h * std::pow(Vs / (Vs - A * (s - sh0)), g);
        const double F = A * (pr - patm);
        EXPECT_NEAR(strut.gasPressure(s), pr, tol(pr)) << "s = " << s;
        EXPECT_NEAR(strut.airForce(s), F, tol(F)) << "s = " << s;
    }
}

TEST(OleoStrut, AirSpringSingleStageMainStrutMatchesPolytropicLaw) {
    const OleoStrut strut(mainStrut());
    const double A = 0.0143, p0 = 1.46e6, V0 = 6.25e-3, g = 1.1, patm = 101325.0;
    for (double s : {0.10, 0.25, 0.38}) {
        const double pr = p0 * std::pow(V0 / (V0 - A * s), g);
        const double F = A * (pr - patm);
        EXPECT_NEAR(strut.gasPressure(s), pr, tol(pr)) << "s = " << s;
        EXPECT_NEAR(strut.airForce(s), F, tol(F)) << "s = " << s;
    }
}

TEST(OleoStrut, AirSpringFullyExtendedCarriesPrechargeLessAtmosphere) {
    const OleoStrut nose(noseStrut());
    const double F0 = 0.0113 * (0.9e6 - 101325.0);
    EXPECT_NEAR(nose.airForce(0.0), F0, tol(F0));
    const OleoStrut main(mainStrut());
    const double F0m = 0.0143 * (1.46e6 - 101325.0);
    EXPECT_NEAR(main.airForce(0.0), F0m, tol(F0m));
}

TEST(OleoStrut, AirSpringIsContinuousAtSecondStageStroke) {
    const OleoStrut strut(noseStrut());
    const double sh0 = strut.secondStageStroke();
    // At S_H0 the pressure equals the high precharge by construction.
    const double Fh0 = 0.0113 * (12.0e6 - 101325.0);
    EXPECT_NEAR(strut.airForce(sh0), Fh0, tol(Fh0));
    // Either side, 1 µm away: the force changes by at most slope·1 µm. The
    // first-stage slope there is γ·A²·p/V_L ≈ 1.1·0.0113²·12e6/2.85e-4 ≈ 5.9e6 N/m,
    // so 1 µm moves F by ≈ 6 N; a jump (the printed Eq. 20) would be ≥ 1e4 N.
    const double below = strut.airForce(sh0 - 1e-6);
    const double above = strut.airForce(sh0 + 1e-6);
    EXPECT_NEAR(below, Fh0, 10.0);  // ≤ slope·1 µm ≈ 6 N, see above
    EXPECT_NEAR(above, Fh0, 10.0);  // second-stage slope is smaller (larger volume)
    EXPECT_LT(below, above);        // still stiffening through S_H0
}

TEST(OleoStrut, NoseStrutAirSpringStaysFiniteOverTheWholeStroke) {
    // The end stops take over only past the usable stroke, so the gas law must
    // stay finite (and stiffening) on all of [0, stroke]. For the default nose
    // strut the common-pressure chamber closes where A·(s − S_H0) = V_s:
    //   S_H0 ≈ 0.2403 m, V_s = 3e-3·0.075^(1/1.1) + 2e-3 ≈ 2.2847e-3 m³,
    //   s_lock = S_H0 + V_s/A ≈ 0.4425 m < stroke 0.45 m
    // (5.0 L of gas against A·stroke = 5.085 L swept). Past s_lock the power law
    // has a negative base. This checks the strut at 1 mm spacing to the end.
    // The default model's nose strut has V0_high = 2.2 L for this reason
    // (data/models/uav20t.xml); the reference sheet's 2.0 L would lock.
    OleoStrutParams p = noseStrut();
    p.V0_high = 2.2e-3;
    const OleoStrut strut(p);
    const HandAirSpring hand(p);
    const double Vs = (p.V0 - p.piston_area * hand.sh0()) + p.V0_high;
    const double s_lock = hand.sh0() + Vs / p.piston_area;
    EXPECT_GT(s_lock, p.stroke) << "gas volume reaches zero inside the stroke";
    double prev = -std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 450; ++i) {
        const double s = 1e-3 * i;
        const double F = strut.airForce(s);
        ASSERT_TRUE(std::isfinite(F)) << "air force not finite at s = " << s << " m: " << F;
        ASSERT_GT(F, prev) << "air spring not stiffening at s = " << s;
        prev = F;
    }
}

// Composite Simpson on [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
    return sum * h / 3.0;
}

TEST(OleoStrut, AirEnergyEqualsIntegralOfAirForce) {
    // Checks airEnergy against a fine Simpson integral of the implementation's
    // own airForce (the brief allows this one to use the implementation).
    for (const OleoStrutParams& p : {noseStrut(), mainStrut()}) {
        const OleoStrut strut(p);
        const double sh0 = strut.secondStageStroke();
        auto F = [&](double s) { return strut.airForce(s); };
        for (double s : {0.05, 0.20, 0.30, 0.38}) {
            // Split at S_H0, where dF/ds jumps, so Simpson stays fourth order.
            double E = 0.0;
            if (s <= sh0) {
                E = simpson(F, 0.0, s, 4000);
            } else {
                E = simpson(F, 0.0, sh0, 4000) + simpson(F, sh0, s, 4000);
            }
            // Simpson error ≈ h⁴·L·max|F''''|/180 with h ≈ 1e-4 m: below 1e-8 relative.
            EXPECT_NEAR(strut.airEnergy(s), E, 1e-8 * std::abs(E)) << "s = " << s;
        }
        EXPECT_NEAR(strut.airEnergy(0.0), 0.0, 1e-9);  // energy relative to full extension
    }
}

TEST(OleoStrut, AirEnergyMatchesPolytropicClosedFormSingleStage) {
    // ∫₀ˢ A·(p0·(V0/(V0 − A·u))^γ − p_atm) du
    //   = p0·V0^γ·((V0 − A·s)^(1−γ) − V0^(1−γ))/(γ − 1) − A·p_atm·s
    const OleoStrut strut(mainStrut());
    const double A = 0.0143, p0 = 1.46e6, V0 = 6.25e-3, g = 1.1, patm = 101325.0;
    for (double s : {0.10, 0.25, 0.38}) {
        const double E = p0 * std::pow(V0, g) *
                             (std::pow(V0 - A * s, 1.0 - g) - std::pow(V0, 1.0 - g)) / (g - 1.0) -
                         A * patm * s;
        // Closed form involves a difference of close powers: ≈ 1e-13 relative cancellation.
        EXPECT_NEAR(strut.airEnergy(s), E, 1e-8 * std::abs(E)) << "s = " << s;
    }
}

// Eq. 21 coefficient ρ·A³/(2·C²·A_orifice²).
double coeff(double rho, double Ah, double Cd, double Ad) {
    return rho * Ah * Ah * Ah / (2.0 * Cd * Cd * Ad * Ad);
}

TEST(OleoStrut, OrificeDampingDefaultHasNoReturnTermWhenReturnAreaIsZero) {
    // Defaults: A_hl = 0, so the return term is absent in both directions.
    const OleoStrutParams p;
    const OleoStrut strut(p);
    const double k = coeff(850.0, 0.0113, 0.8, 3.0e-4);  // ≈ 1.06e4 N·s²/m²
    for (double sd : {0.3, 1.0, 2.5}) {
        EXPECT_NEAR(strut.dampingForce(sd), k * sd * sd, tol(k * sd * sd)) << "s_dot = " << sd;
        EXPECT_NEAR(strut.dampingForce(-sd), -k * sd * sd, tol(k * sd * sd)) << "s_dot = " << -sd;
    }
    EXPECT_EQ(strut.dampingForce(0.0), 0.0);
}

TEST(OleoStrut, OrificeDampingUsesCompressionAndExtensionCoefficients) {
    // The model file's nose strut: return holes A_hl = 0.004 m², A_dl⁺ = 0 (check
    // valve wide open in compression), A_dl⁻ = 1.2e-4 m². Distinct C_d⁺/C_d⁻ to
    // see that each direction picks its own coefficient.
    OleoStrutParams p;
    p.Cd_compression = 0.8;
    p.Cd_extension = 0.6;
    p.return_hydraulic_area = 0.004;
    p.return_area_compression = 0.0;
    p.return_area_extension = 1.2e-4;
    p.Cd_return_compression = 0.7;
    p.Cd_return_extension = 0.65;
    const OleoStrut strut(p);

    const double kc = coeff(850.0, 0.0113, 0.8, 3.0e-4);  // main orifice only
    const double ke = coeff(850.0, 0.0113, 0.6, 3.0e-4) + coeff(850.0, 0.004, 0.65, 1.2e-4);
    for (double sd : {0.2, 1.5}) {
        const double Fc = kc * sd * sd;   // compression: pushes out (+)
        const double Fe = -ke * sd * sd;  // extension: opposes, (−)
        EXPECT_NEAR(strut.dampingForce(sd), Fc, tol(Fc)) << "compression s_dot = " << sd;
        EXPECT_NEAR(strut.dampingForce(-sd), Fe, tol(Fe)) << "extension s_dot = " << -sd;
        // And through forces(): the damping component is the same law.
        const OleoStrutForces f = strut.forces(0.1, -sd, 0.0);
        EXPECT_NEAR(f.damping, Fe, tol(Fe));
    }
}

TEST(OleoStrut, OrificeDampingIncludesCompressionReturnHolesWhenOpen) {
    OleoStrutParams p;
    p.return_hydraulic_area = 0.004;
    p.return_area_compression = 2.0e-4;
    p.return_area_extension = 0.0;  // now the extension return term is absent
    p.Cd_return_compression = 0.7;
    p.Cd_return_extension = 0.7;
    const OleoStrut strut(p);
    const double kc = coeff(850.0, 0.0113, 0.8, 3.0e-4) + coeff(850.0, 0.004, 0.7, 2.0e-4);
    const double ke = coeff(850.0, 0.0113, 0.8, 3.0e-4);
    const double sd = 0.8;
    EXPECT_NEAR(strut.dampingForce(sd), kc * sd * sd, tol(kc * sd * sd));
    EXPECT_NEAR(strut.dampingForce(-sd), -ke * sd * sd, tol(ke * sd * sd));
}

TEST(OleoStrut, BearingFrictionOpposesStrokeRateWithRegularisedMagnitude) {
    const OleoStrutParams p;  // μ = 0.1, v_f = 0.01 m/s
    const OleoStrut strut(p);
    const double side = 5.0e4;
    for (double sd : {-1.0, -0.005, 0.005, 0.01, 1.0}) {
        // F_f = μ·|side|·ṡ/√(ṡ² + v_f²)
        const double Ff = 0.1 * side * sd / std::sqrt(sd * sd + 0.01 * 0.01);
        const OleoStrutForces f = strut.forces(0.1, sd, side);
        EXPECT_NEAR(f.friction, Ff, tol(Ff)) << "s_dot = " << sd;
        EXPECT_GT(f.friction * sd, 0.0) << "friction must resist the stroke rate";
        // The side load enters by magnitude only.
        const OleoStrutForces g = strut.forces(0.1, sd, -side);
        EXPECT_NEAR(g.friction, Ff, tol(Ff)) << "negative side load, s_dot = " << sd;
    }
    EXPECT_EQ(strut.forces(0.1, 0.0, side).friction, 0.0);  // no rate, no friction
    EXPECT_EQ(strut.forces(0.1, 0.5, 0.0).friction, 0.0);   // no side load, no friction
}

TEST(OleoStrut, EndStopsAreZeroInsideTheStroke) {
    const OleoStrut strut(mainStrut());
    for (double s : {0.0, 0.01, 0.2, 0.399, 0.40}) {
        for (double sd : {-2.0, 0.0, 2.0}) {
            const OleoStrutForces f = strut.forces(s, sd, 1e4);
            EXPECT_EQ(f.stop, 0.0) << "s = " << s << ", s_dot = " << sd;
            EXPECT_EQ(f.stop_damping, 0.0) << "s = " << s << ", s_dot = " << sd;
        }
        EXPECT_EQ(strut.stopEnergy(s), 0.0) << "s = " << s;
    }
}

TEST(OleoStrut, BottomOutStopPushesOutAndNeverPulls) {
    const OleoStrut strut(mainStrut());  // stroke 0.40 m, k 5e7 N/m, c 1e5 N·s/m
    const double pen = 1.0e-3;
    const double s = 0.40 + pen;
    // Static: k·pen = 5e4 N, positive (pushes the piston out).
    EXPECT_NEAR(strut.forces(s, 0.0, 0.0).stop, 5.0e7 * pen, tol(5.0e4));
    // Still compressing: elastic + damping, k·pen + c·ṡ.
    const OleoStrutForces f = strut.forces(s, 0.1, 0.0);
    EXPECT_NEAR(f.stop, 5.0e7 * pen + 1.0e5 * 0.1, tol(6.0e4));
    EXPECT_NEAR(f.stop_damping, 1.0e5 * 0.1, tol(1.0e4));
    // Leaving the stop fast: k·pen + c·ṡ = 5e4 − 1e5 < 0 would pull; it must not.
    const double leaving = strut.forces(s, -1.0, 0.0).stop;
    EXPECT_GE(leaving, 0.0);
    EXPECT_EQ(leaving, 0.0);
    // Stored stop energy ½·k·pen².
    EXPECT_NEAR(strut.stopEnergy(s), 0.5 * 5.0e7 * pen * pen, tol(25.0));
}

TEST(OleoStrut, TopOutStopPushesInAndNeverPulls) {
    const OleoStrut strut(noseStrut());
    const double pen = 1.0e-3;
    const double s = -pen;
    // Over-extended: the stop pushes toward compression, i.e. negative strut force.
    EXPECT_NEAR(strut.forces(s, 0.0, 0.0).stop, -5.0e7 * pen, tol(5.0e4));
    // Still extending (ṡ < 0): −(k·pen + c·|ṡ|).
    const OleoStrutForces f = strut.forces(s, -0.1, 0.0);
    EXPECT_NEAR(f.stop, -(5.0e7 * pen + 1.0e5 * 0.1), tol(6.0e4));
    EXPECT_NEAR(f.stop_damping, -1.0e5 * 0.1, tol(1.0e4));
    // Leaving the stop fast (compressing at 1 m/s): would pull outward; it must not.
    const double leaving = strut.forces(s, 1.0, 0.0).stop;
    EXPECT_LE(leaving, 0.0);
    EXPECT_EQ(leaving, 0.0);
    EXPECT_NEAR(strut.stopEnergy(s), 0.5 * 5.0e7 * pen * pen, tol(25.0));
}

TEST(OleoStrut, TotalForceIsSumOfComponents) {
    const OleoStrut strut(noseStrut());
    const double s = 0.30, sd = 0.7, side = 2.0e4;
    const OleoStrutForces f = strut.forces(s, sd, side);
    const HandAirSpring hand(noseStrut());
    const double Fa = hand.force(s);
    const double Fh = coeff(850.0, 0.0113, 0.8, 3.0e-4) * sd * sd;
    const double Ff = 0.1 * side * sd / std::sqrt(sd * sd + 1e-4);
    EXPECT_NEAR(f.air, Fa, tol(Fa));
    EXPECT_NEAR(f.damping, Fh, tol(Fh));
    EXPECT_NEAR(f.friction, Ff, tol(Ff));
    EXPECT_EQ(f.stop, 0.0);
    EXPECT_NEAR(f.total(), Fa + Fh + Ff, tol(Fa + Fh + Ff));
}

}  // namespace
}  // namespace catapult

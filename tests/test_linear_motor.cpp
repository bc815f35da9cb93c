// Unit tests of the linear-motor catapult (subsystems/linear_motor.h) against
// Eqs. 24–25 as the header states them, evaluated by hand:
//   F = blocks·m·E/(v_s·Z²)·[U·(X·sinθ + R·cosθ) − E·R],
//   f = v/(2τ), ω = 2πf, E = ω·λ/√2, X = ω·L, Z² = R² + X², v_s = v.
// Per-phase phasors (EMF on the real axis, U leading it by θ):
//   I = (U·e^{jθ} − E)/(R + jX),  P_phase = E·Re(I), which is Eq. 24·v_s/m.
#include "subsystems/linear_motor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace catapult {
namespace {

constexpr double kPi = 3.14159265358979323846;
// LinearMotorParams defaults restated.
constexpr double TAU = 0.08, LAMBDA = 0.20, R = 5e-3, L = 20e-6;
constexpr double M_PH = 3.0, BLOCKS = 8.0;
constexpr double U_LINE_PEAK_MAX = 1520.0, P_MAX = 60e6;
const double kSqrt6 = std::sqrt(6.0);  // line-to-line peak = √3·√2·phase RMS

// Eq. 24 is a few products: 1e-9 relative allows any operation order.
double tol(double expected) { return 1e-9 * std::abs(expected) + 1e-9; }

struct Hand {
    double v, f, w, E, X, Z2, Z;
    explicit Hand(double v_) : v(v_) {
        f = v / (2.0 * TAU);
        w = 2.0 * kPi * f;
        E = w * LAMBDA / std::sqrt(2.0);
        X = w * L;
        Z2 = R * R + X * X;
        Z = std::sqrt(Z2);
    }
    // E/v_s = π·λ/(√2·τ), the same at every speed, so this form holds at v = 0.
    static double emfPerSpeed() { return kPi * LAMBDA / (std::sqrt(2.0) * TAU); }
    double thrust(double U, double th) const {
        return BLOCKS * M_PH * emfPerSpeed() / Z2 *
               (U * (X * std::sin(th) + R * std::cos(th)) - E * R);
    }
    double maxAngle() const { return std::atan2(X, R); }  // sinθ = X/Z, cosθ = R/Z
    // Phase voltage at the max-thrust angle for thrust F (all blocks):
    // F = blocks·m·(E/v_s)·(U/Z − E·R/Z²).
    double voltageFor(double F) const {
        return Z * (F / (BLOCKS * M_PH * emfPerSpeed()) + E * R / Z2);
    }
    // Header's controller: current in phase with E, I = F_block/(m·E/v_s),
    // U = |E + (R + jX)·I|.
    double inPhaseCurrent(double F) const { return F / BLOCKS / (M_PH * emfPerSpeed()); }
    double inPhaseVoltage(double F) const {
        const double I = inPhaseCurrent(F);
        return std::hypot(E + R * I, X * I);
    }
    double current(double U, double th) const {
        const std::complex<double> I =
            (std::polar(U, th) - std::complex<double>(E, 0.0)) / std::complex<double>(R, X);
        return std::abs(I);
    }
};

TEST(LinearMotor, ThrustMatchesEq24AtThreeSpeedsAndTwoLoadAngles) {
    const LinearMotor motor{LinearMotorParams{}};
    const double U = 400.0;
    for (double v : {10.0, 50.0, 100.0}) {
        const Hand h(v);
        for (double th : {0.3, 1.2}) {
            // Eq. 24 with E and v_s written out, times blocks.
            const double F = BLOCKS * M_PH * h.E / (v * h.Z2) *
                             (U * (h.X * std::sin(th) + R * std::cos(th)) - h.E * R);
            EXPECT_NEAR(motor.thrust(v, U, th), F, tol(F)) << "v = " << v << ", θ = " << th;
            EXPECT_NEAR(F, h.thrust(U, th), tol(F));  // self-check of the two hand forms
        }
    }
    // One number worked by hand at 50 m/s, θ = 1.2, U = 400 V: f = 312.5 Hz,
    // E = 277.68 V, X = 0.039270 Ω, Z² = 1.5672e-3 Ω², [·] = 400·(0.036602 + 0.0018118)
    // − 1.3884 = 13.977 → F = 24·5.5536·13.977/1.5672e-3 ≈ 1.189 MN.
    EXPECT_NEAR(motor.thrust(50.0, 400.0, 1.2), 1.189e6, 2e3);  // 4-digit hand arithmetic
}

TEST(LinearMotor, EmfIsOmegaLambdaOverRootTwoAndFollowsTheShuttle) {
    const LinearMotor motor{LinearMotorParams{}};
    const Hand h(75.0);
    const MotorOperatingPoint op = motor.control(75.0, 100e3);
    EXPECT_NEAR(op.frequency, 75.0 / 0.16, tol(468.75));   // f = v/2τ = 468.75 Hz
    EXPECT_NEAR(op.emf, h.E, tol(h.E));                    // ≈ 416.5 V RMS
    EXPECT_NEAR(op.emf, 416.52, 0.01);                     // hand value to 5 digits
}

TEST(LinearMotor, StandstillThrustIsFinite) {
    const LinearMotor motor{LinearMotorParams{}};
    // v → 0: E/v_s = π·λ/(√2·τ), X → 0, Z → R:
    // F = blocks·m·(π·λ/(√2·τ))·U·cosθ/R.
    const double U = 2.0, th = 0.4;
    const double F0 = BLOCKS * M_PH * kPi * LAMBDA / (std::sqrt(2.0) * TAU) * U * std::cos(th) / R;
    const double F = motor.thrust(0.0, U, th);
    ASSERT_TRUE(std::isfinite(F));
    EXPECT_NEAR(F, F0, tol(F0));
    // Continuous with a crawling shuttle: at 10 µm/s the back-EMF term E·R is
    // E/(U·cosθ) ≈ 3e-5 of the drive term and X·tanθ/R ≈ 7e-7: within 1e-4.
    EXPECT_NEAR(motor.thrust(1e-5, U, th), F0, 1e-4 * F0);
    EXPECT_NEAR(motor.maxThrustAngle(0.0), 0.0, 1e-12);
    // The controller can pre-tension at rest: U = R·F/(blocks·m·π·λ/(√2·τ)) ≈ 1.50 V.
    const MotorOperatingPoint op = motor.control(0.0, 40e3);
    ASSERT_TRUE(std::isfinite(op.voltage));
    EXPECT_NEAR(op.force, 40e3, tol(40e3));
    const double U0 = R * 40e3 / (BLOCKS * M_PH * Hand::emfPerSpeed());
    EXPECT_NEAR(op.voltage, U0, tol(U0));
    EXPECT_NEAR(op.current, U0 / R, tol(U0 / R));  // E = 0: I = U/R
}

TEST(LinearMotor, MaxThrustAngleHasSineXOverZ) {
    const LinearMotor motor{LinearMotorParams{}};
    for (double v : {5.0, 40.0, 103.0}) {
        const Hand h(v);
        const double th = motor.maxThrustAngle(v);
        EXPECT_NEAR(std::sin(th), h.X / h.Z, 1e-12) << "v = " << v;  // unit-size quantity
        EXPECT_NEAR(std::cos(th), R / h.Z, 1e-12) << "v = " << v;
        // It is the maximum of Eq. 24 over θ: ±0.01 rad gives less thrust.
        const double F = motor.thrust(v, 500.0, th);
        EXPECT_GT(F, motor.thrust(v, 500.0, th + 0.01)) << "v = " << v;
        EXPECT_GT(F, motor.thrust(v, 500.0, th - 0.01)) << "v = " << v;
    }
}

TEST(LinearMotor, ControllerDeliversCommandedThrustWithinLimits) {
    const LinearMotor motor{LinearMotorParams{}};
    for (double v : {5.0, 40.0, 75.0}) {
        const double Fc = 640e3;  // F·v ≤ 48 MW < 60 MW
        const Hand h(v);
        const MotorOperatingPoint op = motor.control(v, Fc);
        EXPECT_NEAR(op.force, Fc, tol(Fc)) << "v = " << v;
        EXPECT_FALSE(op.voltage_limited) << "v = " << v;
        EXPECT_FALSE(op.power_limited) << "v = " << v;
        // Header: current in phase with the EMF.
        const double U = h.inPhaseVoltage(Fc), I = h.inPhaseCurrent(Fc);
        EXPECT_NEAR(op.voltage, U, tol(U)) << "v = " << v;
        EXPECT_NEAR(op.power, Fc * v, tol(Fc * v)) << "v = " << v;
        EXPECT_NEAR(op.current, I, tol(I)) << "v = " << v;
        EXPECT_NEAR(op.copper_loss, BLOCKS * M_PH * I * I * R, tol(BLOCKS * M_PH * I * I * R))
            << "v = " << v;
        // The same thrust from Eq. 24 at the commanded voltage and its load angle.
        const double th = std::atan2(h.X * I, h.E + R * I);
        EXPECT_NEAR(motor.thrust(v, op.voltage, th), Fc, 1e-8 * Fc) << "v = " << v;
    }
}

TEST(LinearMotor, ReferenceOperatingPointAt75mpsFor640kN) {
    // parameters.md: "gives 6.9 kA per block and 1.29 kV line at 75 m/s". Brief:
    // about 4.8 kA RMS (6.8 kA peak) per block and 1.29 kV line peak. By hand,
    // that is the thrust current in phase with E: I = F·v/(blocks·m·E) = 4802 A,
    // U = |E + (R + jX)·I| = |440.5 + j282.9| = 523.5 V RMS → √6·U = 1282 V.
    // NOTE: the header's controller (U at the max-thrust angle sinθ = X/Z) does
    // not give this point: there U = 319.1 V (782 V line peak) and |I| = 8.5 kA
    // (E·Re(I) delivers the thrust, but Im(I) = X·E/Z² ≈ 7.0 kA rides along).
    // The test states the reference figures; a failure here is the conflict
    // between the header's control law and parameters.md, not a tolerance issue.
    const LinearMotor motor{LinearMotorParams{}};
    const MotorOperatingPoint op = motor.control(75.0, 640e3);
    EXPECT_NEAR(op.force, 640e3, tol(640e3));
    // "about": the reference sheet quotes 2–3 significant figures, so 3 %.
    EXPECT_NEAR(op.current, 4.80e3, 0.03 * 4.80e3);
    EXPECT_NEAR(op.current * std::sqrt(2.0), 6.8e3, 0.03 * 6.8e3);
    EXPECT_NEAR(op.voltage * kSqrt6, 1.29e3, 0.03 * 1.29e3);
    EXPECT_LT(op.voltage * kSqrt6, U_LINE_PEAK_MAX);
}

TEST(LinearMotor, VoltageLimitCapsThrustAtMaxThrustAngle) {
    LinearMotorParams p;
    p.voltage_limit = 600.0;  // line peak → U_max = 600/√6 ≈ 244.9 V RMS
    const LinearMotor motor{p};
    const double v = 75.0, Fc = 640e3;  // needs U ≈ 319 V > U_max
    const Hand h(v);
    const double Umax = 600.0 / kSqrt6;
    ASSERT_GT(h.voltageFor(Fc), Umax);
    const MotorOperatingPoint op = motor.control(v, Fc);
    EXPECT_TRUE(op.voltage_limited);
    EXPECT_FALSE(op.power_limited);  // 473 kN·75 m/s ≈ 35 MW < 60 MW
    EXPECT_NEAR(op.voltage, Umax, tol(Umax));
    // The most Eq. 24 gives at U_max: θ at maximum thrust. ≈ 472.8 kN.
    const double Flim = h.thrust(Umax, h.maxAngle());
    EXPECT_NEAR(op.force, Flim, tol(Flim));
    EXPECT_NEAR(Flim, 472.8e3, 0.5e3);  // 4-digit hand arithmetic
    EXPECT_NEAR(op.power, Flim * v, tol(Flim * v));
}

TEST(LinearMotor, PowerLimitCapsForceTimesSpeed) {
    const LinearMotor motor{LinearMotorParams{}};
    const double v = 103.0, Fc = 640e3;  // F·v = 65.9 MW > 60 MW
    const MotorOperatingPoint op = motor.control(v, Fc);
    EXPECT_TRUE(op.power_limited);
    const Hand h(v);
    const double F = P_MAX / v;  // 582.5 kN
    const double Umax = U_LINE_PEAK_MAX / kSqrt6;
    // In phase it would need ≈ 691 V > 620.6 V, so U is held at the limit and
    // the load angle advanced (header): the power-limited thrust is still delivered.
    ASSERT_GT(h.inPhaseVoltage(F), Umax);
    ASSERT_LT(h.voltageFor(F), Umax);
    EXPECT_FALSE(op.voltage_limited);
    EXPECT_NEAR(op.force, F, tol(F));
    EXPECT_NEAR(op.force * v, P_MAX, tol(P_MAX));
    EXPECT_NEAR(op.power, P_MAX, tol(P_MAX));
    EXPECT_NEAR(op.voltage, Umax, tol(Umax));
}

TEST(LinearMotor, ProgrammedThrustHoldsTakeTensionThenRisesLinearlyThenHolds) {
    // Assumption (header: "take-tension, a linear rise from fire time, hold"):
    // the rise is continuous, from the take-tension to the hold force.
    const ThrustProfileParams p;  // 40 kN, fire 0.2 s, rise 0.2 s, hold 640 kN
    EXPECT_NEAR(programmedThrust(p, 0.0), 40e3, tol(40e3));
    EXPECT_NEAR(programmedThrust(p, 0.1), 40e3, tol(40e3));
    EXPECT_NEAR(programmedThrust(p, 0.2), 40e3, tol(40e3));
    for (double frac : {0.25, 0.5, 0.75}) {
        const double F = 40e3 + frac * (640e3 - 40e3);
        EXPECT_NEAR(programmedThrust(p, 0.2 + frac * 0.2), F, 1e-6 * F) << "frac = " << frac;
    }
    EXPECT_NEAR(programmedThrust(p, 0.4), 640e3, 1e-6 * 640e3);  // t rounding only
    EXPECT_NEAR(programmedThrust(p, 1.0), 640e3, tol(640e3));
    EXPECT_NEAR(programmedThrust(p, 3.5), 640e3, tol(640e3));
}

TEST(LinearMotor, ShuttleBrakeOpposesMotionAndFadesNearRest) {
    const ShuttleBrakeParams p;  // 1 MN, fades over 0.5 m/s
    EXPECT_EQ(shuttleBrakeForce(p, 0.0), 0.0);
    for (double v : {0.05, 0.5, 5.0, 50.0}) {
        const double F = shuttleBrakeForce(p, v);
        EXPECT_LT(F, 0.0) << "v = " << v;                          // opposes forward motion
        EXPECT_LE(std::abs(F), 1.0e6 * (1.0 + 1e-12)) << "v = " << v;  // never exceeds its rating
        EXPECT_NEAR(shuttleBrakeForce(p, -v), -F, tol(F)) << "v = " << v;  // odd in v
    }
    // Far from rest (100 fade bands) the full force; any smooth fade is within 0.1 %.
    EXPECT_NEAR(shuttleBrakeForce(p, -50.0), 1.0e6, 1e-3 * 1.0e6);
    // Near rest it fades: at a tenth of the fade band it is well below full force.
    EXPECT_LT(std::abs(shuttleBrakeForce(p, 0.05)), 0.5e6);
    // Monotone in speed.
    double prev = 0.0;
    for (double v = 0.01; v < 5.0; v *= 1.5) {
        const double m = std::abs(shuttleBrakeForce(p, v));
        EXPECT_GE(m, prev) << "v = " << v;
        prev = m;
    }
}

}  // namespace
}  // namespace catapult

#include "subsystems/linear_motor.h"

#include <algorithm>
#include <cmath>

namespace catapult {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Electrical {
    double f, omega, E, X, R, Z2;
    double E_over_v;  // E/v_s, constant: π·λ/(√2·τ)
};

Electrical electrical(const LinearMotorParams& p, double v) {
    Electrical e;
    const double vs = std::abs(v);  // synchronous speed = shuttle speed
    e.f = vs / (2.0 * p.pole_pitch);
    e.omega = 2.0 * kPi * e.f;
    e.E_over_v = kPi * p.flux_linkage / (std::sqrt(2.0) * p.pole_pitch);
    e.E = e.E_over_v * vs;
    e.X = e.omega * p.inductance;
    e.R = p.resistance;
    e.Z2 = e.R * e.R + e.X * e.X;
    return e;
}

}  // namespace

double LinearMotor::thrust(double v, double U, double theta) const {
    const Electrical e = electrical(p_, v);
    // Eq. 24 with E/v_s written as a constant so that standstill is regular.
    const double per_block = p_.phases * e.E_over_v / e.Z2 *
                             (U * (e.X * std::sin(theta) + e.R * std::cos(theta)) - e.E * e.R);
    return p_.blocks * per_block;
}

double LinearMotor::maxThrustAngle(double v) const {
    const Electrical e = electrical(p_, v);
    return std::atan2(e.X, e.R);
}

MotorOperatingPoint LinearMotor::control(double v, double F_cmd) const {
    const Electrical e = electrical(p_, v);
    MotorOperatingPoint op;
    op.emf = e.E;
    op.frequency = e.f;
    const double Z = std::sqrt(e.Z2);
    const double vs = std::abs(v);

    double F = std::max(F_cmd, 0.0);
    // Power limit on the electromagnetic power F·v_s.
    if (vs > 0.0 && F * vs > p_.power_limit) {
        F = p_.power_limit / vs;
        op.power_limited = true;
    }
    const double F_block = F / p_.blocks;
    const double U_max = p_.voltage_limit / std::sqrt(6.0);  // line peak → phase RMS
    // Current in phase with the EMF.
    const double I = F_block / (p_.phases * e.E_over_v);
    const double ur = e.E + e.R * I, ui = e.X * I;
    double U = std::sqrt(ur * ur + ui * ui);
    double theta = std::atan2(ui, ur);
    if (U > U_max) {
        // Hold U at the limit and advance the load angle (Eq. 24 solved for θ).
        U = U_max;
        const double psi = std::atan2(e.R, e.X);
        const double rhs = (F_block * e.Z2 / (p_.phases * e.E_over_v) + e.E * e.R) / (Z * U);
        if (rhs < 1.0) {
            theta = std::asin(rhs) - psi;
        } else {
            theta = std::atan2(e.X, e.R);  // maximum thrust at this voltage
            op.voltage_limited = true;
        }
    }
    op.voltage = U;
    op.force = std::max(thrust(v, U, theta), 0.0);
    op.power = op.force * vs;
    // Phase current from the phasor U·e^{jθ} − E over the impedance R + jX.
    const double re = U * std::cos(theta) - e.E, im = U * std::sin(theta);
    op.current = std::sqrt(re * re + im * im) / Z;
    op.copper_loss = p_.blocks * p_.phases * op.current * op.current * e.R;
    return op;
}

double programmedThrust(const ThrustProfileParams& p, double t) {
    if (t <= p.fire_time) return p.take_tension;
    const double r = std::min((t - p.fire_time) / p.rise_time, 1.0);
    return p.take_tension + r * (p.hold_force - p.take_tension);
}

double shuttleBrakeForce(const ShuttleBrakeParams& p, double v) {
    return -p.force * v / std::sqrt(v * v + p.velocity * p.velocity);
}

}  // namespace catapult

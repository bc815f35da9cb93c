#include "subsystems/oleo_strut.h"

#include <cmath>
#include <limits>

namespace catapult {

namespace {

// Polytropic gas energy released compressing from V_a to V_b at p·V^γ = c:
// ∫ p dV from V_b to V_a = c·(V_b^(1−γ) − V_a^(1−γ))/(γ − 1), or c·ln(V_a/V_b) for γ = 1.
double polytropicWork(double c, double gamma, double V_a, double V_b) {
    if (std::abs(gamma - 1.0) < 1e-12) return c * std::log(V_a / V_b);
    return c * (std::pow(V_b, 1.0 - gamma) - std::pow(V_a, 1.0 - gamma)) / (gamma - 1.0);
}

double orificeCoefficient(double rho, double A_h, double Cd, double A_d) {
    if (A_h <= 0.0 || A_d <= 0.0) return 0.0;
    return rho * A_h * A_h * A_h / (2.0 * Cd * Cd * A_d * A_d);
}

}  // namespace

OleoStrut::OleoStrut(const OleoStrutParams& p) : p_(p) {
    if (p_.V0_high > 0.0 && p_.p0_high > p_.p0) {
        s_h0_ = p_.V0 * (1.0 - std::pow(p_.p0 / p_.p0_high, 1.0 / p_.gamma)) / p_.piston_area;
        V_l_h0_ = p_.V0 - p_.piston_area * s_h0_;
    } else {
        s_h0_ = std::numeric_limits<double>::infinity();
        V_l_h0_ = 0.0;
    }
}

double OleoStrut::gasPressure(double s) const {
    // Inside the stroke only; the end stops take over outside, so the gas
    // law is held at its end values to stay finite.
    const double sc = std::min(std::max(s, 0.0), p_.stroke);
    const double A = p_.piston_area;
    // The gas volume is kept above 0.1 % of its initial value: a strut whose
    // stroke would compress the gas to nothing is rejected by the model
    // reader, and the floor only keeps a transient overshoot finite.
    if (sc <= s_h0_) return p_.p0 * std::pow(p_.V0 / std::max(p_.V0 - A * sc, 1e-3 * p_.V0), p_.gamma);
    const double Vs = V_l_h0_ + p_.V0_high;
    return p_.p0_high * std::pow(Vs / std::max(Vs - A * (sc - s_h0_), 1e-3 * Vs), p_.gamma);
}

double OleoStrut::airForce(double s) const {
    return p_.piston_area * (gasPressure(s) - p_.p_atm);
}

double OleoStrut::airEnergy(double s) const {
    const double sc = std::min(std::max(s, 0.0), p_.stroke);
    const double A = p_.piston_area;
    const double c_l = p_.p0 * std::pow(p_.V0, p_.gamma);
    double W = 0.0;
    const double s1 = std::min(sc, s_h0_);
    W += polytropicWork(c_l, p_.gamma, p_.V0, p_.V0 - A * s1);
    if (sc > s_h0_) {
        const double Vs = V_l_h0_ + p_.V0_high;
        const double c_s = p_.p0_high * std::pow(Vs, p_.gamma);
        W += polytropicWork(c_s, p_.gamma, Vs, Vs - A * (sc - s_h0_));
    }
    W -= p_.p_atm * A * sc;
    // Outside the stroke the gas force is held at its end value (see gasPressure).
    return W + airForce(sc) * (s - sc);
}

double OleoStrut::dampingForce(double s_dot) const {
    const double rho = p_.oil_density;
    double coeff;
    if (s_dot >= 0.0) {
        coeff = orificeCoefficient(rho, p_.hydraulic_area, p_.Cd_compression, p_.orifice_area) +
                orificeCoefficient(rho, p_.return_hydraulic_area, p_.Cd_return_compression,
                                   p_.return_area_compression);
    } else {
        coeff = orificeCoefficient(rho, p_.hydraulic_area, p_.Cd_extension, p_.orifice_area) +
                orificeCoefficient(rho, p_.return_hydraulic_area, p_.Cd_return_extension,
                                   p_.return_area_extension);
    }
    return coeff * s_dot * std::abs(s_dot);
}

OleoStrutForces OleoStrut::forces(double s, double s_dot, double side_load) const {
    OleoStrutForces f;
    f.air = airForce(s);
    f.damping = dampingForce(s_dot);
    f.friction = p_.friction_coefficient * std::abs(side_load) * s_dot /
                 std::sqrt(s_dot * s_dot + p_.friction_velocity * p_.friction_velocity);
    if (s < 0.0) {  // top-out: pushes the piston back in (negative force)
        const double elastic = p_.stop_stiffness * s;
        const double damp = p_.stop_damping * s_dot;
        f.stop = std::min(0.0, elastic + damp);
        f.stop_damping = f.stop - elastic;
    } else if (s > p_.stroke) {  // bottom-out: pushes the piston out
        const double elastic = p_.stop_stiffness * (s - p_.stroke);
        const double damp = p_.stop_damping * s_dot;
        f.stop = std::max(0.0, elastic + damp);
        f.stop_damping = f.stop - elastic;
    }
    return f;
}

double OleoStrut::stopEnergy(double s) const {
    double pen = 0.0;
    if (s < 0.0) pen = -s;
    else if (s > p_.stroke) pen = s - p_.stroke;
    return 0.5 * p_.stop_stiffness * pen * pen;
}

}  // namespace catapult

#include "subsystems/analytic_tyre.h"

#include <algorithm>
#include <cmath>

#include "subsystems/aerodynamics.h"  // interpolate()

namespace catapult {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRollingSpeed0 = 0.3;  // m/s, regularises the rolling moment at rest

double tableLoad(const std::vector<double>& d, const std::vector<double>& F, double x) {
    if (x <= d.back()) return interpolate(d, F, x);
    const std::size_t n = d.size();
    const double slope = (F[n - 1] - F[n - 2]) / (d[n - 1] - d[n - 2]);
    return F[n - 1] + slope * (x - d[n - 1]);
}

// Coulomb-capped brush curve: slope C·N at small slip, limit μ·N.
double brush(double mu, double N, double C, double slip) {
    if (mu <= 0.0) return 0.0;
    return mu * N * (2.0 / kPi) * std::atan(kPi * C * slip / (2.0 * mu));
}
}  // namespace

AnalyticTyre::AnalyticTyre(const AnalyticTyreParams& p) : p_(p) {}

double AnalyticTyre::elasticLoad(double delta) const {
    if (delta <= 0.0) return 0.0;
    if (p_.table_deflection.size() >= 2) return tableLoad(p_.table_deflection, p_.table_load, delta);
    return p_.stiffness * delta * (1.0 + delta / p_.stiffening_deflection);
}

double AnalyticTyre::elasticEnergy(double delta) const {
    if (delta <= 0.0) return 0.0;
    const auto& d = p_.table_deflection;
    if (d.size() >= 2) {
        // Exact integral of the piecewise-linear curve (trapezoids), origin included.
        double W = 0.0, x0 = 0.0, f0 = tableLoad(d, p_.table_load, 0.0);
        for (std::size_t i = 0; i < d.size() && d[i] < delta; ++i) {
            if (d[i] <= x0) continue;
            const double f1 = p_.table_load[i];
            W += 0.5 * (f0 + f1) * (d[i] - x0);
            x0 = d[i];
            f0 = f1;
        }
        W += 0.5 * (f0 + elasticLoad(delta)) * (delta - x0);
        return W;
    }
    const double k = p_.stiffness;
    return k * delta * delta / 2.0 + k * delta * delta * delta / (3.0 * p_.stiffening_deflection);
}

TyreContact AnalyticTyre::contact(double h, double h_dot, double vx, double vy, double omega,
                                  double kappa, double alpha) const {
    TyreContact c;
    const double delta = p_.outer_radius - h;
    c.rolling_radius = p_.outer_radius - std::max(delta, 0.0) / 3.0;
    const double v_slip = vx - omega * c.rolling_radius;
    // The slip states relax towards zero when airborne (no load, no slip input).
    c.kappa_dot = (v_slip - std::abs(vx) * kappa) / p_.relaxation_length;
    c.alpha_dot = (vy - std::abs(vx) * alpha) / p_.relaxation_length;
    if (delta <= 0.0) {
        c.kappa_dot = -(std::abs(vx) + 1.0) * kappa / p_.relaxation_length;
        c.alpha_dot = -(std::abs(vx) + 1.0) * alpha / p_.relaxation_length;
        return c;
    }
    c.deflection = delta;
    c.normal_elastic = elasticLoad(delta);
    c.normal = std::max(0.0, c.normal_elastic + p_.damping * (-h_dot));
    c.fx = -brush(p_.friction, c.normal, p_.slip_stiffness, kappa);
    c.fy = -brush(p_.friction, c.normal, p_.cornering_stiffness, alpha);
    // Regularised at a rolling speed of 0.3 m/s: a sharper sign function
    // would make the resting wheel a stiff mode (the slope f_rr·N·R_e/ω₀
    // over the spin inertia) and hold the step at a fraction of a millisecond.
    const double omega0 = kRollingSpeed0 / c.rolling_radius;
    const double rolling = -p_.rolling_resistance * c.normal * c.rolling_radius * omega /
                           std::sqrt(omega * omega + omega0 * omega0);
    c.spin_torque = -c.fx * c.rolling_radius + rolling;
    return c;
}

}  // namespace catapult

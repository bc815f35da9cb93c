#include "subsystems/aerodynamics.h"

#include <algorithm>
#include <cmath>

namespace catapult {

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    if (x.empty()) return 0.0;
    if (at <= x.front()) return y.front();
    if (at >= x.back()) return y.back();
    const auto hi = std::upper_bound(x.begin(), x.end(), at);
    const std::size_t i = static_cast<std::size_t>(hi - x.begin());
    const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + w * (y[i] - y[i - 1]);
}

double Aerodynamics::CL(double alpha) const { return interpolate(p_.table.alpha, p_.table.CL, alpha); }
double Aerodynamics::CD(double alpha) const { return interpolate(p_.table.alpha, p_.table.CD, alpha); }
double Aerodynamics::Cm(double alpha) const { return interpolate(p_.table.alpha, p_.table.Cm, alpha); }

AeroLoads Aerodynamics::loads(double u, double v, double w, double q) const {
    AeroLoads a;
    const double V = std::sqrt(u * u + v * v + w * w);
    a.airspeed = V;
    if (V < 1e-9) return a;  // no airflow, no loads
    a.alpha = std::atan2(-w, u);
    a.dynamic_pressure = 0.5 * p_.air_density * V * V;
    const double qS = a.dynamic_pressure * p_.area;
    const double cl = CL(a.alpha) + p_.CLde * p_.elevator;
    const double cd = CD(a.alpha);
    const double q_hat = q * p_.chord / (2.0 * V);
    const double cm = Cm(a.alpha) + p_.Cmq * q_hat + p_.Cmde * p_.elevator;
    a.lift = qS * cl;
    a.drag = qS * cd;
    const double ca = std::cos(a.alpha), sa = std::sin(a.alpha);
    a.X = -a.drag * ca + a.lift * sa;
    a.Z = a.lift * ca + a.drag * sa;
    a.M = qS * p_.chord * cm;
    return a;
}

ThrustLoads engineThrust(const EngineParams& p, double airspeed) {
    ThrustLoads t;
    t.thrust = std::max(0.0, p.static_thrust * (1.0 - p.lapse * airspeed));
    t.Fx = t.thrust * std::cos(p.thrust_angle);
    t.Fz = t.thrust * std::sin(p.thrust_angle);
    t.M = p.x * t.Fz - p.z * t.Fx;
    return t;
}

}  // namespace catapult

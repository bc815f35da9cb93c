#include "subsystems/tail_bumper.h"

#include <algorithm>
#include <cmath>

namespace catapult {

TailBumperContact TailBumper::contact(double gap, double gap_rate, double v) const {
    TailBumperContact c;
    if (gap >= 0.0) return c;
    const double p = -gap, p_dot = -gap_rate;
    const double elastic = p_.stiffness * p;
    c.penetration = p;
    c.normal = std::max(0.0, elastic + p_.damping * p_dot);
    c.friction = -p_.friction * c.normal * v / std::sqrt(v * v + p_.friction_velocity * p_.friction_velocity);
    c.stored_energy = 0.5 * elastic * p;
    c.dissipation_rate = (c.normal - elastic) * p_dot - c.friction * v;
    return c;
}

}  // namespace catapult

#include "subsystems/release_element.h"

#include <algorithm>
#include <cmath>

namespace catapult {

namespace {

// Yield stress after plastic strain ε_p: linear hardening capped at σ_u.
double flowStress(const ReleaseElementParams& p, double eps_p) {
    return std::min(p.yield + p.hardening * eps_p, p.ultimate);
}

}  // namespace

double ReleaseElement::monotonicStress(double eps) const {
    const auto& p = p_;
    if (eps <= 0.0) return 0.0;
    const double elastic = p.E * eps;
    if (elastic <= p.yield) return elastic;
    // On the hardening branch σ = σ_y + H·ε_p with ε_p = ε − σ/E:
    // σ = E·(σ_y + H·ε)/(E + H), capped at σ_u.
    return std::min(p.E * (p.yield + p.hardening * eps) / (p.E + p.hardening), p.ultimate);
}

ReleaseElementState ReleaseElement::evaluate(double d, double t,
                                             const ReleaseElementHistory& h) const {
    const auto& p = p_;
    const double A = p.neck_area, L = p.neck_length, k = p.bar_stiffness, E = p.E;
    ReleaseElementState s;
    s.plastic_strain = h.plastic_strain;

    // Elastic trial with the committed plastic strain: d = L·ε + F/k, F = A·E·(ε − ε_p).
    const double sigma_y = flowStress(p, h.plastic_strain);
    double F = A * E * (d / L - h.plastic_strain) / (1.0 + A * E / (k * L));
    if (F > sigma_y * A) {
        // Hardening branch: σ = E·(σ_y + H·ε)/(E + H) (σ_y the virgin yield),
        // with ε = (d − F/k)/L; solve the linear equation for F.
        const double Et = E * p.hardening / (E + p.hardening);
        const double s0 = E * p.yield / (E + p.hardening);
        F = A * (s0 + Et * d / L) / (1.0 + A * Et / (k * L));
        if (F > p.ultimate * A) F = p.ultimate * A;  // perfectly plastic at σ_u
        const double eps = (d - F / k) / L;
        s.plastic_strain = std::max(h.plastic_strain, eps - F / (A * E));
    }
    F = std::max(F, 0.0);  // a slack holdback carries nothing
    s.strain = (d - F / k) / L;

    if (h.failure_time >= 0.0) {
        s.damage = std::clamp((t - h.failure_time) / p.removal_time, 0.0, 1.0);
    }
    s.force = (1.0 - s.damage) * F;
    const double sigma = s.force / A;
    s.elastic_energy = 0.5 * s.force * s.force / k + 0.5 * sigma * sigma / E * A * L;
    return s;
}

double ReleaseElement::fractureElongation() const {
    const double F = fractureForce();
    return p_.fracture_strain * p_.neck_length + F / p_.bar_stiffness;
}

ReleaseElementHistory ReleaseElement::commit(const ReleaseElementHistory& h,
                                             const ReleaseElementState& s, double t) const {
    ReleaseElementHistory n = h;
    n.plastic_strain = std::max(h.plastic_strain, s.plastic_strain);
    n.max_strain = std::max(h.max_strain, s.strain);
    // A relative tolerance lets the witness's located root (within the
    // integrator's event tolerance below ε_m) count as reaching ε_m.
    if (n.failure_time < 0.0 && s.strain >= p_.fracture_strain * (1.0 - 1e-9)) n.failure_time = t;
    return n;
}

}  // namespace catapult

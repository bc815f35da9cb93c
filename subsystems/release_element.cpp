#include "subsystems/release_element.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace catapult {

namespace {

// Yield stress after plastic strain ε_p: linear hardening capped at σ_u.
double flowStress(const ReleaseElementParams& p, double eps_p) {
    return std::min(p.yield + p.hardening * eps_p, p.ultimate);
}

[[noreturn]] void bad(const std::string& what) {
    throw std::invalid_argument("release element: " + what);
}

std::string num(double v) {
    std::ostringstream o;
    o.precision(6);
    o << v;
    return o.str();
}

// Checks the calibrated mode's rows (header); returns u_f(ε_m).
double checkRows(const ReleaseElementParams& p) {
    const auto& u = p.pull_elongation;
    const auto& F = p.pull_force;
    const auto& e = p.fracture_strain_row;
    const auto& uf = p.fracture_elongation_row;
    if (u.size() != F.size()) bad("pull_elongation and pull_force rows differ in number");
    if (e.size() != uf.size()) bad("fracture_strain_row and fracture_elongation_row differ in number");
    if (u.size() < 2) bad("a backbone needs at least 2 pull rows, found " + std::to_string(u.size()));
    if (e.empty()) bad("pull rows without fracture rows: the calibrated element needs at least 1 fracture row");
    if (u[0] != 0.0 || F[0] != 0.0) bad("the first pull row must be at 0 m and 0 N (the unloaded pin)");
    for (std::size_t i = 1; i < u.size(); ++i) {
        if (!(u[i] > u[i - 1])) bad("pull row " + std::to_string(i) + ": elongation " + num(u[i]) + " m is not > the previous row's " + num(u[i - 1]) + " m");
        if (!(F[i] >= 0.0)) bad("pull row " + std::to_string(i) + ": force " + num(F[i]) + " N is not >= 0");
        const double slope = (F[i] - F[i - 1]) / (u[i] - u[i - 1]);
        if (!(slope > -p.bar_stiffness))
            bad("pull rows " + std::to_string(i - 1) + "-" + std::to_string(i) + ": the backbone falls at " + num(slope) +
                " N/m, steeper than -bar_stiffness = " + num(-p.bar_stiffness) + " N/m (the holdback would snap through)");
    }
    if (!(F[1] > 0.0)) bad("the backbone's initial slope (the second pull row's force) must be > 0");
    for (std::size_t j = 0; j < e.size(); ++j) {
        if (!(uf[j] > 0.0)) bad("fracture row " + std::to_string(j) + ": elongation " + num(uf[j]) + " m is not > 0");
        if (j > 0 && !(e[j] > e[j - 1]))
            bad("fracture row " + std::to_string(j) + ": fracture strain " + num(e[j]) + " is not > the previous row's " + num(e[j - 1]));
        if (j > 0 && !(uf[j] > uf[j - 1]))
            bad("fracture row " + std::to_string(j) + ": elongation " + num(uf[j]) + " m is not > the previous row's " + num(uf[j - 1]) + " m");
    }
    // ε_m inside the rows; a relative 1e-9 lets the ε_m a single row was
    // pulled at (written with rounding) count as that row.
    const double em = p.fracture_strain, tol = 1e-9 * std::max(std::abs(em), 1.0);
    if (em < e.front() - tol || em > e.back() + tol)
        bad("fracture_strain " + num(em) + " is outside the fracture rows (" + num(e.front()) + " to " + num(e.back()) +
            "); recalibrate from the FE pin (catapult calibrate)");
    if (e.size() == 1 || em <= e.front()) return uf.front();
    if (em >= e.back()) return uf.back();
    const std::size_t j = std::upper_bound(e.begin(), e.end(), em) - e.begin();  // e[j-1] <= em < e[j]
    return uf[j - 1] + (uf[j] - uf[j - 1]) * (em - e[j - 1]) / (e[j] - e[j - 1]);
}

}  // namespace

ReleaseElement::ReleaseElement(const ReleaseElementParams& p) : p_(p) {
    if (!p_.pull_elongation.empty() || !p_.pull_force.empty() || !p_.fracture_strain_row.empty() ||
        !p_.fracture_elongation_row.empty()) {
        if (p_.pull_elongation.empty()) bad("fracture rows without pull rows: the calibrated element needs its backbone");
        u_f_ = checkRows(p_);
    }
}

double ReleaseElement::monotonicStress(double eps) const {
    const auto& p = p_;
    if (calibrated()) return backboneForce(eps * p.neck_length) / p.neck_area;
    if (eps <= 0.0) return 0.0;
    const double elastic = p.E * eps;
    if (elastic <= p.yield) return elastic;
    // On the hardening branch σ = σ_y + H·ε_p with ε_p = ε − σ/E:
    // σ = E·(σ_y + H·ε)/(E + H), capped at σ_u.
    return std::min(p.E * (p.yield + p.hardening * eps) / (p.E + p.hardening), p.ultimate);
}

double ReleaseElement::backboneForce(double u) const {
    if (!calibrated()) return monotonicStress(u / p_.neck_length) * p_.neck_area;
    const auto& x = p_.pull_elongation;
    const auto& F = p_.pull_force;
    if (u <= 0.0) return 0.0;
    // The segment [x_i, x_{i+1}] holding u, the last one beyond the rows.
    const std::size_t n = x.size();
    std::size_t i = std::upper_bound(x.begin(), x.end(), u) - x.begin();
    i = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
    const double slope = (F[i + 1] - F[i]) / (x[i + 1] - x[i]);
    return std::max(F[i] + slope * (u - x[i]), 0.0);
}

double ReleaseElement::fracturePinElongation() const {
    return calibrated() ? u_f_ : p_.fracture_strain * p_.neck_length;
}

double ReleaseElement::fractureForce() const {
    if (!calibrated()) return monotonicStress(p_.fracture_strain) * p_.neck_area;
    return backboneForce(u_f_);
}

double ReleaseElement::peakForce() const {
    if (!calibrated()) return fractureForce();  // monotonic non-decreasing up to ε_m
    double peak = fractureForce();
    for (std::size_t i = 0; i < p_.pull_elongation.size() && p_.pull_elongation[i] < u_f_; ++i)
        peak = std::max(peak, p_.pull_force[i]);
    return peak;
}

double ReleaseElement::peakElongation() const {
    if (!calibrated()) return fractureElongation();
    double u = u_f_, peak = fractureForce();
    for (std::size_t i = 0; i < p_.pull_elongation.size() && p_.pull_elongation[i] < u_f_; ++i)
        if (p_.pull_force[i] > peak) peak = p_.pull_force[i], u = p_.pull_elongation[i];
    return u + peak / p_.bar_stiffness;
}

ReleaseElementState ReleaseElement::evaluate(double d, double t, const ReleaseElementHistory& h) const {
    ReleaseElementState s = calibrated() ? evaluateCalibrated(d, h) : evaluateBilinear(d, h);
    if (h.failure_time >= 0.0) {
        s.damage = std::clamp((t - h.failure_time) / p_.removal_time, 0.0, 1.0);
        // The stored energy goes with the resistance: scaled as F².
        s.elastic_energy *= (1.0 - s.damage) * (1.0 - s.damage);
    }
    s.force = (1.0 - s.damage) * s.force;
    return s;
}

ReleaseElementState ReleaseElement::evaluateBilinear(double d, const ReleaseElementHistory& h) const {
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
    s.elongation = L * s.strain;
    s.fracture_margin = s.strain - p.fracture_strain;
    s.force = F;
    const double sigma = F / A;
    s.elastic_energy = 0.5 * F * F / k + 0.5 * sigma * sigma / E * A * L;
    return s;
}

ReleaseElementState ReleaseElement::evaluateCalibrated(double d, const ReleaseElementHistory& h) const {
    const auto& x = p_.pull_elongation;
    const auto& Fr = p_.pull_force;
    const std::size_t n = x.size();
    const double k = p_.bar_stiffness, L = p_.neck_length;
    const double k0 = Fr[1] / x[1];  // the backbone's initial (elastic) slope

    // The elastic line through (u_max, F_b(u_max)) down to the set u_p.
    const double u_max = std::max(h.max_elongation, 0.0);
    const double F_top = backboneForce(u_max);
    const double u_p = std::max(u_max - F_top / k0, 0.0);
    const double k_un = u_max > u_p ? F_top / (u_max - u_p) : k0;  // k0 unless the secant (header)

    double u = 0, F = 0, k_store = k_un;
    if (d <= u_p) {
        u = u_p;  // slack: the pin keeps its set, the bar carries nothing
    } else if (const double ue = (d + k_un * u_p / k) / (1.0 + k_un / k); ue <= u_max) {
        u = ue;  // d = u + k_un·(u − u_p)/k on the elastic line
        F = k_un * (u - u_p);
    } else {
        // On the backbone past u_max: d = u + (F_i + s_i·(u − u_i))/k on the
        // segment i whose end satisfies the series law beyond d first; the
        // last segment goes on past the rows. g(u) = u + F_b(u)/k increases
        // (every slope > −k), so the first such segment holds the solution.
        std::size_t i = std::upper_bound(x.begin(), x.end(), u_max) - x.begin();
        i = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
        while (i + 2 < n && x[i + 1] + Fr[i + 1] / k < d) ++i;
        const double slope = (Fr[i + 1] - Fr[i]) / (x[i + 1] - x[i]);
        u = (d - (Fr[i] - slope * x[i]) / k) / (1.0 + slope / k);
        F = Fr[i] + slope * (u - x[i]);
        if (F < 0.0) {  // beyond the rows the extrapolated backbone has reached 0
            F = 0.0;
            u = d;
        }
        u = std::max(u, u_max);
        k_store = k0;
    }
    ReleaseElementState s;
    s.force = F;
    s.elongation = u;
    s.strain = u / L;
    s.plastic_strain = std::max(u - F / k0, u_p) / L;  // the set after this state
    s.fracture_margin = (u - u_f_) / u_f_ * p_.fracture_strain;
    s.elastic_energy = 0.5 * F * F / k + 0.5 * F * F / k_store;
    return s;
}

ReleaseElementHistory ReleaseElement::commit(const ReleaseElementHistory& h,
                                             const ReleaseElementState& s, double t) const {
    ReleaseElementHistory n = h;
    n.plastic_strain = std::max(h.plastic_strain, s.plastic_strain);
    n.max_strain = std::max(h.max_strain, s.strain);
    n.max_elongation = std::max(h.max_elongation, s.elongation);
    // A relative tolerance lets the witness's located root (within the
    // integrator's event tolerance below the fracture point) count as reaching it.
    if (n.failure_time < 0.0 && s.fracture_margin >= -1e-9 * p_.fracture_strain) n.failure_time = t;
    return n;
}

}  // namespace catapult

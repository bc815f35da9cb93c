#include "subsystems/fe/deck_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace catapult::fe {

namespace {

void requireParameter(bool ok, const char* name, double value, const char* allowed) {
    if (!ok) {
        throw std::invalid_argument(std::string("DeckContactParams: ") + name + " = " + std::to_string(value) +
                                    " is not " + allowed);
    }
}

}  // namespace

DeckContact::DeckContact(std::vector<int> slave_nodes, const std::vector<Eigen::Vector3d>& x0,
                         const DeckContactParams& params)
    : slaves_(std::move(slave_nodes)), num_nodes_(x0.size()), p_(params) {
    requireParameter(p_.penalty_scale > 0.0 && std::isfinite(p_.penalty_scale), "penalty_scale", p_.penalty_scale,
                     "> 0");
    requireParameter(p_.penalty_time_step > 0.0 && std::isfinite(p_.penalty_time_step), "penalty_time_step",
                     p_.penalty_time_step, "> 0 s");
    // ε < 1 would soften the penalty until k_N turned negative at δ = H/sqrt(1 − ε).
    requireParameter(p_.stiffening >= 1.0 && std::isfinite(p_.stiffening), "stiffening", p_.stiffening, ">= 1");
    requireParameter(p_.contact_thickness > 0.0 && std::isfinite(p_.contact_thickness), "contact_thickness",
                     p_.contact_thickness, "> 0 m");
    requireParameter(p_.damping_ratio >= 0.0 && std::isfinite(p_.damping_ratio), "damping_ratio", p_.damping_ratio,
                     ">= 0");
    requireParameter(p_.friction >= 0.0 && std::isfinite(p_.friction), "friction", p_.friction, ">= 0");
    requireParameter(p_.poisson_ratio > -1.0 && p_.poisson_ratio <= 0.5, "poisson_ratio", p_.poisson_ratio,
                     "in (-1, 0.5]");
    requireParameter(p_.deck.bow_radius > 0.0, "deck.bow_radius", p_.deck.bow_radius, "> 0 m");

    std::vector<int> sorted = slaves_;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (sorted[i] < 0 || static_cast<std::size_t>(sorted[i]) >= x0.size()) {
            throw std::invalid_argument("DeckContact: slave node " + std::to_string(sorted[i]) +
                                        " is outside the node array [0, " + std::to_string(x0.size()) + ")");
        }
        if (i > 0 && sorted[i] == sorted[i - 1]) {
            throw std::invalid_argument("DeckContact: slave node " + std::to_string(sorted[i]) +
                                        " is listed twice");
        }
    }

    const double nu = p_.poisson_ratio;
    tangential_ratio_ = 3.0 / (2.0 * (2.0 - nu) * (1.0 + nu));

    const std::size_t ns = slaves_.size();
    in_contact_.assign(ns, 0);
    x_prev_.resize(ns);
    for (std::size_t s = 0; s < ns; ++s) x_prev_[s] = x0[slaves_[s]];
    u_elastic_.assign(ns, Eigen::Vector3d::Zero());
    normal_force_.assign(ns, 0.0);
    damping_force_.assign(ns, 0.0);
    normal_energy_.assign(ns, 0.0);
    tangential_stiffness_.assign(ns, 0.0);
}

DeckContactReport DeckContact::step(double dt, const std::vector<Eigen::Vector3d>& x,
                                    const std::vector<Eigen::Vector3d>& v, const std::vector<double>& m,
                                    std::vector<Eigen::Vector3d>& f_ext) {
    if (x.size() != num_nodes_ || v.size() != num_nodes_ || m.size() != num_nodes_ || f_ext.size() != num_nodes_) {
        throw std::invalid_argument("DeckContact::step: x, v, m and f_ext need " + std::to_string(num_nodes_) +
                                    " nodes");
    }
    const double inv_dtk2 = 1.0 / (p_.penalty_time_step * p_.penalty_time_step);
    const double eps1_over_H2 = (p_.stiffening - 1.0) / (p_.contact_thickness * p_.contact_thickness);
    DeckContactReport report;

    for (std::size_t s = 0; s < slaves_.size(); ++s) {
        const int i = slaves_[s];
        const Eigen::Vector3d& xs = x[i];
        const double slope = p_.deck.slope(xs.x());
        const double inv_len = 1.0 / std::sqrt(1.0 + slope * slope);
        const Eigen::Vector3d n(-slope * inv_len, 0.0, inv_len);
        // (x_s − x_m)·n with x_m directly below: only the z difference projects.
        const double gap = (xs.z() - p_.deck.height(xs.x())) * inv_len;
        const Eigen::Vector3d dx = xs - x_prev_[s];
        x_prev_[s] = xs;

        if (!(gap < 0.0)) {
            if (in_contact_[s]) {
                // Leaving contact: close the damping trapezoid of the last
                // step (the force is zero now) and release the stick spring.
                damping_dissipation_ -= 0.5 * damping_force_[s] * dx.dot(n);
                friction_dissipation_ += 0.5 * tangential_stiffness_[s] * u_elastic_[s].squaredNorm();
                in_contact_[s] = 0;
                u_elastic_[s].setZero();
                normal_force_[s] = 0.0;
                damping_force_[s] = 0.0;
                normal_energy_[s] = 0.0;
                tangential_stiffness_[s] = 0.0;
            }
            continue;
        }

        const double mi = m[i];
        if (!(mi > 0.0)) {
            throw std::invalid_argument("DeckContact::step: slave node " + std::to_string(i) + " has mass " +
                                        std::to_string(mi) + " kg, not > 0");
        }
        const double delta = -gap;
        const double k = p_.penalty_scale * mi * inv_dtk2;
        const double kN = (1.0 + eps1_over_H2 * delta * delta) * k;
        const double f_se = kN * delta;
        const double vn = v[i].dot(n);
        const double f_sv = -2.0 * p_.damping_ratio * vn * std::sqrt(kN * mi);
        const double f_s = std::max(0.0, f_se + f_sv);
        const double f_d = f_s - f_se;  // the damping force actually applied

        const bool was_in_contact = in_contact_[s] != 0;
        // Trapezoidal work of the applied damping force over this step's
        // normal displacement (zero at the start of a contact).
        damping_dissipation_ -= 0.5 * ((was_in_contact ? damping_force_[s] : 0.0) + f_d) * dx.dot(n);

        // Stick spring: carry u_e into the current tangent plane (its length
        // kept), add this step's tangential displacement, cap by Coulomb.
        Eigen::Vector3d u = Eigen::Vector3d::Zero();
        if (was_in_contact) {
            const Eigen::Vector3d& ue = u_elastic_[s];
            const Eigen::Vector3d ue_t = ue - ue.dot(n) * n;
            const double len = ue_t.norm();
            if (len > 0.0) u = ue_t * (ue.norm() / len);
            u += dx - dx.dot(n) * n;
        }
        const double kt = tangential_ratio_ * kN;
        const double cap = p_.friction * f_s;
        const double u_norm = u.norm();
        if (kt * u_norm > cap) {
            const double u_cap = cap / kt;
            // Slip work with the trapezoid of the tangential force over the
            // step, ½(|f_c,prev| + μ·f_s)·slip, the same rule by which the
            // central-difference integrator does work on the node; μ·f_s·slip
            // alone would book ½μ·f_s·slip too much at every fresh contact.
            const double f_prev = was_in_contact ? tangential_stiffness_[s] * u_elastic_[s].norm() : 0.0;
            friction_dissipation_ += 0.5 * (f_prev + cap) * (u_norm - u_cap);
            u *= u_cap / u_norm;
        }
        const Eigen::Vector3d f = f_s * n - kt * u;
        f_ext[i] += f;

        in_contact_[s] = 1;
        u_elastic_[s] = u;
        normal_force_[s] = f_s;
        damping_force_[s] = f_d;
        normal_energy_[s] = k * delta * delta * (0.5 + 0.25 * eps1_over_H2 * delta * delta);
        tangential_stiffness_[s] = kt;

        report.force_on_deck -= f;
        report.normal_load += f_s;
        report.nodes_in_contact += 1;
        report.stability = std::max(report.stability, 0.5 * dt * std::sqrt(kN / mi));
    }
    return report;
}

double DeckContact::elasticEnergy() const {
    double E = 0.0;
    for (std::size_t s = 0; s < slaves_.size(); ++s) {
        if (in_contact_[s]) E += normal_energy_[s] + 0.5 * tangential_stiffness_[s] * u_elastic_[s].squaredNorm();
    }
    return E;
}

void DeckContact::moveRigidly(const Eigen::Matrix3d& dR, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    for (std::size_t s = 0; s < slaves_.size(); ++s) {
        x_prev_[s] = dR * (x_prev_[s] - from) + to;
        u_elastic_[s] = dR * u_elastic_[s];
    }
}

void DeckContact::mirrorFrom(const DeckContact& other, const std::vector<int>& node_map, const Eigen::Matrix3d& M) {
    if (other.slaves_.size() != slaves_.size() || other.num_nodes_ != num_nodes_ || node_map.size() != num_nodes_)
        throw std::invalid_argument("DeckContact::mirrorFrom: not the same contact");
    std::vector<int> slot(num_nodes_, -1);  // node -> its slave index in `other`
    for (std::size_t s = 0; s < other.slaves_.size(); ++s) slot[other.slaves_[s]] = static_cast<int>(s);
    for (std::size_t s = 0; s < slaves_.size(); ++s) {
        const int o = slot[node_map[slaves_[s]]];
        if (o < 0)
            throw std::invalid_argument("DeckContact::mirrorFrom: the image of slave node " +
                                        std::to_string(slaves_[s]) + " is not a slave node");
        in_contact_[s] = other.in_contact_[o];
        x_prev_[s] = M * other.x_prev_[o];
        u_elastic_[s] = M * other.u_elastic_[o];
        normal_force_[s] = other.normal_force_[o];
        damping_force_[s] = other.damping_force_[o];
        normal_energy_[s] = other.normal_energy_[o];
        tangential_stiffness_[s] = other.tangential_stiffness_[o];
    }
    p_ = other.p_;
    tangential_ratio_ = other.tangential_ratio_;
    damping_dissipation_ = other.damping_dissipation_;
    friction_dissipation_ = other.friction_dissipation_;
}

}  // namespace catapult::fe

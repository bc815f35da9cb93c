#include "subsystems/fe/rim_contact.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace catapult::fe {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// The seat {ρ ≤ r_rim, |z| ≤ z_f} in the (ρ, a = |z|) quarter: exact signed
// distance of a corner region.
RimDistance seatDistance(double rho, double a, double r_rim, double z_f) {
    const double dr = rho - r_rim, dz = a - z_f;
    RimDistance d;
    if (dr > 0 && dz > 0) {
        d.distance = std::hypot(dr, dz);
        d.normal = Vector2d(dr, dz) / d.distance;
    } else if (dr >= dz) {
        d.distance = dr;  // nearest face the seat's (ρ = r_rim), or outside beside it
        d.normal = Vector2d(1, 0);
    } else {
        d.distance = dz;  // nearest the seat's side (|z| = z_f)
        d.normal = Vector2d(0, 1);
    }
    return d;
}

// A flange: the points within t_f/2 of the segment (r_rim, z_c)–(r_top, z_c).
RimDistance flangeDistance(double rho, double a, double r_rim, double r_top, double z_c, double radius) {
    const double rc = std::clamp(rho, r_rim, r_top);
    const Vector2d off(rho - rc, a - z_c);
    const double len = off.norm();
    RimDistance d;
    d.distance = len - radius;
    // On the segment itself (a node at the flange's mid-surface) any normal
    // across the wall will do: the nearer face's.
    d.normal = len > 1e-15 ? Vector2d(off / len) : Vector2d(0, a >= z_c ? 1 : -1);
    return d;
}

}  // namespace

RimDistance rimDistance(const RimContour& rim, double rho, double z) {
    const double a = std::abs(z);
    const double t = rim.flange_thickness, z_c = 0.5 * rim.flange_spacing + 0.5 * t;
    RimDistance d = seatDistance(rho, a, rim.rim_radius, 0.5 * rim.flange_spacing + t);
    if (rim.flange_height > 0) {
        const RimDistance f =
            flangeDistance(rho, a, rim.rim_radius, rim.rim_radius + rim.flange_height - 0.5 * t, z_c, 0.5 * t);
        if (f.distance < d.distance) d = f;
    }
    if (z < 0) d.normal.y() = -d.normal.y();
    return d;
}

void validateRimContour(const RimContour& r) {
    auto fail = [](const std::string& what) { throw std::invalid_argument("rim contour: " + what); };
    if (!(r.rim_radius > 0)) fail("the rim radius must be > 0");
    if (!(r.flange_spacing > 0)) fail("the width between the flanges must be > 0");
    if (!(r.flange_thickness > 0)) fail("the flange thickness must be > 0");
    if (!(r.flange_height == 0 || r.flange_height > 0.5 * r.flange_thickness)) {
        std::ostringstream m;
        m << "the flange height " << r.flange_height << " m must be 0 (no rim contact) or above half its thickness ("
          << 0.5 * r.flange_thickness << " m: the rounded top)";
        fail(m.str());
    }
    if (!(r.penalty_scale > 0)) fail("the penalty scale must be > 0");
    if (!(r.penalty_time_step > 0)) fail("the penalty's time step must be > 0");
    if (!(r.damping_ratio >= 0)) fail("the damping ratio must be >= 0");
}

RimContact::RimContact(std::vector<int> slave_nodes, std::size_t num_nodes, const RimContour& rim,
                       std::vector<char> inner)
    : slaves_(std::move(slave_nodes)), inner_(std::move(inner)), rim_(rim) {
    validateRimContour(rim);
    if (inner_.empty()) inner_.assign(slaves_.size(), 0);
    if (inner_.size() != slaves_.size())
        throw std::invalid_argument("rim contact: " + std::to_string(inner_.size()) + " inner flags for " +
                                    std::to_string(slaves_.size()) + " slaves");
    std::vector<char> seen(num_nodes, 0);
    for (int i : slaves_) {
        if (i < 0 || std::size_t(i) >= num_nodes)
            throw std::invalid_argument("rim contact: slave node " + std::to_string(i) + " is not a node");
        if (seen[i]) throw std::invalid_argument("rim contact: slave node " + std::to_string(i) + " is listed twice");
        seen[i] = 1;
    }
}

RimContactReport RimContact::step(double dt, const std::vector<Vector3d>& x, const std::vector<Vector3d>& v,
                                  const std::vector<double>& m, const RimPose& rim, std::vector<Vector3d>& f_ext) {
    RimContactReport r;
    elastic_ = 0;
    if (rim_.flange_height <= 0) return r;
    const double k_per_mass = rim_.penalty_scale / (rim_.penalty_time_step * rim_.penalty_time_step);
    // Nothing of the rim stands above the flange tops: most slaves (the
    // tread, the upper sidewalls) are passed over on ρ² alone.
    const double r_top = rim_.rim_radius + rim_.flange_height, r_top2 = r_top * r_top;
    for (std::size_t s = 0; s < slaves_.size(); ++s) {
        const int i = slaves_[s];
        const Vector3d rel = x[i] - rim.p;
        const Vector3d X = rim.R.transpose() * rel;  // wheel frame
        const double rho2 = X.x() * X.x() + X.y() * X.y();
        if (rho2 >= r_top2) continue;
        const double rho = std::sqrt(rho2);
        const RimDistance d = rimDistance(rim_, rho, X.z());
        if (d.distance >= 0) continue;
        const double delta = -d.distance;
        const Vector3d e_rho = rho > 1e-15 ? Vector3d(X.x() / rho, X.y() / rho, 0) : Vector3d::UnitX();
        const Vector3d n = rim.R * (d.normal.x() * e_rho + d.normal.y() * Vector3d::UnitZ());
        const double k = k_per_mass * m[i];
        const Vector3d v_rim = rim.v + rim.w.cross(rel);
        const double vn = (v[i] - v_rim).dot(n);
        const double damping = -2.0 * rim_.damping_ratio * std::sqrt(k * m[i]) * vn;
        // The rim pushes and never pulls: a node leaving faster than its
        // spring pushes is let go (its damping then cancels the spring).
        const double fn = std::max(0.0, k * delta + damping);
        elastic_ += 0.5 * k * delta * delta;
        dissipated_ -= (fn - k * delta) * vn * dt;  // the applied force beyond the spring, along the relative motion
        if (fn <= 0) continue;
        const Vector3d f = fn * n;
        f_ext[i] += f;
        rim_work_ += f.dot(v_rim) * dt;
        r.force_on_rim -= f;
        r.moment_on_rim -= rel.cross(f);
        r.normal_load += fn;
        ++r.nodes_in_contact;
        r.inner_in_contact += inner_[s] ? 1 : 0;
        r.deepest = std::max(r.deepest, delta);
    }
    return r;
}

void RimContact::copyBooks(const RimContact& other) {
    elastic_ = other.elastic_;
    dissipated_ = other.dissipated_;
    rim_work_ = other.rim_work_;
}

}  // namespace catapult::fe

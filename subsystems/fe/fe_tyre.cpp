#include "subsystems/fe/fe_tyre.h"

#include "subsystems/fe/kernels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace catapult::fe {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Prefix a builder's message with the tyre's name.
TyreMesh meshOf(const FeTyreParams& p) {
    try {
        return generateTyreMesh(p.geometry);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(p.name + ": " + e.what());
    }
}

MooneyRivlin rubberOf(const FeTyreParams& p, const MooneyRivlinParams& r, const char* what) {
    try {
        return MooneyRivlin(r);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(p.name + " " + what + ": " + e.what());
    }
}

// The hexahedra of the bead region (every node within bead_height above
// the seat) or of the rest, as mesh indices, ascending.
std::vector<int> elementsIn(const TyreMesh& mesh, const FeTyreParams& p, bool bead) {
    std::vector<int> out;
    for (std::size_t e = 0; e < mesh.hexahedra.size(); ++e) {
        bool low = p.bead_height > 0;
        for (int i : mesh.hexahedra[e]) {
            const Vector3d& X = mesh.nodes[i];
            low = low && std::hypot(X.x(), X.y()) <= p.geometry.rim_radius + p.bead_height + 1e-12;
        }
        if (low == bead) out.push_back(static_cast<int>(e));
    }
    return out;
}

std::vector<std::array<int, 8>> connectivityOf(const TyreMesh& mesh, const std::vector<int>& elements) {
    std::vector<std::array<int, 8>> c;
    c.reserve(elements.size());
    for (int e : elements) c.push_back(mesh.hexahedra[e]);
    return c;
}

std::vector<Vector3d> placed(const std::vector<Vector3d>& X_W, const RigidMotion& m) {
    std::vector<Vector3d> x(X_W.size());
    for (std::size_t i = 0; i < X_W.size(); ++i) x[i] = m.R * X_W[i] + m.p;
    return x;
}

// Rigid motion at fraction s ∈ [0, 1] of a step of length H from m0 to m1:
// the centre on the cubic Hermite curve through both poses and velocities,
// the rotation turning at the constant rate that takes R0 to R1.
RigidMotion interpolate(const RigidMotion& m0, const RigidMotion& m1, double H, double s) {
    RigidMotion m;
    const double s2 = s * s, s3 = s2 * s;
    m.p = (2 * s3 - 3 * s2 + 1) * m0.p + (s3 - 2 * s2 + s) * H * m0.v + (-2 * s3 + 3 * s2) * m1.p +
          (s3 - s2) * H * m1.v;
    m.v = ((6 * s2 - 6 * s) * m0.p + (3 * s2 - 4 * s + 1) * H * m0.v + (-6 * s2 + 6 * s) * m1.p +
           (3 * s2 - 2 * s) * H * m1.v) / H;
    const Eigen::AngleAxisd rel(Matrix3d(m0.R.transpose() * m1.R));
    m.R = m0.R * Eigen::AngleAxisd(s * rel.angle(), rel.axis()).toRotationMatrix();
    m.w = m0.R * (rel.axis() * (rel.angle() / H));
    return m;
}

// The rim's contour for the tyre's geometry, its penalty as the deck's,
// sized for the step dt. Throws std::invalid_argument naming the tyre.
RimContour rimContour(const FeTyreParams& p, double dt) {
    RimContour r;
    r.rim_radius = p.geometry.rim_radius;
    r.flange_spacing = rimWidth(p.geometry);
    r.flange_height = p.flange_height;
    r.flange_thickness = p.flange_thickness;
    r.penalty_scale = p.penalty_scale;
    r.penalty_time_step = dt;
    r.damping_ratio = p.contact_damping;
    try {
        validateRimContour(r);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(p.name + ": " + e.what());
    }
    return r;
}


}  // namespace

RimContact tyreRimContact(const TyreMesh& mesh, const RimContour& contour) {
    // Bit 0: an outer-surface node or an inner one off the tread; bit 1: the
    // tread's inside (nodes of the inner faces of tread-region hexahedra).
    std::vector<char> on_surface(mesh.nodes.size(), 0);
    for (const std::array<int, 4>& q : mesh.outer_quads)
        for (int i : q) on_surface[i] |= 1;
    for (std::size_t k = 0; k < mesh.inner_quads.size(); ++k) {
        // Inner quad k is the ζ = −1 face of hexahedron k·N_t (tyre_mesh.h).
        const bool tread = mesh.region[k * mesh.through] == TyreRegion::Tread;
        for (int i : mesh.inner_quads[k]) on_surface[i] |= tread ? 2 : 1;
    }
    for (int i : mesh.rim_nodes) on_surface[i] = 0;  // held on the seat
    std::vector<int> slaves;
    std::vector<char> inner;
    for (std::size_t i = 0; i < on_surface.size(); ++i)
        if (on_surface[i]) {
            slaves.push_back(static_cast<int>(i));
            inner.push_back((on_surface[i] & 2) ? 1 : 0);
        }
    return RimContact(std::move(slaves), mesh.nodes.size(), contour, std::move(inner));
}

FeTyre::FeTyre(const FeTyreParams& p, const RigidMotion& at)
    : p_(p),
      mesh_(meshOf(p)),
      rubber_(rubberOf(p, p.rubber, "rubber")),
      bead_rubber_(rubberOf(p, p.bead_rubber, "bead rubber")),
      rubber_elements_(elementsIn(mesh_, p, false)),
      bead_elements_(elementsIn(mesh_, p, true)),
      hex_(connectivityOf(mesh_, rubber_elements_), mesh_.nodes, rubber_),
      membrane_(mesh_.inner_quads, mesh_.nodes, p.fabric) {
    if (!(p.inflation_pressure > 0))
        throw std::invalid_argument(p.name + ": attribute 'pressure': the inflation pressure must be > 0");
    if (!(p.step_safety > 0 && p.step_safety <= 1))
        throw std::invalid_argument(p.name + ": the FE step safety factor must be in (0, 1]");
    const std::size_t n = mesh_.nodes.size();
    X_W_ = mesh_.nodes;
    is_rim_.assign(n, 0);
    for (int i : mesh_.rim_nodes) is_rim_[i] = 1;
    m_.assign(n, 0.0);
    if (!bead_elements_.empty()) bead_hex_.emplace(connectivityOf(mesh_, bead_elements_), mesh_.nodes, bead_rubber_);
    hex_.accumulateLumpedMasses(m_);
    if (bead_hex_) bead_hex_->accumulateLumpedMasses(m_);
    membrane_.addLumpedMasses(m_);
    inv_m_.resize(n);
    for (std::size_t i = 0; i < n; ++i) inv_m_[i] = is_rim_[i] ? 0.0 : 1.0 / m_[i];
    rim_ = at;
    x_ = placed(X_W_, at);
    v_.assign(n, Vector3d::Zero());
    for (std::size_t i = 0; i < n; ++i) v_[i] = at.v + at.w.cross(x_[i] - at.p);
    v_half_ = v_;
    a_.assign(n, Vector3d::Zero());
    f_int_.assign(n, Vector3d::Zero());
    f_ext_.assign(n, Vector3d::Zero());
    f_damp_.assign(n, Vector3d::Zero());
    rim_before_.resize(mesh_.rim_nodes.size());

    GasCavityParams g;
    g.initial_pressure = p.inflation_pressure + p.ambient_pressure;
    g.ambient_pressure = p.ambient_pressure;
    gas_.emplace(mesh_.inner_quads, mesh_.rim_quads, x_, g);

    if (p.subcycle_bead && bead_hex_) {
        split_ = true;
        std::vector<char> in_bead(n, 0);
        for (int e : bead_elements_)
            for (int i : mesh_.hexahedra[e]) in_bead[i] = 1;
        not_slow_ = is_rim_;
        for (std::size_t i = 0; i < n; ++i) {
            if (!in_bead[i]) continue;
            bead_nodes_.push_back(static_cast<int>(i));
            if (!is_rim_[i]) {
                fast_nodes_.push_back(static_cast<int>(i));
                not_slow_[i] = 1;
            }
        }
        a_fast_.assign(n, Vector3d::Zero());
        f_fast_int_.assign(n, Vector3d::Zero());
        f_fast_damp_.assign(n, Vector3d::Zero());
        v_half_fast_.assign(n, Vector3d::Zero());
        x_fast_start_.resize(fast_nodes_.size());
        a_slow_start_.resize(fast_nodes_.size());
    }
    dt_crit_ = estimateCriticalStep();
    dt_ = p.step_safety * dt_crit_;
    // The contacts' penalties are sized for the whole tyre's first step
    // (Eq. 14's Δt_k), subcycled or not: the same springs either way.
    penalty_step_ = dt_;

    DeckContactParams c;
    c.deck = p.deck;
    c.penalty_scale = p.penalty_scale;
    c.penalty_time_step = dt_;
    c.stiffening = p.stiffening;
    c.contact_thickness = p.contact_thickness;
    c.damping_ratio = p.contact_damping;
    c.friction = p.friction;
    c.poisson_ratio = p.rubber.nu;
    contact_.emplace(mesh_.deck_nodes, x_, c);
    if (p.flange_height > 0) rim_contact_.emplace(tyreRimContact(mesh_, rimContour(p, dt_)));
    if (split_) estimatePartSteps();
    evaluateForces(dt_);

    // The node at each node's mirror position about the mid-plane z = 0 of
    // the wheel frame, matched on a 1e-9 m grid (the generated mesh is
    // symmetric to round-off, far below it).
    std::map<std::array<long long, 3>, int> by_cell;
    auto cell = [](const Vector3d& y) {
        return std::array<long long, 3>{std::llround(y.x() * 1e9), std::llround(y.y() * 1e9),
                                        std::llround(y.z() * 1e9)};
    };
    for (std::size_t i = 0; i < n; ++i) by_cell[cell(X_W_[i])] = static_cast<int>(i);
    mirror_node_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto it = by_cell.find(cell(Vector3d(X_W_[i].x(), X_W_[i].y(), -X_W_[i].z())));
        if (it == by_cell.end() || is_rim_[it->second] != is_rim_[i]) {
            mirror_node_.clear();
            break;
        }
        mirror_node_[i] = it->second;
    }
}

RigidMotion FeTyre::mirrored(const RigidMotion& m) {
    const Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
    const Matrix3d S = Eigen::Vector3d(1, 1, -1).asDiagonal();
    RigidMotion r;
    r.R = M * m.R * S;
    r.p = M * m.p;
    r.v = M * m.v;
    r.w = -(M * m.w);
    return r;
}

Wrench FeTyre::mirrored(const Wrench& w) {
    const Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
    Wrench r;
    r.force = M * w.force;
    r.moment = -(M * w.moment);
    return r;
}

void FeTyre::mirrorFrom(const FeTyre& other) {
    if (!mirrorSymmetric())
        throw std::invalid_argument(p_.name + ": the mesh is not mirror-symmetric about the wheel's mid-plane");
    if (other.x_.size() != x_.size() || other.mirror_node_ != mirror_node_ || other.m_ != m_)
        throw std::invalid_argument(p_.name + ": mirrorFrom() needs the same tyre");
    const Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
    for (std::size_t i = 0; i < x_.size(); ++i) {
        const int j = mirror_node_[i];
        x_[i] = M * other.x_[j];
        v_[i] = M * other.v_[j];
        v_half_[i] = M * other.v_half_[j];
        a_[i] = M * other.a_[j];
        f_int_[i] = M * other.f_int_[j];
        f_ext_[i] = M * other.f_ext_[j];
        f_damp_[i] = M * other.f_damp_[j];
        if (split_) {
            a_fast_[i] = M * other.a_fast_[j];
            f_fast_int_[i] = M * other.f_fast_int_[j];
            f_fast_damp_[i] = M * other.f_fast_damp_[j];
            v_half_fast_[i] = M * other.v_half_fast_[j];
        }
    }
    // The power iterations' warm starts, reflected (when there are any).
    auto reflectedMode = [&](const std::vector<Vector3d>& from, std::vector<Vector3d>& to) {
        if (from.size() != x_.size()) return;
        to.resize(x_.size());
        for (std::size_t i = 0; i < x_.size(); ++i) to[i] = M * from[mirror_node_[i]];
    };
    reflectedMode(other.mode_, mode_);
    contact_->mirrorFrom(*other.contact_, mirror_node_, M);
    gas_ = other.gas_;  // a function of the (reflected) inner surface's volume
    rim_ = mirrored(other.rim_);
    dt_ = other.dt_;
    dt_crit_ = other.dt_crit_;
    strain_energy_ = other.strain_energy_;
    damping_dissipation_ = other.damping_dissipation_;
    rim_work_ = other.rim_work_;
    if (rim_contact_ && other.rim_contact_) rim_contact_->copyBooks(*other.rim_contact_);
    rim_reaction_ = other.rim_reaction_;
    rim_reaction_.force_on_rim = M * other.rim_reaction_.force_on_rim;
    rim_reaction_.moment_on_rim = -(M * other.rim_reaction_.moment_on_rim);
    relax_damping_ = other.relax_damping_;
    carried_ = other.carried_;
    power_estimates_ = other.power_estimates_;
    part_estimates_ = other.part_estimates_;
    status_ = other.status_;
    if (split_) {
        reflectedMode(other.mode_slow_, mode_slow_);
        reflectedMode(other.mode_fast_, mode_fast_);
        fast_result_ = other.fast_result_;
        split_valid_ = other.split_valid_;
        slow_dt_ = other.slow_dt_;
        slow_crit_ = other.slow_crit_;
        fast_dt_ = other.fast_dt_;
        fast_crit_ = other.fast_crit_;
    }
}

// Power iteration on M⁻¹K of the free nodes: K·q by central differences of
// the internal and pressure forces, the Rayleigh quotient for λ. For a part
// (subcycling): the slow part's elements (all but the bead region's, the gas
// with them) with every free node free, or the bead region's alone with
// only its own free nodes free.
double FeTyre::estimateCriticalStep(Part part) {
    const std::size_t n = x_.size();
    std::vector<Vector3d>& q = part == Part::Whole ? mode_ : part == Part::Slow ? mode_slow_ : mode_fast_;
    auto held = [&](std::size_t i) { return is_rim_[i] || (part == Part::Fast && !not_slow_[i]); };
    // Work arrays kept between calls: no allocation after the first.
    std::vector<Vector3d>&xp = pi_x_, &fp = pi_f_, &f0 = pi_f0_, &pe = pi_pe_;
    xp.resize(n);
    fp.resize(n);
    f0.resize(n);
    pe.resize(n);
    const bool warm = q.size() == n;
    // A random start holds every mode. A warm start (the last mode) gets a
    // random part of 1 % of it as well, so that a new stiffest mode elsewhere
    // in the tyre (under the contact patch as the load grows) is found too.
    // (The parts' estimates count their own, so that a subcycled tyre's
    // whole-tyre estimates are those of the same tyre at one step.)
    std::mt19937 rng(part == Part::Whole ? 12345 + power_estimates_++ : 54321 + part_estimates_++);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    if (!warm) q.assign(n, Vector3d::Zero());
    double qmax0 = 0;
    for (const Vector3d& qi : q) qmax0 = std::max(qmax0, qi.norm());
    const double seed = warm ? 0.01 * qmax0 : 1.0;
    for (std::size_t i = 0; i < n; ++i)
        if (!held(i)) q[i] += seed * Vector3d(u(rng), u(rng), u(rng));
    auto forces = [&](const std::vector<Vector3d>& x, std::vector<Vector3d>& f) {
        std::fill(f.begin(), f.end(), Vector3d::Zero());
        if (part != Part::Fast) hex_.accumulateInternalForces(x, f);
        if (bead_hex_ && part != Part::Slow) bead_hex_->accumulateInternalForces(x, f);
        if (part == Part::Fast) return;
        membrane_.addInternalForces(x, f);
        std::fill(pe.begin(), pe.end(), Vector3d::Zero());
        gas_->addPressureForces(x, pe);
        for (std::size_t i = 0; i < n; ++i) f[i] -= pe[i];
    };
    auto mnorm = [&](const std::vector<Vector3d>& y) {
        double s = 0;
        for (std::size_t i = 0; i < n; ++i) s += m_[i] * y[i].squaredNorm();
        return std::sqrt(s);
    };
    // K·q by a forward difference from the present forces: one evaluation per
    // iteration. The probe moves no node by more than 1e-7 of the tyre's
    // size, so the truncation error (the forces' curvature times h) is about
    // 1e-7 of λ, far below the tolerance.
    forces(x_, f0);
    const double size = p_.geometry.outer_radius;
    // Cold: a random start needs tens of iterations to shed the lower modes.
    // Warm (the last mode, the tyre a little more loaded): a few iterations
    // settle λ to 1e-5; λ from below, so the step is over-estimated by at
    // most that much, well inside the safety factor.
    const int min_iterations = warm ? 4 : 30;
    double lambda = 0;
    for (int it = 0; it < 1000; ++it) {
        const double qn = mnorm(q);
        double qmax = 0;
        for (std::size_t i = 0; i < n; ++i) {
            q[i] /= qn;
            qmax = std::max(qmax, q[i].norm());
        }
        const double h = 1e-7 * size / qmax;
        for (std::size_t i = 0; i < n; ++i) xp[i] = x_[i] + h * q[i];
        forces(xp, fp);
        double qKq = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const Vector3d Kq = (fp[i] - f0[i]) / h;
            qKq += q[i].dot(Kq);
            q[i] = held(i) ? Vector3d::Zero() : Vector3d(Kq * inv_m_[i]);
        }
        const double previous = lambda;
        lambda = qKq;  // q is M-normalised
        last_power_iterations_ = it + 1;
        if (it >= min_iterations && std::abs(lambda - previous) < 1e-5 * lambda) break;
    }
    if (!(lambda > 0)) throw std::runtime_error(p_.name + ": the stable step estimate failed");
    // The slow part's step carries the deck's and the rim's penalty springs
    // as well (k = n_p·m/Δt_k², up to ε·k as they stiffen; Eqs. 11, 13):
    // λ of the sum is at most the sum of the λs. (They are far below the
    // whole tyre's λ, and its estimate leaves them out.)
    if (part == Part::Slow) lambda += p_.penalty_scale * std::max(1.0, p_.stiffening) / (penalty_step_ * penalty_step_);
    // With stiffness-proportional damping β the highest mode has the damping
    // ratio ξ = β·ω/2, and the central difference is stable up to
    // Δt = (2/ω)·(√(1 + ξ²) − ξ) (Belytschko, Liu & Moran, Nonlinear Finite
    // Elements, 6.2): at β = 2e-6 s about 8 % below the undamped 2/ω.
    const double omega = std::sqrt(lambda), xi = 0.5 * p_.rubber_damping * omega;
    return 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
}

void FeTyre::exciteHighestMode(double speed) {
    double qmax = 0;
    for (const Vector3d& q : mode_) qmax = std::max(qmax, q.norm());
    for (std::size_t i = 0; i < v_.size(); ++i) {
        if (is_rim_[i]) continue;
        v_[i] = speed / qmax * mode_[i];
        v_half_[i] = v_[i];
    }
}

void FeTyre::updateStableStep() {
    dt_crit_ = estimateCriticalStep();
    dt_ = p_.step_safety * dt_crit_;
    if (split_) estimatePartSteps();
}

// The splitting rings (the fast nodes see the slow part's forces a little
// late: a negative damping of the order of the slow step), and the rubber's
// hysteresis damps it. Measured on the default main tyre rolling under 100 kN
// at 5 m/s for 150 ms: with slow steps of 44 β and more (β = 0.5, 0.2 µs
// and 0) the subcycled integration diverged within 55 ms; at 21 β (β = 1 µs)
// and below it held, its energy books closing as the one step's do. So the
// slow step is at most kSlowStepPerDamping·β, and never shorter than the
// whole tyre's step (there subcycling is the one step: one sub-step each).
constexpr double kSlowStepPerDamping = 10.0;

void FeTyre::estimatePartSteps() {
    slow_crit_ = estimateCriticalStep(Part::Slow);
    fast_crit_ = estimateCriticalStep(Part::Fast);
    slow_dt_ = std::max(dt_, std::min(p_.step_safety * slow_crit_, kSlowStepPerDamping * p_.rubber_damping));
    fast_dt_ = slow_dt_ > dt_ ? std::min(slow_dt_, p_.step_safety * fast_crit_) : dt_;
}

void FeTyre::setStepFraction(double fraction) {
    dt_ = fraction * dt_crit_;
    slow_dt_ = std::max(dt_, std::min(fraction * slow_crit_, kSlowStepPerDamping * p_.rubber_damping));
    fast_dt_ = slow_dt_ > dt_ ? std::min(slow_dt_, fraction * fast_crit_) : dt_;
}

double FeTyre::rubberElementStep() const {
    const double dt = hex_.stableTimeStep(x_, p_.rubber_damping);
    return bead_hex_ ? std::min(dt, bead_hex_->stableTimeStep(x_, p_.rubber_damping)) : dt;
}
double FeTyre::fabricElementStep() const { return membrane_.stableTimeStep(x_); }

double FeTyre::freeMass() const {
    double s = 0;
    for (std::size_t i = 0; i < m_.size(); ++i)
        if (!is_rim_[i]) s += m_[i];
    return s;
}

double FeTyre::freeSpinInertia() const {
    double s = 0;
    for (std::size_t i = 0; i < m_.size(); ++i)
        if (!is_rim_[i]) s += m_[i] * (X_W_[i].x() * X_W_[i].x() + X_W_[i].y() * X_W_[i].y());
    return s;
}

double FeTyre::inflatedRadius() const {
    double r = 0;
    const Vector3d axle = rim_.R.col(2);
    for (int i : mesh_.tread_nodes) {
        const Vector3d d = x_[i] - rim_.p;
        r = std::max(r, (d - d.dot(axle) * axle).norm());
    }
    return r;
}

void FeTyre::prescribeRim(const RigidMotion& m) {
    rim_ = m;
    for (int i : mesh_.rim_nodes) {
        x_[i] = m.R * X_W_[i] + m.p;
        v_[i] = m.v + m.w.cross(x_[i] - m.p);
    }
}

Vector3d FeTyre::rimForce(int i) const { return f_ext_[i] - f_int_[i] - f_damp_[i]; }

void FeTyre::throwIfInverted(const Hex8ForceResult& r) const {
    if (r.min_det_F > 0.0) return;
    std::ostringstream m;
    // What the tyre was doing: its load and how far its wheel had come
    // down (the centre's height over the flat deck), in its section height.
    const double section = p_.geometry.outer_radius - p_.geometry.rim_radius;
    const double pressed = (p_.geometry.outer_radius - rim_.p.z()) / section;
    m << p_.name << ": rubber element " << r.min_det_F_element << " inverted (det F = " << r.min_det_F
      << ") at t = " << status_.time << " s, carrying " << std::fixed << std::setprecision(1)
      << 1e-3 * status_.deck_load << " kN on the deck with its wheel down by " << std::setprecision(0)
      << 100.0 * pressed << " % of its section height"
      << (pressed > 0.6 ? " (crushed towards its rim: more load than the tyre carries)" : "");
    throw std::runtime_error(m.str());
}

// Part::Slow: every force but the bead region's (subcycling), its last
// evaluation (fast_result_) standing in for it in the strain energy and the
// smallest det F.
void FeTyre::evaluateForces(double dt, Part part) {
    const std::size_t n = x_.size();
    std::fill(f_int_.begin(), f_int_.end(), Vector3d::Zero());
    std::fill(f_ext_.begin(), f_ext_.end(), Vector3d::Zero());
    std::fill(f_damp_.begin(), f_damp_.end(), Vector3d::Zero());
    // The rubber's elastic and (with hysteresis) damping forces in one pass.
    Hex8ForceResult r = hex_.accumulateForces(x_, v_half_, p_.rubber_damping, f_int_, f_damp_);
    if (r.min_det_F_element >= 0) r.min_det_F_element = rubber_elements_[r.min_det_F_element];
    if (bead_hex_) {
        Hex8ForceResult b = fast_result_;
        if (part == Part::Whole) {
            b = bead_hex_->accumulateForces(x_, v_half_, p_.rubber_damping, f_int_, f_damp_);
            if (b.min_det_F_element >= 0) b.min_det_F_element = bead_elements_[b.min_det_F_element];
        }
        r.strain_energy += b.strain_energy;
        if (b.min_det_F < r.min_det_F) {
            r.min_det_F = b.min_det_F;
            r.min_det_F_element = b.min_det_F_element;
        }
    }
    strain_energy_ = r.strain_energy + membrane_.addInternalForces(x_, f_int_);
    status_.min_det_F = r.min_det_F;
    status_.min_det_F_element = r.min_det_F_element;
    throwIfInverted(r);
    if (relax_damping_ > 0)
        for (std::size_t i = 0; i < n; ++i)
            if (!is_rim_[i]) f_damp_[i] += relax_damping_ * m_[i] * v_half_[i];
    const GasCavityState g = gas_->addPressureForces(x_, f_ext_);
    status_.pressure = g.pressure;
    status_.volume = g.volume;
    const DeckContactReport c = contact_ ? contact_->step(dt, x_, v_half_, m_, f_ext_) : DeckContactReport{};
    status_.deck_load = c.normal_load;
    status_.nodes_in_contact = c.nodes_in_contact;
    if (rim_contact_) {
        rim_reaction_ = rim_contact_->step(dt, x_, v_half_, m_, RimPose{rim_.R, rim_.p, rim_.v, rim_.w}, f_ext_);
        status_.rim_load = rim_reaction_.normal_load;
        status_.nodes_on_rim = rim_reaction_.nodes_in_contact;
        status_.inner_nodes_on_rim = rim_reaction_.inner_in_contact;
    }
    // The free nodes' accelerations, their weight included (a bead node's
    // f_ext − f_int − f_damp is its load on the rim; its inertia and weight
    // are the wheel's, and its a_ is not used).
    const Vector3d gravity(0, 0, -p_.gravity);
    for (std::size_t i = 0; i < n; ++i) a_[i] = (f_ext_[i] - f_int_[i] - f_damp_[i]) * inv_m_[i] + gravity;
    split_valid_ = false;
}

// The bead region's forces at x_ with the sub-step velocities v_half_fast_,
// into f_fast_int_ and f_fast_damp_, and its free nodes' accelerations.
void FeTyre::evaluateBead() {
    for (int i : bead_nodes_) {
        f_fast_int_[i].setZero();
        f_fast_damp_[i].setZero();
    }
    fast_result_ = bead_hex_->accumulateForces(x_, v_half_fast_, p_.rubber_damping, f_fast_int_, f_fast_damp_);
    if (fast_result_.min_det_F_element >= 0)
        fast_result_.min_det_F_element = bead_elements_[fast_result_.min_det_F_element];
    if (fast_result_.min_det_F < status_.min_det_F) {
        status_.min_det_F = fast_result_.min_det_F;
        status_.min_det_F_element = fast_result_.min_det_F_element;
    }
    throwIfInverted(fast_result_);
    for (int i : fast_nodes_) a_fast_[i] = -(f_fast_int_[i] + f_fast_damp_[i]) * inv_m_[i];
}

// After a whole evaluation (the state set from outside advance()): its forces
// split into the bead region's and the rest, without stepping the contacts
// again.
void FeTyre::splitForces() {
    for (int i : bead_nodes_) v_half_fast_[i] = v_half_[i];
    const double min_det = status_.min_det_F;
    const int min_element = status_.min_det_F_element;
    evaluateBead();
    status_.min_det_F = min_det;
    status_.min_det_F_element = min_element;
    for (int i : bead_nodes_) {
        f_int_[i] -= f_fast_int_[i];
        f_damp_[i] -= f_fast_damp_[i];
    }
    for (int i : fast_nodes_) a_[i] -= a_fast_[i];
    split_valid_ = true;
}

void FeTyre::substep(double dt, const RigidMotion& rim_end) {
    const std::size_t n = x_.size();
    // Rim work: the rim's force on the tyre (−F_i) over the bead nodes' path,
    // trapezoid over the step.
    double work = 0;
    for (int i : mesh_.rim_nodes) work -= 0.5 * rimForce(i).dot(rim_end.R * X_W_[i] + rim_end.p - x_[i]);
    // The node updates on the SIMD target in use (kernels.h).
    const detail::KernelTable& kernels = detail::activeKernels();
    detail::NodeUpdateJob job{static_cast<int>(n), is_rim_.data(), dt,       x_[0].data(), v_[0].data(),
                              v_half_[0].data(),   a_[0].data(),   f_damp_[0].data()};
    kernels.drift(job);
    std::vector<Vector3d>& rim_before = rim_before_;  // no allocation in the step
    for (std::size_t k = 0; k < mesh_.rim_nodes.size(); ++k) rim_before[k] = x_[mesh_.rim_nodes[k]];
    prescribeRim(rim_end);
    for (std::size_t k = 0; k < mesh_.rim_nodes.size(); ++k) {
        const int i = mesh_.rim_nodes[k];
        v_half_[i] = (x_[i] - rim_before[k]) / dt;
    }
    status_.time += dt;
    evaluateForces(dt);
    double damping_power = 0, vmax = 0;
    kernels.kick(job, damping_power, vmax);
    damping_dissipation_ += damping_power * dt;
    for (std::size_t k = 0; k < mesh_.rim_nodes.size(); ++k) {
        const int i = mesh_.rim_nodes[k];
        work -= 0.5 * rimForce(i).dot(x_[i] - rim_before[k]);
    }
    rim_work_ += work;
    // Unstable growth shows first in the free nodes' speeds: far beyond
    // anything a tyre on a deck reaches (the wheel's rim speed is below 150 m/s).
    if (!(vmax < 1e6)) {
        std::ostringstream m;
        m << p_.name << ": the FE solution diverged (node speed " << std::sqrt(vmax) << " m/s) at t = " << status_.time
          << " s: the step is unstable";
        throw std::runtime_error(m.str());
    }
}

Wrench FeTyre::advance(double H, const RigidMotion& m0, const RigidMotion& m1) {
    if (carried_) throw std::logic_error(p_.name + ": advance() on a frozen tyre (thaw it first)");
    if (split_) return advanceSubcycled(H, m0, m1);
    const int steps = std::max(1, static_cast<int>(std::ceil(H / dt_ - 1e-9)));
    const double h = H / steps;
    Wrench mean;
    for (int k = 1; k <= steps; ++k) {
        const RigidMotion m = interpolate(m0, m1, H, double(k) / steps);
        substep(h, m);
        for (int i : mesh_.rim_nodes) {
            const Vector3d F = rimForce(i);
            mean.force += F;
            mean.moment += (x_[i] - m.p).cross(F);
        }
        if (rim_contact_) {  // the flanges' and the seat's reaction, about the same centre
            mean.force += rim_reaction_.force_on_rim;
            mean.moment += rim_reaction_.moment_on_rim;
        }
    }
    mean.force /= steps;
    mean.moment /= steps;
    return mean;
}

// The load of the tyre on the wheel now, about the centre of m: the bead
// region's forces on the bead nodes, or the rest's with the rim contact's.
Wrench FeTyre::rimWrench(const RigidMotion& m, bool bead_part) const {
    Wrench w;
    for (int i : mesh_.rim_nodes) {
        const Vector3d F = bead_part ? Vector3d(-(f_fast_int_[i] + f_fast_damp_[i])) : rimForce(i);
        w.force += F;
        w.moment += (x_[i] - m.p).cross(F);
    }
    if (!bead_part && rim_contact_) {
        w.force += rim_reaction_.force_on_rim;
        w.moment += rim_reaction_.moment_on_rim;
    }
    return w;
}

// Multiple time stepping. Over each step h of the slow part its nodes take
// the central difference under the slow part's forces. The bead region's
// free nodes take k velocity Verlet sub-steps of h/k under the bead region's
// forces and the slow part's force at the start of the step, held, with the
// bead nodes on the rim's path; at the end of the step the slow part's force
// is evaluated again and its change kicks them by h/2. Each node so takes
// the slow force's impulse h·(a₀ + a₁)/2 of the central difference, and
// with k = 1 the scheme is the central difference. (The impulse form of
// r-RESPA, Tuckerman, Berne & Martyna 1992, kicks the fast nodes with the
// whole slow force at both ends: the stiff, damped bead region, holding the
// gas's and the sidewalls' static load, then rang at the step's rate and
// dissipated several times the one step's energy.) The mean wrench is taken as advance()'s at one step is, from
// the loads at the ends of the steps: the slow part's at the ends of its
// steps, the bead region's at the ends of its sub-steps. The rim's work is
// the trapezoid of each part's load over its own steps.
Wrench FeTyre::advanceSubcycled(double H, const RigidMotion& m0, const RigidMotion& m1) {
    if (!split_valid_) splitForces();
    const std::size_t n = x_.size();
    const int steps = std::max(1, static_cast<int>(std::ceil(H / slow_dt_ - 1e-9)));
    const double h = H / steps;
    const int sub = std::max(1, static_cast<int>(std::ceil(h / fast_dt_ - 1e-9)));
    const double hf = h / sub;
    const detail::KernelTable& kernels = detail::activeKernels();
    detail::NodeUpdateJob slow{static_cast<int>(n), not_slow_.data(), h,       x_[0].data(), v_[0].data(),
                               v_half_[0].data(),   a_[0].data(),     f_damp_[0].data()};
    std::vector<Vector3d>& rim_before = rim_before_;
    Wrench mean;
    for (int k = 1; k <= steps; ++k) {
        // The slow part's first half kick: the slow nodes drift the whole
        // step on it. The fast nodes take its present value as a constant
        // force through the sub-steps instead, and the change over the step
        // as the last half kick: the same impulse, h·(a₀ + a₁)/2, but only
        // the change comes as a kick (a stiff, damped bead region holding a
        // large static load would otherwise ring at the step's rate).
        kernels.drift(slow);
        for (std::size_t j = 0; j < fast_nodes_.size(); ++j) {
            const int i = fast_nodes_[j];
            a_slow_start_[j] = a_[i];
            x_fast_start_[j] = x_[i];
        }
        for (std::size_t r = 0; r < mesh_.rim_nodes.size(); ++r) rim_before[r] = x_[mesh_.rim_nodes[r]];
        double work = 0, fast_power = 0;
        // The bead region's sub-steps.
        Wrench fast_sum;
        for (int j = 1; j <= sub; ++j) {
            const RigidMotion mj = interpolate(m0, m1, H, (k - 1 + double(j) / sub) / steps);
            for (std::size_t q = 0; q < fast_nodes_.size(); ++q) {
                const int i = fast_nodes_[q];
                v_[i] += 0.5 * hf * (a_fast_[i] + a_slow_start_[q]);
                v_half_fast_[i] = v_[i];
                x_[i] += hf * v_[i];
            }
            // The bead nodes onto the rim's path; the bead region's work on
            // the rim over the sub-step by the trapezoid.
            for (int i : mesh_.rim_nodes) {
                const Vector3d to = mj.R * X_W_[i] + mj.p;
                work -= 0.5 * (-(f_fast_int_[i] + f_fast_damp_[i])).dot(to - x_[i]);
                v_half_fast_[i] = (to - x_[i]) / hf;
            }
            prescribeRim(mj);
            status_.time += hf;
            evaluateBead();
            for (int i : mesh_.rim_nodes) work -= 0.5 * (-(f_fast_int_[i] + f_fast_damp_[i])).dot(hf * v_half_fast_[i]);
            double power = 0;
            for (std::size_t q = 0; q < fast_nodes_.size(); ++q) {
                const int i = fast_nodes_[q];
                power += f_fast_damp_[i].dot(v_half_fast_[i]);
                v_[i] += 0.5 * hf * (a_fast_[i] + a_slow_start_[q]);
            }
            fast_power += power * hf;
            const Wrench fast1 = rimWrench(mj, true);
            fast_sum.force += fast1.force;
            fast_sum.moment += fast1.moment;
        }
        // The step's mean velocities of the fast and the bead nodes, for the
        // slow part's damping and contacts.
        for (std::size_t j = 0; j < fast_nodes_.size(); ++j) {
            const int i = fast_nodes_[j];
            v_half_[i] = (x_[i] - x_fast_start_[j]) / h;
        }
        for (std::size_t r = 0; r < mesh_.rim_nodes.size(); ++r) {
            const int i = mesh_.rim_nodes[r];
            v_half_[i] = (x_[i] - rim_before[r]) / h;
            work -= 0.5 * rimForce(i).dot(x_[i] - rim_before[r]);  // the slow part's, before
        }
        evaluateForces(h, Part::Slow);
        split_valid_ = true;
        double power = 0, vmax = 0;
        kernels.kick(slow, power, vmax);
        for (std::size_t q = 0; q < fast_nodes_.size(); ++q) {
            const int i = fast_nodes_[q];
            power += f_damp_[i].dot(v_half_[i]);
            v_[i] += 0.5 * h * (a_[i] - a_slow_start_[q]);
            const double v2 = v_[i].squaredNorm();
            if (!(v2 <= vmax)) vmax = v2;  // a NaN sticks
        }
        for (std::size_t r = 0; r < mesh_.rim_nodes.size(); ++r) {
            const int i = mesh_.rim_nodes[r];
            work -= 0.5 * rimForce(i).dot(x_[i] - rim_before[r]);  // and after
        }
        damping_dissipation_ += power * h + fast_power;
        rim_work_ += work;
        const Wrench slow1 = rimWrench(rim_, false);
        mean.force += slow1.force + fast_sum.force / sub;
        mean.moment += slow1.moment + fast_sum.moment / sub;
        if (!(vmax < 1e6)) {
            std::ostringstream m;
            m << p_.name << ": the FE solution diverged (node speed " << std::sqrt(vmax) << " m/s) at t = "
              << status_.time << " s: the step is unstable";
            throw std::runtime_error(m.str());
        }
    }
    mean.force /= steps;
    mean.moment /= steps;
    return mean;
}

void FeTyre::placeRigidly(const RigidMotion& at) {
    // x = R_new·R_oldᵀ·(x − p_old) + p_new for every node, moving with the rim.
    const Matrix3d dR = at.R * rim_.R.transpose();
    for (std::size_t i = 0; i < x_.size(); ++i) {
        x_[i] = dR * (x_[i] - rim_.p) + at.p;
        v_[i] = at.v + at.w.cross(x_[i] - at.p);
        v_half_[i] = v_[i];
    }
    // The contact history moves with the tyre (the stick springs hold part
    // of a pressed footprint's statics).
    if (contact_) contact_->moveRigidly(dR, rim_.p, at.p);
    rim_ = at;
}

void FeTyre::moveRigidly(const RigidMotion& at) {
    placeRigidly(at);
    evaluateForces(dt_);
}

double FeTyre::freeze() {
    const double before = energies().kinetic;
    for (std::size_t i = 0; i < x_.size(); ++i) {
        v_[i] = rim_.v + rim_.w.cross(x_[i] - rim_.p);
        v_half_[i] = v_[i];
        a_[i].setZero();
    }
    const double vibration = before - energies().kinetic;
    damping_dissipation_ += vibration;
    carried_ = true;
    split_valid_ = false;  // thaw() evaluates the whole tyre again
    return vibration;
}

void FeTyre::thaw() {
    if (!carried_) return;
    carried_ = false;
    evaluateForces(dt_);
}

Wrench FeTyre::carry(double H, const RigidMotion& m1) {
    if (!carried_) throw std::logic_error(p_.name + ": carry() on a tyre that is not frozen");
    if (!(H > 0)) throw std::invalid_argument(p_.name + ": carry() needs a step H > 0");
    // Momentum, angular momentum about the rim's centre, mass and centre of
    // mass of the free nodes (the beads' inertia is the wheel's).
    struct Moments {
        Vector3d P = Vector3d::Zero(), L = Vector3d::Zero(), cm = Vector3d::Zero();
        double m = 0, kinetic = 0;
    };
    auto moments = [&](const Vector3d& c) {
        Moments s;
        for (std::size_t i = 0; i < x_.size(); ++i) {
            if (is_rim_[i]) continue;
            s.P += m_[i] * v_[i];
            s.L += m_[i] * (x_[i] - c).cross(v_[i]);
            s.cm += m_[i] * x_[i];
            s.m += m_[i];
            s.kinetic += 0.5 * m_[i] * v_[i].squaredNorm();
        }
        s.cm /= s.m;
        return s;
    };
    const RigidMotion m0 = rim_;
    const Moments s0 = moments(m0.p);
    placeRigidly(m1);
    status_.time += H;
    const Moments s1 = moments(m1.p);
    // Newton on the tyre: ΔP/H = F_rim + m·g; about the moving centre c,
    // ΔL_c/H + v_c × P = M_rim + (x_cm − c) × m·g (all over the step).
    const Vector3d weight(0, 0, -s0.m * p_.gravity);
    const Vector3d F_rim = (s1.P - s0.P) / H - weight;
    const Vector3d v_c = 0.5 * (m0.v + m1.v), P_mid = 0.5 * (s0.P + s1.P);
    const Vector3d arm = 0.5 * ((s0.cm - m0.p) + (s1.cm - m1.p));
    Vector3d M_rim = (s1.L - s0.L) / H + v_c.cross(P_mid) - arm.cross(weight);
    const Vector3d axle = m1.R.col(2);
    M_rim -= M_rim.dot(axle) * axle;
    // The rim's work on the rigid tyre: the change of its kinetic and
    // potential energy.
    rim_work_ += s1.kinetic - s0.kinetic + s0.m * p_.gravity * (s1.cm.z() - s0.cm.z());
    Wrench w;
    w.force = -F_rim;
    w.moment = -M_rim;
    return w;
}

double FeTyre::deckClearance() const {
    double gap = std::numeric_limits<double>::infinity();
    for (int i : mesh_.deck_nodes) gap = std::min(gap, x_[i].z() - p_.deck.height(x_[i].x()));
    return gap;
}

double FeTyre::spinLag() const {
    const Vector3d axle = rim_.R.col(2);
    double L = 0, I = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
        if (is_rim_[i]) continue;
        const Vector3d d = x_[i] - rim_.p;
        const Vector3d r = d - d.dot(axle) * axle;
        L += m_[i] * r.cross(v_[i] - rim_.v).dot(axle);
        I += m_[i] * r.squaredNorm();
    }
    return rim_.w.dot(axle) - L / I;
}

void FeTyre::relaxAtRest(double max_duration) {
    // Mass-proportional damping near the critical value of the tyre's lowest
    // modes (a few hundred rad/s): the fastest way to rest.
    relax_damping_ = 400.0;
    RigidMotion held = rim_;
    held.v.setZero();
    held.w.setZero();
    double t = 0;
    const double t0 = status_.time;
    while (t < max_duration) {
        t += relaxationStep(held);
        const FeTyreEnergies e = energies();
        if (t > 2e-3 && e.kinetic < 1e-10 * std::max(e.strain, 1.0)) break;
    }
    relax_damping_ = 0;
    status_.time = t0;
    for (std::size_t i = 0; i < v_.size(); ++i) {
        v_[i].setZero();
        v_half_[i].setZero();
    }
    evaluateForces(dt_);
}

void FeTyre::inflate() {
    // The stiffness grows as the tyre takes up the pressure (the estimate at
    // the unloaded reference is about 10 % too long for the inflated tyre):
    // inflate at half the step, then estimate again in the inflated state.
    setStepFraction(0.5);
    GasCavityParams g = gas_->params();
    g.initial_pressure = p_.inflation_pressure + p_.ambient_pressure;
    for (int pass = 0; pass < 6; ++pass) {
        const double V0 = gas_->volume(x_);
        relaxAtRest(0.3);
        const double V1 = gas_->volume(x_);
        // Re-charge: the inflation pressure is the pressure of the inflated tyre.
        gas_.emplace(mesh_.inner_quads, mesh_.rim_quads, x_, g);
        if (std::abs(V1 - V0) < 1e-5 * V1) break;
    }
    relaxAtRest(0.3);
    updateStableStep();
}

// The pre-launch relaxations take the steps the launch takes: subcycled
// when the bead region is (the relaxed state is the static equilibrium
// either way, to the relaxation's tolerance).
double FeTyre::relaxationStepLength() const { return split_ ? slow_dt_ : dt_; }

double FeTyre::relaxationStep(const RigidMotion& to) {
    if (!split_) {
        substep(dt_, to);
        return dt_;
    }
    const double h = slow_dt_;
    advanceSubcycled(h, rim_, to);
    return h;
}

double FeTyre::pressTo(double height, double speed) {
    // Clear of the deck: move rigidly down to 1 mm above it first.
    double gap = std::numeric_limits<double>::infinity();
    for (int i : mesh_.deck_nodes) gap = std::min(gap, x_[i].z() - p_.deck.height(x_[i].x()));
    const double free_drop = std::min(gap - 1e-3, rim_.p.z() - height);
    if (free_drop > 0) {
        RigidMotion down = rim_;
        down.p.z() -= free_drop;
        moveRigidly(down);
    }
    RigidMotion m = rim_;
    m.w.setZero();
    const double dz = height - rim_.p.z();
    const double sign = dz < 0 ? -1.0 : 1.0;
    m.v = Vector3d(0, 0, sign * speed);
    // Damped while it moves, so that it stays near equilibrium.
    relax_damping_ = 400.0;
    const double z_end = height;
    while ((rim_.p.z() - z_end) * sign < 0) {
        RigidMotion next = m;
        next.p = rim_.p + Vector3d(0, 0, sign * std::min(speed * relaxationStepLength(), std::abs(z_end - rim_.p.z())));
        relaxationStep(next);
    }
    relax_damping_ = 0;
    RigidMotion held = rim_;
    held.v.setZero();
    prescribeRim(held);
    relaxAtRest(0.3);
    return status_.deck_load;
}

FeTyreEnergies FeTyre::energies() const {
    FeTyreEnergies e;
    for (std::size_t i = 0; i < x_.size(); ++i) {
        if (is_rim_[i]) continue;
        e.kinetic += 0.5 * m_[i] * v_[i].squaredNorm();
        e.kinetic_leapfrog += 0.5 * m_[i] * (v_[i].squaredNorm() - 0.25 * dt_ * dt_ * a_[i].squaredNorm());
        e.gravity += m_[i] * p_.gravity * x_[i].z();
    }
    e.strain = strain_energy_;
    e.gas = gas_->potentialEnergy(status_.volume);
    e.contact = contact_ ? contact_->elasticEnergy() : 0.0;
    e.dissipated = damping_dissipation_ + (contact_ ? contact_->dissipatedEnergy() : 0.0);
    e.rim_work = rim_work_;
    if (rim_contact_) {
        e.contact += rim_contact_->elasticEnergy();
        e.dissipated += rim_contact_->dissipatedEnergy();
        e.rim_work += rim_contact_->rimWork();
    }
    return e;
}

}  // namespace catapult::fe

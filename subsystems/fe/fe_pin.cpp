#include "subsystems/fe/fe_pin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace catapult::fe {
namespace {

using Eigen::Vector3d;

void require(bool ok, const char* attribute, double value, const char* allowed) {
    if (ok) return;
    std::ostringstream m;
    m << "pin: " << attribute << " = " << value << " is not " << allowed;
    throw std::invalid_argument(m.str());
}

const FePinParams& checked(const FePinParams& p) {
    require(p.bar_stiffness > 0 && std::isfinite(p.bar_stiffness), "bar_stiffness", p.bar_stiffness, "> 0");
    require(p.time_step >= 0 && p.time_step < 1e-3, "time_step", p.time_step, "in [0, 1 ms)");
    require(p.step_safety > 0 && p.step_safety <= 1, "step_safety", p.step_safety, "in (0, 1]");
    require(p.hourglass >= 0 && p.hourglass <= 0.5, "hourglass", p.hourglass, "in [0, 0.5]");
    require(p.damping >= 0 && p.damping < 0.5, "damping", p.damping, "in [0, 0.5)");
    require(p.regularisation_length >= 0 && std::isfinite(p.regularisation_length), "regularisation_length",
            p.regularisation_length, ">= 0");
    require(p.removal_steps >= 1, "removal_steps", p.removal_steps, ">= 1");
    return p;
}

constexpr char kHoldX = 1, kHoldY = 2, kHoldZ = 4;

}  // namespace

FePin::FePin(const FePinParams& p) : FePin(p, makePinMesh(p.geometry)) {}

FePin::FePin(const FePinParams& p, PinMesh mesh)
    : p_(checked(p)),
      mesh_(std::move(mesh)),
      material_(p.material),
      block_(mesh_.hexahedra, mesh_.nodes, material_, p.hourglass) {
    section_ = mesh_.section_fraction;
    k_bar_ = p_.bar_stiffness * section_;
    X_ = mesh_.nodes;
    x_ = X_;
    const std::size_t n = X_.size();
    v_.assign(n, Vector3d::Zero());
    a_.assign(n, Vector3d::Zero());
    f_.assign(n, Vector3d::Zero());
    f_prev_.assign(n, Vector3d::Zero());
    fixed_.assign(n, 0);
    grip_.assign(n, 0);
    const char lateral = p_.lateral_free_ends ? 0 : (kHoldY | kHoldZ);
    for (int i : mesh_.deck_end) fixed_[i] = kHoldX | lateral;
    for (int i : mesh_.fitting_end) {
        grip_[i] = 1;
        fixed_[i] |= lateral;
    }
    for (int i : mesh_.symmetry_y) fixed_[i] |= kHoldY;
    for (int i : mesh_.symmetry_z) fixed_[i] |= kHoldZ;

    const int ne = block_.elementCount();
    element_length_.resize(ne);
    for (int e = 0; e < ne; ++e) element_length_[e] = block_.characteristicLength(e, X_);
    scaleMasses(p_.time_step);
    added_tensioning_ = mass_total_ - mass_physical_;

    // Regularisation weights (header), between reference centroids.
    std::vector<Vector3d> centre(ne, Vector3d::Zero());
    for (int e = 0; e < ne; ++e) {
        for (int a : mesh_.hexahedra[e]) centre[e] += X_[a];
        centre[e] /= 8.0;
    }
    neighbours_.resize(ne);
    const double l = p_.regularisation_length;
    for (int e = 0; e < ne; ++e) {
        double sum = 0;
        for (int j = 0; j < ne; ++j) {
            const double r2 = (centre[j] - centre[e]).squaredNorm();
            if (j != e && (l <= 0 || r2 >= l * l)) continue;
            const double w = block_.referenceVolume(j) * (l > 0 ? std::pow(1 - r2 / (l * l), 2) : 1.0);
            neighbours_[e].push_back({j, w});
            sum += w;
        }
        for (auto& nw : neighbours_[e]) nw.second /= sum;
    }
    removal_.assign(ne, 1.0);
    damage_.assign(ne, 0.0);
    eq_reg_.assign(ne, 0.0);
    failed_at_step_.assign(ne, -1);
    evaluate();
}

// Mass scaling to the target step (header): ρₑ raised until
// safety·ζ-factor·Lₑ/cₑ reaches it (Lₑ of the reference shape).
void FePin::scaleMasses(double target) {
    const int ne = block_.elementCount();
    const std::size_t n = X_.size();
    const double modulus = material_.lameLambda() + 2 * material_.shearModulus();
    const double rho = p_.material.density;
    // The viscous stress lowers the critical step by √(1 + ζ²) − ζ.
    const double viscous = std::sqrt(1 + p_.damping * p_.damping) - p_.damping;
    const double reach = p_.step_safety * viscous;  // the step over L/c
    std::vector<double> density(ne, rho), physical(ne, rho);
    dt_unscaled_ = std::numeric_limits<double>::infinity();
    double dt_min = std::numeric_limits<double>::infinity();
    for (int e = 0; e < ne; ++e) {
        const double L = element_length_[e];
        dt_unscaled_ = std::min(dt_unscaled_, L / std::sqrt(modulus / rho));
        if (target > 0) density[e] = std::max(rho, modulus * std::pow(target / (reach * L), 2));
        dt_min = std::min(dt_min, reach * L / std::sqrt(modulus / density[e]));
    }
    m_.assign(n, 0.0);
    block_.accumulateLumpedMasses(density, m_);
    std::vector<double> m_phys(n, 0.0);
    block_.accumulateLumpedMasses(physical, m_phys);
    mass_total_ = mass_physical_ = grip_mass_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mass_total_ += m_[i];
        mass_physical_ += m_phys[i];
        if (grip_[i]) grip_mass_ += m_[i];
    }
    dt_ = dt_min;
    // The grip on the bar: its own frequency √(k_bar/M) must not set the step.
    dt_ = std::min(dt_, p_.step_safety * 2.0 / std::sqrt(k_bar_ / grip_mass_));
}

void FePin::evaluate() {
    const std::size_t n = x_.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (grip_[i]) x_[i].x() = X_[i].x() + u_;
        f_[i].setZero();
    }
    const PlasticForceResult r = block_.computeForces(x_, v_, p_.damping * dt_, f_);
    if (!(r.min_det_F > 0)) {
        std::ostringstream m;
        m << p_.name << ": element " << r.min_det_F_element << " inverted (det F = " << r.min_det_F
          << ") at t = " << status_.time << " s";
        throw std::runtime_error(m.str());
    }
    status_.min_det_F = r.min_det_F;
    elastic_ = r.elastic_energy;
    bar_force_ = release_ramp_ * k_bar_ * (d_ - u_);
    double grip_resistance = 0;
    for (std::size_t i = 0; i < n; ++i) {
        a_[i] = -f_[i] / m_[i];
        if (grip_[i]) grip_resistance += f_[i].x();
        if (fixed_[i] & kHoldX) a_[i].x() = 0;
        if (fixed_[i] & kHoldY) a_[i].y() = 0;
        if (fixed_[i] & kHoldZ) a_[i].z() = 0;
    }
    ug_a_ = (bar_force_ - grip_resistance) / grip_mass_;
    status_.resistance = grip_resistance / section_;
    for (std::size_t i = 0; i < n; ++i)
        if (grip_[i]) a_[i].x() = ug_a_;
}

void FePin::substep(double dt, double d_end) {
    const std::size_t n = x_.size();
    const double u0 = u_, d0 = d_, F0 = bar_force_;
    std::swap(f_prev_, f_);  // evaluate() zeroes f_ before adding
    std::vector<Vector3d>& x = x_;
    // Velocity Verlet: half kick, drift, forces, half kick.
    for (std::size_t i = 0; i < n; ++i) {
        v_[i] += 0.5 * dt * a_[i];
        if (grip_[i]) v_[i].x() = ug_v_ + 0.5 * dt * ug_a_;
        x[i] += dt * v_[i];
    }
    ug_v_ += 0.5 * dt * ug_a_;
    u_ += dt * ug_v_;
    d_ = d_end;
    // Internal work by the trapezoid rule over the drift: ½(f₀ + f₁)·Δx,
    // Δx = dt·v(half step) for every node (the grip's along x).
    std::vector<Vector3d>& dx = dx_;
    dx.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        dx[i] = dt * v_[i];
        if (grip_[i]) dx[i].x() = u_ - u0;
    }
    evaluate();
    for (std::size_t i = 0; i < n; ++i) {
        v_[i] += 0.5 * dt * a_[i];
        internal_work_ += 0.5 * (f_prev_[i] + f_[i]).dot(dx[i]);
    }
    ug_v_ += 0.5 * dt * ug_a_;
    for (std::size_t i = 0; i < n; ++i)
        if (grip_[i]) v_[i].x() = ug_v_;
    work_in_ += 0.5 * (F0 + bar_force_) * (d_ - d0);
    status_.time += dt;
    ++step_count_;
    updateFailure();
}

void FePin::updateFailure() {
    const int ne = block_.elementCount();
    const double eps_m = p_.material.fracture_strain;
    bool newly_gone = false;
    double max_eq = 0, max_ep = 0;
    for (int e = 0; e < ne; ++e) {
        if (removal_[e] <= 0) continue;
        double eq = 0;
        for (const auto& [j, w] : neighbours_[e]) eq += w * block_.equivalentStrain(j);
        eq_reg_[e] = eq;
        damage_[e] = std::max(damage_[e], material_.damage(eq));
        if (failed_at_step_[e] < 0 && eq >= eps_m) {
            failed_at_step_[e] = static_cast<int>(step_count_);
            ++status_.failed_elements;
            if (status_.first_failure_time < 0) status_.first_failure_time = status_.time;
        }
        if (failed_at_step_[e] >= 0) {
            removal_[e] = std::max(0.0, 1.0 - double(step_count_ - failed_at_step_[e]) / p_.removal_steps);
            newly_gone = newly_gone || removal_[e] <= 0;
        }
        block_.setStressScale(e, (1.0 - damage_[e]) * removal_[e]);
        max_eq = std::max(max_eq, eq);
        max_ep = std::max(max_ep, block_.plasticStrain(e));
    }
    status_.max_equivalent_strain = max_eq;
    status_.max_plastic_strain = max_ep;
    if (necking_time_ < 0 && max_ep >= p_.material.uniform_strain) {
        // The necking onset (header): the lighter nodes keep their speeds,
        // the kinetic energy they lose is booked as dissipated.
        double ke0 = 0, ke1 = 0;
        std::vector<double> m_old = m_;
        scaleMasses(p_.necking_time_step);
        for (std::size_t i = 0; i < x_.size(); ++i) {
            ke0 += 0.5 * m_old[i] * v_[i].squaredNorm();
            ke1 += 0.5 * m_[i] * v_[i].squaredNorm();
        }
        released_ += ke0 - ke1;
        necking_time_ = status_.time;
        // The accelerations for the next half kick follow the new masses.
        for (std::size_t i = 0; i < x_.size(); ++i) a_[i] *= m_old[i] / m_[i];
        double grip_old = 0;
        for (std::size_t i = 0; i < x_.size(); ++i)
            if (grip_[i]) grip_old += m_old[i];
        ug_a_ *= grip_old / grip_mass_;
    }
    if (newly_gone && !separated() && !endsJoined()) status_.separation_time = status_.time;
    if (separated() && release_ramp_ > 0) {
        // The bar lets go as the last elements did (header); the energy the
        // ramp takes from the bar, −½·dr·k·s², is booked as released.
        const double s = d_ - u_;
        const double next = std::max(0.0, release_ramp_ - 1.0 / p_.removal_steps);
        released_ += 0.5 * (release_ramp_ - next) * k_bar_ * s * s;
        release_ramp_ = next;
        bar_force_ = release_ramp_ * k_bar_ * s;
    }
    status_.force = bar_force_ / section_;
    status_.grip_displacement = u_;
    status_.elongation = d_;
}

bool FePin::endsJoined() const {
    const std::size_t n = x_.size();
    std::vector<std::vector<int>> node_elements(n);
    for (int e = 0; e < block_.elementCount(); ++e)
        if (removal_[e] > 0)
            for (int a : mesh_.hexahedra[e]) node_elements[a].push_back(e);
    std::vector<char> seen(n, 0);
    std::vector<int> queue(mesh_.deck_end.begin(), mesh_.deck_end.end());
    for (int i : queue) seen[i] = 1;
    for (std::size_t k = 0; k < queue.size(); ++k) {
        const int i = queue[k];
        if (grip_[i]) return true;
        for (int e : node_elements[i])
            for (int a : mesh_.hexahedra[e])
                if (!seen[a]) {
                    seen[a] = 1;
                    queue.push_back(a);
                }
    }
    return false;
}

double FePin::advance(double H, double d1) {
    if (!(H > 0)) return status_.force;
    if (release_ramp_ <= 0) {  // broken and let go: nothing to integrate
        status_.time += H;
        status_.force = 0;
        return 0.0;
    }
    // Equal substeps over what is left of the step, again whenever the
    // step changes (the lighter masses from the necking onset on).
    const double d0 = d_;
    double impulse = 0, done = 0;
    while (H - done > 1e-12 * H) {
        const double dt_now = dt_;
        const int n = std::max(1, static_cast<int>(std::ceil((H - done) / dt_now - 1e-9)));
        const double h = (H - done) / n;
        for (int k = 0; k < n && dt_ == dt_now; ++k) {
            const double F0 = bar_force_;
            done = (k + 1 == n) ? H : done + h;
            substep(h, d0 + (d1 - d0) * done / H);
            impulse += 0.5 * (F0 + bar_force_) * h;
        }
    }
    return impulse / H / section_;
}

double FePin::preload(double force) {
    // Force control: the bar replaced by the constant pull F on the grip,
    // kinetic damping (every velocity zeroed when the kinetic energy has
    // passed a peak) until the grip's resistance balances it.
    const double target = force * section_;
    auto kinetic = [&] {
        double ke = 0;
        for (std::size_t i = 0; i < x_.size(); ++i) ke += 0.5 * m_[i] * v_[i].squaredNorm();
        return ke;
    };
    const int max_steps = 200000;
    double ke_prev = 0;
    int quiet = 0;
    for (int k = 0; k < max_steps; ++k) {
        // The bar force d − u held at the target: d = u + F/k each step.
        d_ = u_ + target / k_bar_;
        const double d_keep = d_;
        substep(dt_, d_keep);
        if (separated() || status_.failed_elements > 0) {
            std::ostringstream m;
            m << p_.name << ": breaks under the preload of " << force << " N";
            throw std::runtime_error(m.str());
        }
        const double ke = kinetic();
        if (ke < ke_prev) {
            for (auto& v : v_) v.setZero();
            ug_v_ = 0;
            ke_prev = 0;
        } else {
            ke_prev = ke;
        }
        double resist = 0;
        for (std::size_t i = 0; i < x_.size(); ++i)
            if (grip_[i]) resist += f_[i].x();
        const bool balanced = std::abs(resist - target) <= 1e-5 * std::max(target, 1.0) && ke <= 1e-7 * elastic_;
        quiet = balanced ? quiet + 1 : 0;
        if (quiet >= 20) break;
        if (k + 1 == max_steps) {
            std::ostringstream m;
            m << p_.name << ": did not come to rest under the preload of " << force << " N";
            throw std::runtime_error(m.str());
        }
    }
    for (auto& v : v_) v.setZero();
    ug_v_ = 0;
    d_ = u_ + target / k_bar_;
    evaluate();
    // Books from here: what is stored counts as work already done.
    internal_work_ = elastic_;
    released_ = 0;
    work_in_ = 0.5 * k_bar_ * (d_ - u_) * (d_ - u_) + elastic_;
    status_.force = bar_force_ / section_;
    status_.elongation = d_;
    status_.grip_displacement = u_;
    return d_;
}

double FePin::totalMass() const {
    double m = 0;
    for (double mi : m_) m += mi;
    return m / section_;
}

FePinEnergies FePin::energies() const {
    FePinEnergies e;
    double ke = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) ke += 0.5 * m_[i] * v_[i].squaredNorm();
    const double s = d_ - u_;
    e.work_in = work_in_ / section_;
    e.bar = 0.5 * release_ramp_ * k_bar_ * s * s / section_;
    e.kinetic = ke / section_;
    e.elastic = elastic_ / section_;
    e.dissipated = (internal_work_ - elastic_ + released_) / section_;
    return e;
}

}  // namespace catapult::fe

#include "subsystems/fe/elastoplastic.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace catapult::fe {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void require(bool ok, const char* attribute, double value, const char* allowed) {
    if (ok) return;
    std::ostringstream m;
    m << "elastic-plastic material: " << attribute << " = " << value << " is not " << allowed;
    throw std::invalid_argument(m.str());
}

// Principal values and axes of a symmetric tensor.
void principal(const Matrix3d& A, Vector3d& values, Matrix3d& axes) {
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
    eig.computeDirect(A);
    values = eig.eigenvalues();
    axes = eig.eigenvectors();
}

Matrix3d fromPrincipal(const Vector3d& values, const Matrix3d& axes) {
    return axes * values.asDiagonal() * axes.transpose();
}

// The values of a tensor on known principal axes.
Vector3d eigenvaluesOf(const Matrix3d& A, const Matrix3d& axes) {
    return (axes.transpose() * A * axes).diagonal();
}

// ln(1 + A) = A − A²/2 + A³/3 − … to A⁶ (Horner).
Matrix3d logOfOnePlus(const Matrix3d& A) {
    const Matrix3d I = Matrix3d::Identity();
    Matrix3d r = I / 6.0;
    for (int k = 5; k >= 1; --k) r = I / double(k) - A * r;
    return A * r;
}

// exp(B) = 1 + B + B²/2 + … to B⁵ (Horner).
Matrix3d expOf(const Matrix3d& B) {
    const Matrix3d I = Matrix3d::Identity();
    Matrix3d r = I;
    for (int k = 5; k >= 1; --k) r = I + B * r / double(k);
    return r;
}

}  // namespace

ElastoPlastic::ElastoPlastic(const ElastoPlasticParams& p) : p_(p) {
    require(p.youngs_modulus > 0, "E", p.youngs_modulus, "> 0");
    require(p.poisson_ratio > -1 && p.poisson_ratio < 0.5, "nu", p.poisson_ratio, "in (-1, 0.5)");
    require(p.yield > 0, "yield", p.yield, "> 0");
    require(p.ultimate > p.yield, "ultimate", p.ultimate, "> the yield strength");
    require(p.uniform_strain > 0 && p.uniform_strain < 1, "uniform_strain", p.uniform_strain, "in (0, 1)");
    require(p.density > 0, "density", p.density, "> 0");
    require(p.fracture_strain > 0 && p.fracture_strain <= 1, "fracture_strain", p.fracture_strain, "in (0, 1]");
    require(p.damage_onset >= 0, "damage_onset", p.damage_onset, ">= 0");
    require(p.damage_at_fracture >= 0 && p.damage_at_fracture < 1, "damage_at_fracture", p.damage_at_fracture,
            "in [0, 1)");
    G_ = p.youngs_modulus / (2 * (1 + p.poisson_ratio));
    bulk_ = p.youngs_modulus / (3 * (1 - 2 * p.poisson_ratio));
    lambda_ = bulk_ - 2.0 * G_ / 3.0;
    // Ludwik's curve through the tensile test's largest load (header).
    const double E = p.youngs_modulus, eu = p.uniform_strain;
    double s_u = p.ultimate * std::exp(eu);
    for (int i = 0; i < 50; ++i) s_u = p.ultimate * std::exp(eu + s_u / E);
    const double slope = s_u / (1.0 - s_u / E);
    const double rise = s_u - p.yield;
    n_ = slope * eu / rise;
    K_ = rise / std::pow(eu, n_);
    if (!(n_ > 0 && n_ <= 1)) {
        std::ostringstream m;
        m << "elastic-plastic material: uniform_strain = " << eu << " with yield = " << p.yield
          << " Pa and ultimate = " << p.ultimate << " Pa needs a hardening exponent n = " << n_
          << ", not in (0, 1] (the load would not peak at the uniform strain): shorten uniform_strain or "
             "widen the gap between yield and ultimate";
        throw std::invalid_argument(m.str());
    }
}

double ElastoPlastic::dilatationalWaveSpeed() const { return std::sqrt((lambda_ + 2 * G_) / p_.density); }

double ElastoPlastic::flowStress(double plastic_strain) const {
    return p_.yield + K_ * std::pow(std::max(plastic_strain, 0.0), n_);
}

double ElastoPlastic::hardeningSlope(double plastic_strain) const {
    if (plastic_strain <= 0) return n_ < 1 ? std::numeric_limits<double>::infinity() : K_;
    return n_ * K_ * std::pow(plastic_strain, n_ - 1);
}

double ElastoPlastic::damage(double eq) const {
    const double onset = p_.damage_onset, m = p_.fracture_strain;
    if (eq <= onset || onset >= m) return 0.0;
    if (eq >= m) return p_.damage_at_fracture;
    return p_.damage_at_fracture * (eq - onset) / (m - onset);
}

Matrix3d ElastoPlastic::kirchhoffStress(const Matrix3d& F, ElastoPlasticPoint& point) const {
    const double J = F.determinant();
    if (!(J > 0)) {
        std::ostringstream m;
        m << "elastic-plastic material: det F = " << J << " is not > 0";
        throw std::domain_error(m.str());
    }
    // Trial: elastic over the step, be = F·Cp⁻¹·Fᵀ, its log strain ½·ln be.
    const Matrix3d be_trial = F * point.Cp_inv * F.transpose();
    const Matrix3d A = be_trial - Matrix3d::Identity();
    // A metal's elastic stretches stay within a fraction of a percent of 1:
    // there ln and exp are their series (tensor form, no eigenvectors; the
    // radial return is a scaling of the deviator, which the series commute
    // with), else the principal axes.
    Matrix3d eps, n;
    Vector3d mu;
    const bool series = A.norm() < ElastoPlastic::kSeriesLimit;
    if (series) {
        eps = 0.5 * logOfOnePlus(A);
    } else {
        principal(be_trial, mu, n);
        eps = fromPrincipal(0.5 * mu.array().log().matrix(), n);
    }
    const double tr = eps.trace();
    const Matrix3d dev = eps - (tr / 3.0) * Matrix3d::Identity();
    const double q_trial = std::sqrt(1.5) * 2.0 * G_ * dev.norm();  // √(3/2)·|2G·dev ε|
    const double ep = point.plastic_strain;
    const double f_ep = flowStress(ep);
    if (q_trial > f_ep) {
        // g(Δγ) = q_trial − 3G·Δγ − σ_f(ε̄p + Δγ): g(0) > 0, g(hi) ≤ 0, convex
        // and decreasing, so Newton from the left stays left of the root and
        // converges monotonically; kept inside the bracket, bisection when it
        // leaves it. The first step is Newton's from Δγ = 0 (σ_f' is
        // infinite at ε̄p = 0: then from hi). One pow per iteration:
        // σ_f' = n·(σ_f − σ_y)/ε̄p.
        double lo = 0.0, hi = (q_trial - f_ep) / (3.0 * G_);
        double dgamma = ep > 0 ? (q_trial - f_ep) / (3.0 * G_ + n_ * (f_ep - p_.yield) / ep) : hi;
        for (int it = 0; it < 100; ++it) {
            const double x = ep + dgamma;
            const double f = flowStress(x);
            const double g = q_trial - 3.0 * G_ * dgamma - f;
            if (std::abs(g) <= 1e-13 * q_trial) break;
            (g > 0 ? lo : hi) = dgamma;
            const double slope = x > 0 ? n_ * (f - p_.yield) / x : std::numeric_limits<double>::infinity();
            const double next = dgamma + g / (3.0 * G_ + slope);
            dgamma = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
            if (hi - lo <= 1e-16 * (1.0 + ep)) break;
        }
        // Radial return of the deviatoric log strain: |dev ε| shrinks by 3G·Δγ/q_trial.
        const double scale = 1.0 - 3.0 * G_ * dgamma / q_trial;
        eps = (tr / 3.0) * Matrix3d::Identity() + scale * dev;
        point.plastic_strain = ep + dgamma;
        const Matrix3d be = series ? expOf(2.0 * eps) : fromPrincipal((2.0 * eigenvaluesOf(eps, n)).array().exp().matrix(), n);
        const Matrix3d F_inv = F.inverse();
        point.Cp_inv = F_inv * be * F_inv.transpose();
    }
    return lambda_ * tr * Matrix3d::Identity() + 2.0 * G_ * eps;
}

double ElastoPlastic::equivalentStrain(const Matrix3d& e, double nu) {
    const double d01 = e(0, 0) - e(1, 1), d02 = e(0, 0) - e(2, 2), d12 = e(1, 1) - e(2, 2);
    const double s01 = 0.5 * (e(0, 1) + e(1, 0)), s02 = 0.5 * (e(0, 2) + e(2, 0)), s12 = 0.5 * (e(1, 2) + e(2, 1));
    const double sum = 0.5 * (d01 * d01 + d02 * d02 + d12 * d12) + 3.0 * (s01 * s01 + s02 * s02 + s12 * s12);
    return std::sqrt(sum) / (1.0 + nu);
}

double ElastoPlastic::equivalentLogStrain(const Matrix3d& F, double nu) {
    Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
    eig.computeDirect(F * F.transpose(), Eigen::EigenvaluesOnly);
    const Vector3d e = 0.5 * eig.eigenvalues().array().log().matrix();
    const double d01 = e(0) - e(1), d02 = e(0) - e(2), d12 = e(1) - e(2);
    return std::sqrt(0.5 * (d01 * d01 + d02 * d02 + d12 * d12)) / (1.0 + nu);
}

Matrix3d ElastoPlastic::logarithmicStrain(const Matrix3d& F) {
    Vector3d mu;
    Matrix3d n;
    principal(F * F.transpose(), mu, n);
    return fromPrincipal(0.5 * mu.array().log().matrix(), n);
}

}  // namespace catapult::fe

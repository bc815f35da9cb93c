#pragma once
/// Compressible Mooney–Rivlin rubber (Eq. 23 as read in seed/notes.md), the
/// tyre's tread and carcass rubber in the explicit FE engine. SI units: stress
/// and energy density in Pa (= J/m³ of reference volume), density in kg/m³.
///
/// Strain energy per unit reference volume, with I, II, III the invariants of
/// the right Cauchy–Green tensor C = FᵀF (not of the Green–Lagrange strain, as
/// the extracted paper says):
///   W = A·(I − 3) + B·(II − 3) + C·(III⁻² − 1) + D·(III − 1)²
///   I = tr C,  II = ½[(tr C)² − tr(C²)] = tr(cof C),  III = det C = J²
///   C = ½A + B,  D = [A(5ν − 2) + B(11ν − 5)] / [2(1 − 2ν)]
/// Second Piola–Kirchhoff stress, from ∂I/∂C = 1, ∂II/∂C = I·1 − C,
/// ∂III/∂C = III·C⁻¹ = cof C:
///   S = 2∂W/∂C = 2A·1 + 2B·(I·1 − C) + [−4C·III⁻³ + 4D·(III − 1)]·cof C
/// At C = 1: S = 2A + 4B − 4C = 0, so the reference state is stress free.
/// First Piola–Kirchhoff P = F·S, Cauchy σ = F·S·Fᵀ / J, J = det F.
///
/// Small-strain limit (C = 1 + 2E, linearised):
///   S ≈ λ·tr(E)·1 + 2G·E,  G = 2(A + B),  λ = 8A + 20B + 8D = 2Gν/(1 − 2ν)
/// so the bulk modulus of this W is exactly K = λ + 2G/3 = 2G(1 + ν)/(3(1 − 2ν)),
/// the value of linear elasticity for the same G and ν (no correction needed).
///
/// D < 0 for ν below 0.40–0.45 (0.42 for the defaults); W is then unbounded
/// below for large dilatation (W → −∞ as III → ∞). Rubber has ν ≥ 0.49, where
/// D > 0; smaller ν are accepted for tests and studies of small strain.

#include <Eigen/Core>

namespace catapult::fe {

/// Parameters of Eq. 23. Defaults: our tread rubber (shared/reference/parameters.md),
/// shear modulus 2(A + B) = 2 MPa.
struct MooneyRivlinParams {
    double A = 0.8e6;        ///< Mooney–Rivlin A (C10), Pa; A + B > 0
    double B = 0.2e6;        ///< Mooney–Rivlin B (C01), Pa; A + B > 0
    double nu = 0.49;        ///< Poisson's ratio at small strain, 0 ≤ ν < 0.5
    double density = 1150;   ///< mass density, kg/m³, > 0
};

/// Compressible Mooney–Rivlin hyperelastic law. Immutable value class; all
/// stress functions are pure and thread safe.
class MooneyRivlin final {
public:
    /// Throws std::invalid_argument naming the parameter and the allowed range
    /// unless A + B > 0, 0 ≤ ν < 0.5 and density > 0.
    explicit MooneyRivlin(const MooneyRivlinParams& p = MooneyRivlinParams{});

    const MooneyRivlinParams& params() const { return p_; }
    /// Volumetric coefficient C = ½A + B of Eq. 23, Pa.
    double coefficientC() const { return c_; }
    /// Volumetric coefficient D = [A(5ν − 2) + B(11ν − 5)] / [2(1 − 2ν)] of Eq. 23, Pa.
    double coefficientD() const { return d_; }

    /// Strain energy density W(C) per unit reference volume, J/m³. C must be
    /// symmetric positive definite (det C > 0).
    double energyDensity(const Eigen::Matrix3d& C) const;
    /// Second Piola–Kirchhoff stress S = 2∂W/∂C, Pa.
    Eigen::Matrix3d secondPiolaKirchhoff(const Eigen::Matrix3d& C) const;
    /// W and S in one pass (the FE kernel's call): returns W (J/m³), writes S (Pa).
    double energyAndStress(const Eigen::Matrix3d& C, Eigen::Matrix3d& S) const;
    /// First Piola–Kirchhoff stress P = F·S(FᵀF), Pa (force per reference area).
    Eigen::Matrix3d firstPiolaKirchhoff(const Eigen::Matrix3d& F) const;
    /// Cauchy (true) stress σ = F·S·Fᵀ / det F, Pa. Requires det F > 0.
    Eigen::Matrix3d cauchyStress(const Eigen::Matrix3d& F) const;

    /// Small-strain shear modulus G = 2(A + B), Pa.
    double shearModulus() const { return g_; }
    /// Small-strain bulk modulus K = 2G(1 + ν)/(3(1 − 2ν)), Pa (exact limit of W).
    double bulkModulus() const { return k_; }
    /// Small-strain Lamé λ = K − 2G/3, Pa.
    double lameLambda() const { return k_ - 2.0 * g_ / 3.0; }
    /// Small-strain Young's modulus E = 2G(1 + ν), Pa.
    double youngsModulus() const { return 2.0 * g_ * (1.0 + p_.nu); }
    /// Mass density ρ, kg/m³.
    double density() const { return p_.density; }
    /// Dilatational wave speed c = √((K + 4G/3)/ρ), m/s: the sound speed of the
    /// stable explicit step Δt = L/c (Eq. 5).
    double dilatationalWaveSpeed() const { return wave_speed_; }

private:
    MooneyRivlinParams p_;
    double c_;           // C of Eq. 23, Pa
    double d_;           // D of Eq. 23, Pa
    double g_;           // G, Pa
    double k_;           // K, Pa
    double wave_speed_;  // c, m/s
};

}  // namespace catapult::fe

#pragma once
/// Elastic–plastic metal at finite strain for the FE release element (the
/// holdback's breaking pin): von Mises yield with isotropic hardening, the
/// equivalent total strain of Eq. 26 for its failure.
///
/// Kinematics: multiplicative split F = Fe·Fp; the elastic left
/// Cauchy–Green tensor be = F·Cp⁻¹·Fᵀ, its principal logarithmic strains
/// εᵢ = ½·ln(λᵢ²) (Hencky). Elasticity is isotropic and linear in them:
///   τᵢ = λ·(ε₁ + ε₂ + ε₃) + 2G·εᵢ      (Kirchhoff stress, principal)
/// Yield: q = √(3/2)·|dev τ| ≤ σ_f(ε̄p) with the flow stress
///   σ_f(ε̄p) = min(σ_y + H·ε̄p, σ_u)    (linear hardening capped at the ultimate)
/// Return mapping (Simo, Computational Inelasticity, ch. 9): the trial state
/// elastic; if q_trial > σ_f, the plastic increment Δγ solves
///   q_trial − 3G·Δγ = σ_f(ε̄p + Δγ)
/// (closed form while on the hardening line or on the cap), the deviatoric
/// log strains are scaled back radially, ε̄p += Δγ and Cp⁻¹ = F⁻¹·be·F⁻ᵀ is
/// stored. In uniaxial tension this gives τ = σ_f(ε̄p) exactly and the
/// elastic slope E in log strain; unloading is elastic.
///
/// Eq. 26 as notes.md reads it: the von Mises equivalent of a strain tensor
/// (tensor shear components), scaled by 1/(1 + ν),
///   ε_eq = [½(ε₁₁−ε₂₂)² + ½(ε₁₁−ε₃₃)² + ½(ε₂₂−ε₃₃)² + 3(ε₁₂² + ε₁₃² + ε₂₃²)]^½ / (1 + ν),
/// so that an elastic bar in uniaxial stress has ε_eq = ε₁₁. The strain used
/// is the total logarithmic strain ½·ln(F·Fᵀ) (finite strain; for small
/// strains it is the engineering strain).
///
/// SI units: Pa, strains dimensionless.
#include <Eigen/Core>

namespace catapult::fe {

struct ElastoPlasticParams {
    double youngs_modulus = 205e9;  ///< E, Pa (> 0)
    double poisson_ratio = 0.29;    ///< ν, in (−1, 0.5)
    double yield = 450e6;           ///< σ_y, Pa (> 0)
    double ultimate = 585e6;        ///< σ_u, Pa (≥ σ_y)
    double hardening = 450e6;       ///< H, dσ_f/dε̄p on the hardening line, Pa (≥ 0)
    double density = 7850;          ///< ρ, kg/m³ (> 0)
    double fracture_strain = 0.30;  ///< ε_m of Eq. 26, in (0, 1]
};

/// The history of one material point.
struct ElastoPlasticPoint {
    Eigen::Matrix3d Cp_inv = Eigen::Matrix3d::Identity();  ///< Cp⁻¹ = (Fpᵀ·Fp)⁻¹
    double plastic_strain = 0;                             ///< ε̄p, accumulated
};

class ElastoPlastic final {
public:
    /// Throws std::invalid_argument naming the attribute (E, nu, yield,
    /// ultimate, hardening, density, fracture_strain) that is out of range.
    explicit ElastoPlastic(const ElastoPlasticParams& p);

    const ElastoPlasticParams& params() const { return p_; }
    double shearModulus() const { return G_; }
    double bulkModulus() const { return K_; }
    double lameLambda() const { return lambda_; }
    /// √((λ + 2G)/ρ), m/s: the dilatational wave speed (elastic; for Eq. 5).
    double dilatationalWaveSpeed() const;

    /// σ_f(ε̄p), Pa.
    double flowStress(double plastic_strain) const;

    /// The Kirchhoff stress τ = J·σ at deformation gradient F, the point's
    /// history updated by the return mapping (call once per step). Throws
    /// std::domain_error if det F ≤ 0.
    Eigen::Matrix3d kirchhoffStress(const Eigen::Matrix3d& F, ElastoPlasticPoint& point) const;

    /// Eq. 26 of a (symmetric) strain tensor with Poisson's ratio ν.
    static double equivalentStrain(const Eigen::Matrix3d& strain, double nu);
    /// The total logarithmic strain ½·ln(F·Fᵀ) (spatial Hencky strain).
    static Eigen::Matrix3d logarithmicStrain(const Eigen::Matrix3d& F);

private:
    ElastoPlasticParams p_;
    double G_ = 0, K_ = 0, lambda_ = 0;
};

}  // namespace catapult::fe

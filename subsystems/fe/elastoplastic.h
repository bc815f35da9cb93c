#pragma once
/// Elastic–plastic metal at finite strain for the FE release element (the
/// holdback's breaking pin): von Mises yield with isotropic hardening, the
/// equivalent total strain of Eq. 26 for its failure.
///
/// Kinematics: multiplicative split F = Fe·Fp; the elastic left
/// Cauchy–Green tensor be = F·Cp⁻¹·Fᵀ, its principal logarithmic strains
/// εᵢ = ½·ln(λᵢ²) (Hencky). Elasticity is isotropic and linear in them:
///   τᵢ = λ·(ε₁ + ε₂ + ε₃) + 2G·εᵢ      (Kirchhoff stress, principal)
/// Yield: q = √(3/2)·|dev τ| ≤ σ_f(ε̄p), the flow stress (true stress) of
/// Ludwik's hardening curve
///   σ_f(ε̄p) = σ_y + K·ε̄p^n,
/// whose K and n are fitted to what a tensile test gives: the yield strength
/// σ_y, the tensile strength σ_u (the largest engineering stress F/A₀) and
/// the uniform strain ε_u (the plastic log strain at that largest load,
/// where the bar starts to neck). In uniaxial tension F/A₀ = τ·exp(−ε),
/// ε = ε̄p + τ/E, so the largest load (Considère) is where
///   σ_f' = σ_f/(1 − σ_f/E)   and   σ_f·exp(−ε_u − σ_f/E) = σ_u;
/// the second gives σ_fu = σ_f(ε_u) (a fixed point, converged to round-off),
/// the first with Ludwik's form n = σ_f'(ε_u)·ε_u/(σ_fu − σ_y) and
/// K = (σ_fu − σ_y)/ε_u^n. n must lie in (0, 1] (a concave curve, so that
/// the load has one maximum, at ε_u): a uniform strain too long for the
/// strength ratio is refused. A material data sheet's yield and tensile
/// strengths are engineering values, and this reading keeps them: a pin of
/// neck area A breaks in a slow pull after its load has peaked at σ_u·A.
/// Return mapping (Simo, Computational Inelasticity, ch. 9): the trial state
/// elastic; if q_trial > σ_f, the plastic increment Δγ solves
///   q_trial − 3G·Δγ = σ_f(ε̄p + Δγ)
/// (bracketed Newton: the left side minus the right is convex and
/// decreasing in Δγ), the deviatoric log strains are scaled back radially,
/// ε̄p += Δγ and Cp⁻¹ = F⁻¹·be·F⁻ᵀ is stored. In uniaxial tension this gives
/// τ = σ_f(ε̄p) and the elastic slope E in log strain; unloading is elastic.
///
/// Isotropic damage (the seed's "isotropic damage law added to the basic
/// elastic–plastic formulation"): the stress of a point is scaled by 1 − D,
/// D a function of the largest equivalent strain ε_eq (Eq. 26) it has seen,
///   D = D_m·(ε_eq − ε_d)/(ε_m − ε_d)   between the onset ε_d and ε_m,
/// 0 below the onset and D_m (the damage at fracture) from ε_m on, where the
/// element fails and is removed by its owner. With ε_d ≥ ε_m there is no
/// damage before fracture. The material gives D; applying it (and where the
/// ε_eq comes from: the element's own, or averaged over a length to
/// regularise localisation) is the element block's and its owner's.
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
    double ultimate = 585e6;        ///< σ_u, the tensile strength (largest engineering stress), Pa (> σ_y)
    double uniform_strain = 0.12;   ///< ε_u, plastic log strain at the largest load, in (0, 1)
    double density = 7850;          ///< ρ, kg/m³ (> 0)
    double fracture_strain = 0.30;  ///< ε_m of Eq. 26, in (0, 1]
    double damage_onset = 0.20;     ///< ε_d, equivalent strain where damage starts (≥ 0)
    double damage_at_fracture = 0.20;  ///< D_m, damage at ε_m, in [0, 1)
};

/// The history of one material point.
struct ElastoPlasticPoint {
    Eigen::Matrix3d Cp_inv = Eigen::Matrix3d::Identity();  ///< Cp⁻¹ = (Fpᵀ·Fp)⁻¹
    double plastic_strain = 0;                             ///< ε̄p, accumulated
};

class ElastoPlastic final {
public:
    /// Throws std::invalid_argument naming the attribute (E, nu, yield,
    /// ultimate, uniform_strain, density, fracture_strain, damage_onset,
    /// damage_at_fracture) that is out of range, or that together make no
    /// hardening curve.
    explicit ElastoPlastic(const ElastoPlasticParams& p);

    /// Below this |bₑ − 1| (Frobenius) kirchhoffStress takes ln and exp of the
    /// elastic stretch by their series: their truncation, |A|⁷/7 and
    /// |2ε|⁶/720, stays under 2e-13.
    static constexpr double kSeriesLimit = 0.02;

    const ElastoPlasticParams& params() const { return p_; }
    double shearModulus() const { return G_; }
    double bulkModulus() const { return bulk_; }
    double lameLambda() const { return lambda_; }
    /// √((λ + 2G)/ρ), m/s: the dilatational wave speed (elastic; for Eq. 5).
    double dilatationalWaveSpeed() const;

    /// σ_f(ε̄p), Pa.
    double flowStress(double plastic_strain) const;
    /// dσ_f/dε̄p, Pa (infinite at ε̄p = 0 for n < 1).
    double hardeningSlope(double plastic_strain) const;
    /// Ludwik's K (Pa) and n of the fitted curve.
    double hardeningCoefficient() const { return K_; }
    double hardeningExponent() const { return n_; }
    /// D(ε_eq) of the damage law, in [0, D_m].
    double damage(double equivalent_strain) const;

    /// The Kirchhoff stress τ = J·σ at deformation gradient F, the point's
    /// history updated by the return mapping (call once per step). Throws
    /// std::domain_error if det F ≤ 0.
    Eigen::Matrix3d kirchhoffStress(const Eigen::Matrix3d& F, ElastoPlasticPoint& point) const;

    /// Eq. 26 of a (symmetric) strain tensor with Poisson's ratio ν.
    static double equivalentStrain(const Eigen::Matrix3d& strain, double nu);
    /// The total logarithmic strain ½·ln(F·Fᵀ) (spatial Hencky strain).
    static Eigen::Matrix3d logarithmicStrain(const Eigen::Matrix3d& F);
    /// Eq. 26 of the total logarithmic strain of F: an invariant, so from the
    /// principal stretches alone, √(½Σᵢ<ⱼ(εᵢ − εⱼ)²)/(1 + ν) with εᵢ = ½·ln μᵢ,
    /// μᵢ the eigenvalues of F·Fᵀ (no eigenvectors: half the work of
    /// equivalentStrain(logarithmicStrain(F), ν)).
    static double equivalentLogStrain(const Eigen::Matrix3d& F, double nu);

private:
    ElastoPlasticParams p_;
    double G_ = 0, bulk_ = 0, lambda_ = 0;
    double K_ = 0, n_ = 1;  // Ludwik's coefficient and exponent
};

}  // namespace catapult::fe

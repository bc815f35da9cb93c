#pragma once
/// 8-node hexahedra of an elastic–plastic metal (ElastoPlastic) for the
/// holdback's breaking pin: total Lagrangian, one-point integration with an
/// objective stiffness-form hourglass control, the per-element plastic
/// history, Eq. 26 equivalent strain for the caller's failure check, and a
/// per-element stress scale for damage and element elimination. Node
/// numbering, mean gradients and the det F report follow hex8.h; as there, a
/// block is arrays (no object per element). SI units: m, N, J, kg, s, Pa.
///
/// Kinematics. F = Σₐ xₐ ⊗ Bₐ at the element centre with the
/// Flanagan–Belytschko mean gradients Bₐ = (1/V₀)∫∇₀Nₐ dV₀ (exact for any
/// hexahedron, so a distorted mesh passes the patch test). The material point
/// gives the Kirchhoff stress τ (ElastoPlastic::kirchhoffStress, its history
/// updated by the return mapping), the first Piola stress is P = τ·F⁻ᵀ and the
/// nodal forces fₐ = V₀·P·Bₐ + (hourglass). F is evaluated as 1 + Σₐ uₐ ⊗ Bₐ
/// with the displacements uₐ of the nodes relative to node 0 (Σₐ Xₐ ⊗ Bₐ = 1),
/// so that its round-off scales with the strain and not with 1 or with the
/// element's distance from the origin: a steel's elastic strains are 1e-3.
///
/// Hourglass control (stiffness form, objective). Mode amplitudes
///   q_α = Σₐ γ_αa·xₐ,  γ_αa = ⅛[h_αa − (Σ_b h_αb·X_b)·Bₐ]
/// (h_α = ξη, ηζ, ζξ, ξηζ at the nodes; γ_α vanishes on every linear field),
/// pulled back to the reference, Q_α = F⁻¹·q_α (unchanged by a rigid rotation
/// x → R·x), with the energy and its exact derivative
///   U_hg = ½·c_e·Σ_α |Q_α|²,
///   fₐ += −(Σ_α w_α ⊗ Q_α)·Bₐ + Σ_α γ_αa·w_α,   w_α = F⁻ᵀ·c_e·Q_α,
///   c_e = κ·(λ + 2G)·V₀/ℓ_e²,  ℓ_e = 1/√(2·Σₐ|Bₐ|²)
/// (N/m; κ the hourglass coefficient, ℓ_e the reference characteristic
/// length, i.e. characteristicLength(e, X)). Why this ℓ_e and κ ≤ 1:
///  * Parallelepiped, lumped masses ρV₀/8: γ_αa = ⅛h_αa, so Σₐγ_αa·γ_βa = δ_αβ/8
///    and the hourglass modes are orthogonal to the uniform-strain modes (in
///    mass and stiffness). Each mode's stiffness is c_e/8 and its frequency
///    ω_hg² = (c_e/8)/(ρV₀/8) = κ·c²/ℓ_e², c = √((λ + 2G)/ρ). The uniform-strain
///    modes are bounded by Flanagan–Belytschko's ω_b = 2c/ℓ_e (the bound behind
///    the caller's step ℓ_e/c), a stiffness ω_b²·ρV₀/8 = (λ + 2G)·V₀/(2ℓ_e²).
///    So the hourglass stiffness is κ/4 of the element's dilatational
///    stiffness (1/80 at κ = 0.05) and ω_hg = (√κ/2)·ω_b (0.11·ω_b): the
///    highest frequency, max(ω_uniform, ω_hg), stays within the bound for
///    any κ < 4, and κ ≤ 1 keeps ω_hg ≤ ω_b/2.
///  * Deformed: Q = F⁻¹q makes the stiffness in the current configuration
///    scale as |F⁻¹|², as the bound (2c/L)² does with the current L, so the
///    ratio is kept (e.g. uniform compression by s: both grow as 1/s²).
///  * Distorted: the modes couple and Weyl's inequality, ω_max² ≤ ω_uniform² +
///    ω_hg², allows a rise; with ω_hg near (√κ/2)·ω_b it is at most a factor
///    √(1 + κ/4) (1.006 at κ = 0.05). Measured, critical step 2/ω_max of the
///    lumped, linearised mesh over L/c (L the smallest characteristic length;
///    test StableStepIsBelowCriticalStepOfLumpedMesh; κ = 0 / 0.05 / 1):
///      one cube                    1.285 / 1.285 / 1.285
///      one distorted element       1.267 / 1.267 / 1.265
///      one brick 4:2:1             1.110 / 1.110 / 1.110
///      row of 4 cubes              1.406 / 1.406 / 1.399
///      distorted 3×3×2 flat block  1.216 / 1.216 / 1.215
///    (the same to 1e-3 at an elastically strained state): the default κ
///    changes the critical step by < 0.02 %, κ = 1 by < 0.6 %.
///  The price of a stiffness form: for a steel cube of edge h, c_e = 0.20·E·h
///  is 13 % of the elastic bending stiffness that hex8.h's brick energy gives
///  its bending modes, (4/3)·E/(1 − ν²)·h, so coarse meshes are soft in
///  elastic bending; in the plastic range, where the
///  material's tangent falls to the hardening modulus, the hourglass modes stay
///  elastic and are stiffer than the material. The pin is loaded in tension.
///
/// Viscous stress (optional damping, β ≥ 0 in s):
///   σ_v = β·(λ·tr(D)·1 + 2G·D),  D = sym(Ḟ·F⁻¹),  Ḟ = Σₐ vₐ ⊗ Bₐ,
/// added as the Kirchhoff stress J·σ_v (objective: zero for rigid motion,
/// power V₀·J·σ_v : D ≥ 0). It does not act on the hourglass modes.
///
/// Energy. The Hencky elastic energy of the elastic log strains εₑ = ½·ln(bₑ),
/// W = ½λ·(tr εₑ)² + G·εₑ:εₑ, recovered exactly from τ = λ·tr(εₑ)·1 + 2G·εₑ as
/// W = [τ:τ − λ/(3λ + 2G)·(tr τ)²]/(4G) (no second eigen-decomposition; the
/// test checks it against bₑ = F·Cp⁻¹·Fᵀ of the updated point). In the elastic
/// range the forces are the exact gradient of Σₑ sₑ·(V₀·W + U_hg).
///
/// Stress scale sₑ ∈ [0, 1] (set by the caller for damage and the gradual
/// elimination of a failed element): the element's whole force — stress,
/// viscosity and hourglass — and its energies are multiplied by it. sₑ = 0
/// eliminates the element: no force, no history update, no inversion check
/// (it may fold freely), its equivalent strain and stress keep their last
/// values. Its mass stays (masses are the caller's, accumulateLumpedMasses).
///
/// Inversion. Each evaluation reports the smallest det F of the live
/// elements over their eight corners and the centre (hex8.h: a corner can
/// invert while the centre looks healthy) and its element; the caller stops
/// or eliminates. A live element whose centre det F ≤ 0 cannot be evaluated
/// (the material needs det F > 0): computeForces throws std::domain_error
/// naming it, the forces and histories of that call then partly updated.
///
/// Evaluation. computeForces runs the SIMD kernels of the target in use
/// (plastic_hex8_kernel.h: W elements in lockstep, the metal's small elastic
/// stretches by their series, Eq. 26 from Jacobi rotations); the few elements
/// they cannot take, an elastic stretch of more than about 1 % or an
/// inversion, go to computeForcesScalar's element-by-element path, the tests'
/// reference (they agree to 3e-12 of the forces: test_plastic_hex8_kernel).
///
/// Cost, by measurement (bench_fe BM_PlasticHex8Forces: 320 distorted 2 mm
/// elements loaded plastically at every evaluation; ns per element, medians
/// of 3 repetitions, AMD EPYC with AVX-512, 2 cores; CATAPULT_SIMD forcing
/// the narrower targets): plastic loading 123 on avx512, 219 on avx2, 483 on
/// sse2; the same with the viscous stress 130, 223, 527; elastic (no return
/// mapping) 52, 92, 187. The scalar path took 650, 695 and 396: there the
/// material dominated (ElastoPlastic::kirchhoffStress and Eq. 26's
/// eigenvalues by Eigen's closed form, with the library's pow, atan2, sincos
/// and log).
#include "subsystems/fe/elastoplastic.h"
#include "subsystems/fe/kernels.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <vector>

namespace catapult::fe {

/// What one force evaluation returns besides the forces (live elements only).
struct PlasticForceResult {
    double elastic_energy = 0.0;    ///< Σₑ sₑ·(V₀·W_Hencky + U_hg), J (hourglass included)
    double hourglass_energy = 0.0;  ///< Σₑ sₑ·U_hg, J
    double min_det_F = std::numeric_limits<double>::infinity();  ///< smallest det F (corners and centre)
    int min_det_F_element = -1;              ///< its element; −1 if no element is live
    double max_equivalent_strain = 0.0;      ///< largest Eq. 26 equivalent total strain
    int max_equivalent_strain_element = -1;  ///< its element; −1 if no element is live
};

/// A block of one-point hexahedra of one elastic–plastic material, owning
/// each element's history. Parameters:
///   hourglass κ | dimensionless | default 0.05 | [0, 1] | hourglass stiffness
///     c_e = κ·(λ + 2G)·V₀/ℓ_e² (header comment); 0 disables the control.
class PlasticHex8Block final {
public:
    /// Builds the block from the reference node positions X (m) of the whole
    /// node array. Throws std::invalid_argument, naming the element, for a node
    /// index outside X or an inverted or degenerate element: det(∂X/∂ξ) at every
    /// corner and 2×2×2 Gauss point must be > 1e-6·(ℓ/2)³, ℓ the element's
    /// longest edge (Hex8Block's rule); and for κ outside [0, 1].
    PlasticHex8Block(std::vector<std::array<int, 8>> connectivity, const std::vector<Eigen::Vector3d>& X,
                     const ElastoPlastic& material, double hourglass = 0.05);

    int elementCount() const { return static_cast<int>(conn_.size()); }
    int nodeCount() const { return node_count_; }
    const std::vector<std::array<int, 8>>& connectivity() const { return conn_; }
    const ElastoPlastic& material() const { return material_; }
    /// The hourglass coefficient κ (dimensionless).
    double hourglassCoefficient() const { return hourglass_; }
    /// Reference volume V₀ of element e, m³.
    double referenceVolume(int e) const { return data_[e].vol; }
    /// Hourglass stiffness c_e = κ·(λ + 2G)·V₀/ℓ_e² of element e, N/m.
    double hourglassStiffness(int e) const { return data_[e].c_hg; }

    /// Adds the internal and viscous forces (N) at positions x (m) and node
    /// velocities v (m/s) into f_int (M·a = f_ext − f_int), all of
    /// nodeCount() entries (v is read only if beta > 0 and may then be empty);
    /// beta in s, ≥ 0. Advances each live element's plastic history once: call
    /// exactly once per explicit step. Does not allocate. Throws
    /// std::invalid_argument on a size mismatch or beta < 0, std::domain_error
    /// for a live element with det F ≤ 0 at its centre (header comment).
    PlasticForceResult computeForces(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v,
                                     double beta, std::vector<Eigen::Vector3d>& f_int);
    /// The same, element by element on Eigen (the material's own
    /// kirchhoffStress and equivalentLogStrain): the reference the tests hold
    /// the SIMD kernels of computeForces to, and its path for the elements the
    /// kernels leave to it (plastic_hex8_kernel.h).
    PlasticForceResult computeForcesScalar(const std::vector<Eigen::Vector3d>& x,
                                           const std::vector<Eigen::Vector3d>& v, double beta,
                                           std::vector<Eigen::Vector3d>& f_int);
    /// Elements the last computeForces left to the scalar path (live, with an
    /// elastic stretch beyond the series or det F ≤ 0 at the centre).
    int scalarFallbacks() const { return fallbacks_; }

    /// Sets the stress scale sₑ ∈ [0, 1] of element e (1 initially; 0
    /// eliminates). Throws std::invalid_argument for e or s out of range.
    void setStressScale(int e, double s);
    double stressScale(int e) const { return scale_[e]; }
    /// Eq. 26 equivalent strain of the total log strain ½·ln(F·Fᵀ) of element e
    /// at its last evaluation (0 before the first).
    double equivalentStrain(int e) const { return eq_strain_[e]; }
    /// Accumulated equivalent plastic strain ε̄p of element e.
    double plasticStrain(int e) const { return points_[e].plastic_strain; }
    /// The material's Cauchy stress σ = τ/J of element e at its last evaluation
    /// (Pa; unscaled, without the viscous stress: the element carries sₑ·σ).
    const Eigen::Matrix3d& cauchyStress(int e) const { return cauchy_[e]; }
    /// The material history of element e.
    const ElastoPlasticPoint& history(int e) const { return points_[e]; }

    /// Adds the row-sum lumped masses mₐ = ρₑ·∫Nₐ dV₀ (kg) into m (nodeCount()
    /// entries) for one density ρₑ per element (kg/m³, > 0; per element so that
    /// the caller can mass-scale element by element). Throws
    /// std::invalid_argument on a size mismatch or a density ≤ 0.
    void accumulateLumpedMasses(const std::vector<double>& density_per_element, std::vector<double>& m) const;

    /// Characteristic length of element e at positions x (m), as Hex8Block:
    /// L = 1/√(2·Σₐ|bₐ|²), bₐ = (1/v)∫∇ₓNₐ dv the current mean gradients. The
    /// caller's stable step is L/c, c = √((λ + 2G)/ρₑ).
    double characteristicLength(int e, const std::vector<Eigen::Vector3d>& x) const;
    /// Mean deformation gradient of element e, F = Σₐ xₐ ⊗ Bₐ (the element's F).
    Eigen::Matrix3d meanDeformationGradient(int e, const std::vector<Eigen::Vector3d>& x) const;

private:
    // Everything of an element that depends on the reference alone.
    struct ElementData {
        std::array<Eigen::Vector3d, 8> X_rel;  // Xₐ − X₀, the reference relative to node 0
        std::array<Eigen::Vector3d, 8> B;      // Bₐ = (1/V₀)∫∇₀Nₐ dV₀
        std::array<Eigen::Vector3d, 4> h;  // h_α = ⅛Σ_b h_αb·X_b (γ_αa = ⅛h_αa − h_α·Bₐ)
        std::array<double, 8> inv_corner_det0;  // 1/(triple product of the edges at corner a) in the reference
        std::array<double, 8> node_volume;      // ∫Nₐ dV₀
        double vol;   // V₀
        double c_hg;  // c_e
    };
    void checkSize(std::size_t size, std::size_t expected, const char* what) const;
    void checkForceArguments(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v,
                             double beta, const std::vector<Eigen::Vector3d>& f_int) const;
    // Element e's share of computeForces, added into f_int and r.
    void evaluateElement(int e, const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v,
                         double beta, std::vector<Eigen::Vector3d>& f_int, PlasticForceResult& r);

    std::vector<std::array<int, 8>> conn_;
    ElastoPlastic material_;
    double hourglass_;
    int node_count_;
    std::vector<ElementData> data_;
    // History, one per element.
    std::vector<ElastoPlasticPoint> points_;
    std::vector<double> eq_strain_;
    std::vector<double> scale_;
    std::vector<Eigen::Matrix3d> cauchy_;
    // The kernels' copy of the reference data, in groups of kLanes elements.
    std::vector<detail::PlasticHex8Data<detail::Pack>> groups_;
    std::vector<char> fallback_;
    int fallbacks_ = 0;
};

}  // namespace catapult::fe

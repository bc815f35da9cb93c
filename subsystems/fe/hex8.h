#pragma once
/// 8-node hexahedra (trilinear bricks), total Lagrangian, large deformation,
/// for the tyre's rubber. A Hex8Block is a block of elements of one material
/// stored as arrays (connectivity, reference shape-function gradients and
/// volumes per element); there is no object per element. SI units: m, N, J, kg.
///
/// Node numbering (natural coordinates ξ, η, ζ ∈ [−1, 1]):
///   0 (−,−,−)  1 (+,−,−)  2 (+,+,−)  3 (−,+,−)     nodes 0–3 at ζ = −1,
///   4 (−,−,+)  5 (+,−,+)  6 (+,+,+)  7 (−,+,+)     4–7 above them at ζ = +1,
/// each face counter-clockwise about +ζ, so (ξ, η, ζ) is right handed and the
/// reference Jacobian determinant det(∂X/∂ξ) is positive.
///
/// Kinematics and forces. x = Σₐ Nₐ(ξ)·xₐ, F = ∂x/∂X = Σₐ xₐ ⊗ ∇₀Nₐ. The block's
/// strain energy is U = Σₑ ∫ W(C) dV₀ (+ hourglass energy for the one-point
/// scheme) and the internal forces are fₐ = ∂U/∂xₐ = ∫ P·∇₀Nₐ dV₀, P = F·S, so
/// the equations of motion read M·a = f_ext − f_int. Both schemes below are
/// exact derivatives of their own discrete energy (tested against finite
/// differences), pass the patch test on distorted meshes, and are invariant
/// under rigid motion.
///
/// Integration schemes (Hex8Integration):
///  * OnePointHourglass — F at the element centre from the Flanagan–Belytschko
///    mean gradients Bₐ = (1/V₀)∫∇₀Nₐ dV₀ (exact for any hexahedron, so the
///    patch test holds), U = V₀·W(FᵀF), plus an elastic hourglass energy.
///    Hourglass modes: q_α = Σₐ γ_αa·xₐ with the FB vectors
///    γ_αa = ⅛[h_αa − (Σ_b h_αb·X_b)·Bₐ] (h_α = ξη, ηζ, ζξ, ξηζ at the nodes),
///    which vanish for every linear field. They are pulled back to the reference,
///    Q_α = F⁻¹·q_α (unchanged by rigid rotation, so the energy is objective),
///    and taken in the element's axes, Q̃_α = Rᵀ·Q_α (R: the rotation nearest
///    to the centre's ∂X/∂ξ, aᵢ: half lengths, the column norms of ∂X/∂ξ).
///    U_hg is the linear strain energy of the hourglass field u = Σ_α Q̃_α·h_α(ξ)
///    in a brick of half sides aᵢ, with an assumed strain that keeps what a
///    brick really feels and drops what locks (no user-tuned coefficient):
///      - normal strains varying linearly across the element (bending), the
///        two that vary along the same ξ_t coupled by ν in plane stress across
///        t (so the Poisson contraction of bending is free, no volumetric
///        locking): (V₀/6)·E/(1 − ν²)·(e₁² + 2ν·e₁e₂ + e₂²);
///      - transverse shear strains of the out-of-plane mode components
///        (warping, torsion), the two contributions to one shear strain added
///        before squaring (they cancel where they should, as in uniform
///        torsion): (V₀/6)·G·γ²;
///      - the in-plane (parasitic) shear of the bending modes dropped;
///      - mode ξηζ: its normal strains only, (V₀/18)·E·Σᵢ(Q̃₃ᵢ/aᵢ)².
///    E = 2G(1 + ν), G, ν the material's small-strain constants. Pure bending
///    of a brick of any aspect ratio then costs exactly its Euler–Bernoulli
///    energy. fₐ = (V₀·P − Σ_α w_α⊗Q_α)·Bₐ + Σ_α γ_αa·w_α,
///    w_α = F⁻ᵀ·R·∂U_hg/∂Q̃_α.
///  * FbarGauss2 — 2×2×2 Gauss with F-bar against volumetric locking:
///    F̄ = (Θ/J)^(1/3)·F at each Gauss point, J = det F. The design brief suggests
///    J₀ at the element centre for Θ; we use the element's mean dilatation
///    Θ = v/V₀ (current over reference volume, the Q1/P0 choice of
///    Simo–Taylor–Pister), which equals J₀ for homogeneous deformation but,
///    unlike J₀ at the centre, passes the patch test on distorted elements:
///    the energy-consistent force of centre-J₀ F-bar carries V₀·∇Nₐ(0) where
///    the patch test needs ∫∇Nₐ dV₀. Forces, exact
///    derivative of U = Σ_g w_g·W(F̄_gᵀF̄_g):
///      fₐ = Σ_g w_g·[α_g·P̄_g − (p_g/J_g)·cof F_g + (Σ_h w_h p_h / v)·cof F_g]·∇₀Nₐ(g)
///    with α = (Θ/J)^(1/3), p = (P̄ : F̄)/3 (mean Kirchhoff stress), w_g the
///    Gauss weight times det(∂X/∂ξ), cof F = J·F⁻ᵀ.
///
/// Choice, by measurement (tests/fe/test_hex8.cpp, bench/bench_fe.cpp, this
/// machine, Release -O2, 2 shared cores):
///   Accuracy. Cantilever 1 m × 0.1 m × 0.1 m, ν = 0.49, linear tip shear,
///   root section plane but free to contract; tip deflection / Timoshenko
///   (Cowper's κ):
///                              one-point+hourglass   F-bar 2×2×2
///     5×2×2  (aspect 4)              0.979              0.437
///     10×2×2 (aspect 2)              0.994              0.781
///     20×2×2 (cubes)                 0.998              0.973
///     10×4×4 (aspect 4)              0.993              0.754
///     40×4×4 (aspect 2)              0.9994             0.990
///   (ν = 0.4995 changes these by < 0.001.) F-bar cures volumetric locking
///   but its fully integrated deviatoric part shear-locks in bending unless
///   the elements are cubes; the one-point element bends right at any aspect
///   ratio. Without the ν coupling of the normal hourglass strains the
///   one-point 10×2×2 gave 0.951 (the Poisson contraction of bending locked).
///   Large strain: a bonded block (0.1 × 0.1 × 0.05 m) squeezed 15 % in an
///   explicit run at 0.8·Δt with damping: top reaction one-point / F-bar 1.05
///   (8×8×4 elements) and 1.02 (16×16×8); both stable, no hourglassing. At
///   40 % the elements at the bonded edges fold (det F < 0) in both schemes.
///   Patch test: both leave ≤ 1e-14 of the boundary force at interior nodes;
///   F-bar with J₀ at the centre instead of Θ = v/V₀ leaves 0.6 %.
///   Speed. Force evaluation of 4000 distorted, deformed elements, CPU time
///   per element per evaluation over several runs: one-point 175–245 ns,
///   F-bar 860–1210 ns (4–5×); damping evaluation 235–265 ns and 1.4–1.5 µs.
///   The one-point kernels run as many elements at once as the SIMD target's
///   registers hold (hex8_kernel.h, kernels.h; 8 on AVX-512, medians of 5
///   repetitions): forces 30 ns (the scalar kernels on per-element arrays
///   114 ns), damping 33.5 ns (136 ns), both in one pass 53 ns (226 ns); on
///   AVX2 47, 54, 84 ns; F-bar forces 825 ns, damping 1.02 µs.
///   Default: OnePointHourglass, more accurate and 4–5× faster as scalar code
///   (about 30× vectorised). F-bar is kept as a check on the hourglass
///   treatment (e.g. for badly distorted elements, where the brick-derived
///   hourglass energy is only an approximation).
///
/// Smallest det F: each force evaluation reports the smallest det F over the
/// element's eight corners and its integration points, and the element where it
/// is; corners are included because an element can invert at a corner while
/// its centre (the one-point scheme's only sample) still looks healthy. Forces
/// are meaningless once it is ≤ 0: the caller stops the run and names the element.

#include "subsystems/fe/kernels.h"
#include "subsystems/fe/mooney_rivlin.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <vector>

namespace catapult::fe {

/// Integration scheme of a Hex8Block (see the header comment for the choice).
enum class Hex8Integration {
    OnePointHourglass,  ///< one-point with physically scaled hourglass stiffness (default)
    FbarGauss2,         ///< 2×2×2 Gauss with F-bar (mean dilatation)
};

/// What one force evaluation returns besides the forces.
struct Hex8ForceResult {
    double strain_energy = 0.0;  ///< U of the block, J (hourglass energy included)
    double min_det_F = std::numeric_limits<double>::infinity();  ///< smallest det F (corners and integration points)
    int min_det_F_element = -1;  ///< element index of min_det_F; −1 for an empty block
};

/// Smallest characteristic length of a block and its element.
struct Hex8Length {
    double length = std::numeric_limits<double>::infinity();  ///< m
    int element = -1;                                         ///< element index; −1 for an empty block
};

class Hex8Block;

namespace detail {

// The one-point kernels' reference data is stored in groups of kHex8Lanes
// consecutive elements, one element per lane; the kernels run each group at
// the width of the SIMD target in use (kernels.h, simd_target.h).
constexpr int kHex8Lanes = kLanes;
using Hex8Pack = Pack;

// The reference data of a group of kHex8Lanes elements is a
// Hex8OnePointData<Hex8Pack> (kernels.h).

/// For tests: accumulateForces of a OnePointHourglass block evaluated element
/// by element through the scalar instantiation of the kernels (the reference
/// of the vectorised batches; same arithmetic, one lane). Throws
/// std::invalid_argument as accumulateForces does, and also for an F-bar block.
Hex8ForceResult hex8OnePointScalarForces(const Hex8Block& block, const std::vector<Eigen::Vector3d>& x,
                                         const std::vector<Eigen::Vector3d>& v, double beta,
                                         std::vector<Eigen::Vector3d>& f_int,
                                         std::vector<Eigen::Vector3d>& f_damp);

}  // namespace detail

/// A block of hexahedra of one Mooney–Rivlin material.
class Hex8Block final {
public:
    /// Builds the block from the reference node positions X (m) of the whole
    /// node array (shared with other blocks). Throws std::invalid_argument,
    /// naming the element, if a node index is outside X or an element is
    /// inverted or degenerate: det(∂X/∂ξ) at any corner or Gauss point must be
    /// > 1e-6·(ℓ/2)³, ℓ the element's longest edge (1 for a cube of edge ℓ).
    Hex8Block(std::vector<std::array<int, 8>> connectivity, const std::vector<Eigen::Vector3d>& X,
              const MooneyRivlin& material,
              Hex8Integration integration = Hex8Integration::OnePointHourglass);

    int elementCount() const { return static_cast<int>(conn_.size()); }
    int nodeCount() const { return node_count_; }
    const std::vector<std::array<int, 8>>& connectivity() const { return conn_; }
    Hex8Integration integration() const { return integration_; }
    const MooneyRivlin& material() const { return material_; }
    /// Reference volume V₀ of element e, m³.
    double referenceVolume(int e) const { return vol0_[e]; }

    /// Adds the internal forces fₐ = ∂U/∂xₐ (N) at the current positions x (m)
    /// into f_int (both of nodeCount() entries); returns U and the smallest
    /// det F. Does not allocate. Throws std::invalid_argument on a size mismatch.
    Hex8ForceResult accumulateInternalForces(const std::vector<Eigen::Vector3d>& x,
                                             std::vector<Eigen::Vector3d>& f_int) const;

    /// Adds the stiffness-proportional (Rayleigh β) damping force of rubber
    /// hysteresis, f_d ≈ β·K·v, into f_damp (N; M·a = f_ext − f_int − f_damp).
    /// Evaluated element by element as a viscous stress from the material strain
    /// rate, S_d = β·(λ·tr(Ė)·1 + 2G·Ė), Ė = sym(FᵀḞ) (with F̄ for F-bar), plus
    /// the hourglass energy's stiffness applied to the mode rates
    /// Q̇_α = F⁻¹(q̇_α − Ḟ·Q_α); equal to β·K·v at rest, zero for rigid motion
    /// (a spinning tyre is not braked), power ≥ 0. v in m/s, beta in s (≥ 0).
    /// It shortens the stable step: pass the same beta to stableTimeStep.
    /// Does not allocate.
    void accumulateDampingForces(const std::vector<Eigen::Vector3d>& x,
                                 const std::vector<Eigen::Vector3d>& v, double beta,
                                 std::vector<Eigen::Vector3d>& f_damp) const;

    /// Both of the above in one pass (the one-point rule shares each
    /// element's kinematics between them): the same results as
    /// accumulateInternalForces followed by accumulateDampingForces.
    Hex8ForceResult accumulateForces(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v,
                                     double beta, std::vector<Eigen::Vector3d>& f_int,
                                     std::vector<Eigen::Vector3d>& f_damp) const;

    /// Adds the lumped (row-sum) nodal masses mₐ = ρ·∫Nₐ dV₀ (kg) for density ρ
    /// (kg/m³) into m (nodeCount() entries). Row sum is exact in mass for any
    /// shape and equals the equal share ρV₀/8 for parallelepipeds.
    void accumulateLumpedMasses(double density, std::vector<double>& m) const;
    /// As above with the material's density.
    void accumulateLumpedMasses(std::vector<double>& m) const {
        accumulateLumpedMasses(material_.density(), m);
    }

    /// Current volume of element e, m³ (exact for the trilinear shape).
    double currentVolume(int e, const std::vector<Eigen::Vector3d>& x) const;
    /// Characteristic length of element e for Eq. 5 in the current
    /// configuration, L = 1/√(2·Σₐ|bₐ|²) (m), bₐ = (1/v)∫∇ₓNₐ dv the current
    /// mean gradients: Flanagan–Belytschko's bound on the element's highest
    /// frequency, ω ≤ 2c·√(2Σₐ|bₐ|²), so Δt = L/c = 2/ω_bound. For a brick of
    /// edges hᵢ, L = (Σᵢ hᵢ⁻²)^(−1/2): h/√3 for a cube, about the thickness for a
    /// flat brick. Chosen over volume / largest face area (LS-DYNA's), which is
    /// unsafe with lumped mass: measured critical steps 2/ω_max of blocks of
    /// cubes were 0.585 (one cube), 0.66 (a row of 8) and 0.75 (a 6×6×1 plate)
    /// times V/A_max/c; with this L they are 1.01–1.59 times L/c (test
    /// Hex8Scheme.StableStepIsBelowCriticalStepOfLumpedMesh). The one-point
    /// hourglass stiffness is not in the bound; it is E-scale, small beside
    /// λ + 2G for rubber (measured ratios stay ≥ 1.06 at ν = 0.3).
    double characteristicLength(int e, const std::vector<Eigen::Vector3d>& x) const;
    /// Smallest characteristic length of the block and its element.
    Hex8Length minCharacteristicLength(const std::vector<Eigen::Vector3d>& x) const;
    /// Stable explicit step of Eq. 5, Δt = L_min/c (s), c the material's
    /// dilatational wave speed; with β > 0 reduced for damping,
    /// Δt = (L_min/c)·(√(1 + ξ²) − ξ), ξ = β·c/L_min. No safety factor: the
    /// caller multiplies by one below 1, which must also cover the stiffening
    /// of the rubber under large compression (c here is the small-strain one).
    double stableTimeStep(const std::vector<Eigen::Vector3d>& x, double beta = 0.0) const;

    /// Mean deformation gradient of element e, F_m = (1/V₀)∫F dV₀ = Σₐ xₐ ⊗ Bₐ
    /// (the one-point scheme's F; the centre F for parallelepipeds).
    Eigen::Matrix3d meanDeformationGradient(int e, const std::vector<Eigen::Vector3d>& x) const;
    /// Cauchy stress of element e (Pa) from its mean deformation gradient, with
    /// the F-bar volume correction F̄ = (Θ/det F_m)^(1/3)·F_m for FbarGauss2; for
    /// output. Throws std::invalid_argument if the element is inverted.
    Eigen::Matrix3d meanCauchyStress(int e, const std::vector<Eigen::Vector3d>& x) const;

private:
    friend Hex8ForceResult detail::hex8OnePointScalarForces(const Hex8Block&, const std::vector<Eigen::Vector3d>&,
                                                            const std::vector<Eigen::Vector3d>&, double,
                                                            std::vector<Eigen::Vector3d>&,
                                                            std::vector<Eigen::Vector3d>&);
    void checkSize(std::size_t size, const char* what) const;

    std::vector<std::array<int, 8>> conn_;
    MooneyRivlin material_;
    Hex8Integration integration_;
    int node_count_;
    std::vector<double> vol0_;                           // V₀ per element
    std::vector<std::array<double, 8>> node_volume_;     // ∫Nₐ dV₀ per element node
    std::vector<std::array<double, 8>> inv_corner_det0_; // 1/det[edges at corner] in the reference
    std::vector<std::array<Eigen::Vector3d, 8>> grad_mean_;           // Bₐ = (1/V₀)∫∇₀Nₐ dV₀
    // One-point scheme only: entry b holds elements kHex8Lanes·b + l in lane l;
    // the last entry's lanes past the end of the block repeat the last element
    // (computed, then left out of every result).
    std::vector<detail::Hex8OnePointData<detail::Hex8Pack>> one_point_;
    // F-bar scheme only.
    std::vector<std::array<std::array<Eigen::Vector3d, 8>, 8>> grad_gp_;  // ∇₀Nₐ at Gauss point g: [g][a]
    std::vector<std::array<double, 8>> weight_gp_;                        // w_g·det(∂X/∂ξ)
};

}  // namespace catapult::fe

#pragma once
/// Fabric membrane of the tyre (the cord layer on the rubber's inner face):
/// 4-node quadrilateral membrane elements, large displacement, total
/// Lagrangian, plane stress in the membrane's own tangent plane, St Venant–
/// Kirchhoff material. SI units throughout.
///
/// Kinematics, at each integration point of the reference quad (ξ, η ∈ [−1, 1]²):
///   G_ξ = Σ_a ∂N_a/∂ξ·X_a,  G_η = Σ_a ∂N_a/∂η·X_a     (reference tangents)
///   e₁ = G_ξ/|G_ξ|,  n = G_ξ×G_η/|G_ξ×G_η|,  e₂ = n×e₁  (local orthonormal frame)
///   J = [e₁ e₂]ᵀ·[G_ξ G_η]  (2×2),  ∂N_a/∂s = J⁻ᵀ·∂N_a/∂ξ,  dA = det J dξ dη
///   F = Σ_a x_a ⊗ ∂N_a/∂s   (3×2: reference local in-plane coordinates s → current space)
///   E = ½(FᵀF − I)          (2×2 Green–Lagrange membrane strain)
/// Plane-stress St Venant–Kirchhoff (second Piola–Kirchhoff stress, Pa):
///   S₁₁ = E_Y/(1−ν²)·(E₁₁ + ν·E₂₂),  S₂₂ = E_Y/(1−ν²)·(E₂₂ + ν·E₁₁),  S₁₂ = E_Y/(1+ν)·E₁₂
/// Strain energy and internal forces (reference thickness t):
///   U = Σ_gp t·½·S:E·dA,   f_int,a = ∂U/∂x_a = Σ_gp t·(F·S)·∂N_a/∂s·dA
/// The equations of motion are M·a = f_ext − f_int: f_int is stored with the
/// sign of ∂U/∂x (it points the way that increases the strain energy).
///
/// Integration: full 2×2 Gauss. A membrane's quad has three in-plane strain
/// components and twelve degrees of freedom; one-point integration leaves two
/// in-plane hourglass modes per element that need an artificial stiffness, and
/// its out-of-plane (wrinkling) modes are zero-energy by nature, so any
/// hourglass control would have to be tuned against physical ones. 2×2 gives a
/// rank-sufficient in-plane stiffness with no tuning parameter, an energy whose
/// exact gradient is the force, and costs little: the Gauss sum is folded into
/// one 6×6 matrix per element at construction (detail::MembraneKernelData), and
/// the kernels run as many elements at once as the SIMD target's registers
/// hold, 6.4 ns per element for the forces and energy on AVX-512, 8.6 on AVX2
/// (membrane_kernel.h), small beside the hexahedra the membrane sits on.
///
/// Lumped mass: row sum of the consistent mass, m_a = ρ·t·Σ_gp N_a·dA.
/// Stable step (Eq. 5 for a membrane): Δt = L/c with the plane-stress wave
/// speed c = sqrt(E_Y/(ρ(1−ν²))) and L = A/(longest diagonal) of the current
/// quad. For a square of side h, L = h/√2 is 0.81 of the element's own
/// lumped-mass limit 2/ω_max, for a 4:1 strip 0.97 (the test checks these);
/// an element's limit bounds the assembled mesh's. Multiply by a safety
/// factor below 1 (0.9 is usual).
/// Under large stretch St Venant–Kirchhoff stiffens; the estimate uses the
/// small-strain speed, so keep that safety factor for stretched fabric.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "subsystems/fe/kernels.h"

namespace catapult::fe {

class MembraneBlock;

namespace detail {

// The force and energy kernels process kMembraneLanes consecutive quads at
// once, one quad per lane (lanes.h).
constexpr int kMembraneLanes = kLanes;
using MembranePack = Pack;

// The reference data of a group of kMembraneLanes quads is a
// MembraneKernelData<MembranePack>, its nodes' offsets a MembraneGroupNodes
// (kernels.h).

/// For tests: MembraneBlock::addInternalForces evaluated quad by quad through
/// the scalar instantiation of the kernel, with the node indices taken from
/// the connectivity (the reference of the vectorised groups; same arithmetic,
/// one lane). Same checks and exceptions.
double membraneScalarInternalForces(const MembraneBlock& block, const std::vector<Eigen::Vector3d>& x,
                                    std::vector<Eigen::Vector3d>& f_int);
/// For tests: MembraneBlock::strainEnergy, quad by quad, as above.
double membraneScalarStrainEnergy(const MembraneBlock& block, const std::vector<Eigen::Vector3d>& x);

}  // namespace detail

/// Isotropic St Venant–Kirchhoff membrane material and its thickness.
struct MembraneMaterial {
    double youngs_modulus = 1.0e9;  ///< E_Y, Pa (> 0); nylon-cord fabric layer, homogenised
    double poisson_ratio = 0.3;     ///< ν, in (−1, 0.5]
    double thickness = 1.5e-3;      ///< t, reference thickness, m (> 0)
    double density = 1.2e3;         ///< ρ, kg/m³ (> 0)
};

/// A block of quadrilateral membrane elements sharing one material, stored
/// as arrays (connectivity, per-element reference metric and stiffness in
/// groups of kMembraneLanes quads, areas per Gauss point).
class MembraneBlock final {
public:
    using Quad = std::array<int, 4>;

    /// quads: node indices into X, counter-clockwise seen from the side the
    /// normal points to (the orientation only fixes the local frame; the
    /// membrane's response does not depend on it). X: reference positions (m).
    /// Throws std::invalid_argument for an invalid material parameter, a node
    /// index outside X, or a degenerate quad (zero or folded area at a Gauss
    /// point), naming the element index.
    MembraneBlock(std::vector<Quad> quads, const std::vector<Eigen::Vector3d>& X,
                  const MembraneMaterial& material);

    std::size_t size() const { return quads_.size(); }
    const std::vector<Quad>& quads() const { return quads_; }
    const MembraneMaterial& material() const { return mat_; }
    /// Number of nodes of the node array the block was built on.
    std::size_t nodeCount() const { return num_nodes_; }

    /// Adds f_int = ∂U/∂x (N) into f_int and returns the strain energy U (J)
    /// at current positions x (m). x and f_int have nodeCount() entries.
    double addInternalForces(const std::vector<Eigen::Vector3d>& x,
                             std::vector<Eigen::Vector3d>& f_int) const;
    /// Strain energy U (J) at current positions x (m).
    double strainEnergy(const std::vector<Eigen::Vector3d>& x) const;

    /// Adds the lumped (row-sum) nodal masses (kg) into m (nodeCount() entries).
    void addLumpedMasses(std::vector<double>& m) const;
    /// Total mass ρ·t·A₀ of the block (kg).
    double totalMass() const;
    /// Reference area of element e (m²).
    double referenceArea(std::size_t e) const;

    /// Membrane wave speed c = sqrt(E_Y/(ρ(1−ν²))) (m/s).
    double waveSpeed() const { return wave_speed_; }
    /// Characteristic length of element e at positions x: area / longest
    /// diagonal of the current quad (m).
    double characteristicLength(std::size_t e, const std::vector<Eigen::Vector3d>& x) const;
    /// min_e L_e/c over the block at positions x (s), without safety factor.
    double stableTimeStep(const std::vector<Eigen::Vector3d>& x) const;

    /// Green strain (E₁₁, E₂₂, 2E₁₂) and second Piola–Kirchhoff stress
    /// (S₁₁, S₂₂, S₁₂) at Gauss point g ∈ [0, 4) of element e, in the local
    /// reference frame e₁ ∥ G_ξ of that point (for output and tests).
    void strainStress(std::size_t e, int g, const std::vector<Eigen::Vector3d>& x,
                      Eigen::Vector3d& strain, Eigen::Vector3d& stress) const;

private:
    friend double detail::membraneScalarInternalForces(const MembraneBlock&, const std::vector<Eigen::Vector3d>&,
                                                       std::vector<Eigen::Vector3d>&);
    friend double detail::membraneScalarStrainEnergy(const MembraneBlock&, const std::vector<Eigen::Vector3d>&);

    std::vector<Quad> quads_;
    std::size_t num_nodes_ = 0;
    MembraneMaterial mat_;
    double c11_ = 0;   // E_Y/(1−ν²)
    double c12_ = 0;   // ν·E_Y/(1−ν²)
    double c33_ = 0;   // E_Y/(2(1+ν)) = G, on the tensor shear E₁₂ doubled: S₁₂ = 2G·E₁₂
    double wave_speed_ = 0;
    // Entry b holds quads kMembraneLanes·b + l in lane l; the last entry's
    // lanes past the end of the block repeat the last quad (computed, then
    // left out of the energy and the forces).
    std::vector<detail::MembraneKernelData<detail::MembranePack>> kernel_;
    std::vector<detail::MembraneGroupNodes> group_nodes_;  // entry b for the quads of kernel_[b]
    // Per element and Gauss point (index 4e + g): J⁻¹ of the local frame
    // (for strainStress) and the Gauss weight times det J (m²).
    std::vector<Eigen::Matrix2d> J_inv_;
    std::vector<double> dA_;
};

}  // namespace catapult::fe

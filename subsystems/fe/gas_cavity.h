#pragma once
/// The tyre's gas cavity (Eq. 22): an adiabatic ideal gas enclosed by the
/// tyre's inner faces (rubber/fabric) and the rim. SI units throughout.
///
/// Surface: a closed surface of bilinear quads whose nodes are ordinary nodes
/// of the node array (rim nodes are moved by the wheel's rigid body). Every
/// quad is counter-clockwise seen from OUTSIDE the gas: its normal points out
/// of the gas (from the cavity into the rubber or the rim). The constructor
/// checks that the faces close (each edge used once in each direction) and
/// that the enclosed volume is positive.
///
/// Volume, exact for bilinear faces x(u,v) = a + b·u + c·v + d·u·v on [0,1]²
/// (b = x₂ − x₁, c = x₄ − x₁, d = x₁ − x₂ + x₃ − x₄), the same surfaces the
/// membrane elements interpolate, so non-planar quads are handled exactly:
///   ∂V/∂x_a = Σ_faces g_a,   g_a = ∫ N_a·n dA = ¼·b×c + α_a·b×d + β_a·d×c
///     (α, β) = (1/12, 1/12), (1/6, 1/12), (1/6, 1/6), (1/12, 1/6) for a = 1…4
///   V = (1/3)∮ x·n dA = (1/3)·Σ_faces Σ_a (x_a − o)·g_a
/// (divergence theorem; V is cubic and homogeneous in x, so this is Euler's
/// relation V = ⅓·Σ x·∂V/∂x). The origin o (the mean of the surface nodes)
/// does not change V on a closed surface; it only keeps round-off small far
/// from the deck origin.
///
/// Gas (Eq. 22 as notes.md reads it): P·V^γ = P₀·V₀^γ, γ = 1.4 by default,
///   P = P₀·(V₀/V)^γ,
/// which is the paper's step-to-step P_{n+1} = P_n·(V_n/V_{n+1})^γ without the
/// drift of chaining it. P is absolute.
/// Loads: f_ext,a = (P − P_amb)·∂V/∂x_a, i.e. the consistent nodal force of
/// the pressure difference across the wall, on every face (the rim faces
/// load the wheel). With f = −∂Π/∂x for Π = E_gas + P_amb·V, the pressure
/// work is exactly −ΔΠ:
///   E_gas = P·V/(γ − 1)  (internal energy of the gas, J)
///   Π = E_gas + P_amb·V  (potential of the loads, J)
/// Set ambient_pressure = 0 to load the walls with the absolute pressure.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace catapult::fe {

struct GasCavityParams {
    double initial_pressure = 2.5e6;    ///< P₀, absolute, at the initial configuration, Pa (> 0)
    double gamma = 1.4;                 ///< γ, adiabatic exponent (> 1)
    double ambient_pressure = 101325.0; ///< P_amb outside the tyre, Pa (≥ 0)
};

/// Volume, pressure and loads of one evaluation.
struct GasCavityState {
    double volume = 0;          ///< V, m³
    double pressure = 0;        ///< P, absolute, Pa
    Eigen::Vector3d rim_force = Eigen::Vector3d::Zero();  ///< Σ of the rim faces' pressure loads, N
};

class GasCavity final {
public:
    using Quad = std::array<int, 4>;

    /// wall_faces: the tyre's inner faces; rim_faces: the closing surface on
    /// the rim. Both oriented with normals out of the gas (see above). x0: the
    /// node positions where the gas is at P₀ (V₀ is computed from them).
    /// Throws std::invalid_argument for an invalid parameter, a node index
    /// outside x0, a surface that does not close, or V₀ ≤ 0 (reversed faces).
    GasCavity(std::vector<Quad> wall_faces, std::vector<Quad> rim_faces,
              const std::vector<Eigen::Vector3d>& x0, const GasCavityParams& params);

    /// Enclosed volume V at positions x (m³).
    double volume(const std::vector<Eigen::Vector3d>& x) const;
    /// Adds ∂V/∂x (m²) into dVdx (one entry per node) and returns V (m³).
    double addVolumeGradient(const std::vector<Eigen::Vector3d>& x,
                             std::vector<Eigen::Vector3d>& dVdx) const;
    /// Computes V and P at x and adds the pressure loads (P − P_amb)·∂V/∂x (N)
    /// into f_ext. Allocates nothing. Throws std::runtime_error if V ≤ 0 (the
    /// cavity collapsed or turned inside out).
    GasCavityState addPressureForces(const std::vector<Eigen::Vector3d>& x,
                                     std::vector<Eigen::Vector3d>& f_ext) const;

    /// P = P₀·(V₀/V)^γ (Pa, absolute).
    double pressure(double V) const;
    /// Internal energy of the gas P·V/(γ − 1) at volume V (J).
    double gasEnergy(double V) const;
    /// Potential of the pressure loads Π = E_gas + P_amb·V (J); the work of
    /// addPressureForces' loads over any motion is −ΔΠ.
    double potentialEnergy(double V) const;

    double initialVolume() const { return V0_; }
    const GasCavityParams& params() const { return p_; }
    std::size_t nodeCount() const { return num_nodes_; }
    const std::vector<Quad>& wallFaces() const { return wall_; }
    const std::vector<Quad>& rimFaces() const { return rim_; }

private:
    // 6V = Σ_faces (x₁ − o)·(p×q) − ½·p·((x₂ − x₁)×(x₄ − x₁)), p and q the
    // diagonals x₃ − x₁, x₄ − x₂: twice the header's face flux Σ_a (x_a − o)·g_a
    // with the triple products that vanish taken out (two cross products a
    // face instead of the three of g_a and four dot products).
    double volumeTimesSix(const std::vector<Eigen::Vector3d>& x) const;
    // Adds scale·g_a of every face into out and returns Σ g_a over the rim
    // faces (m²).
    Eigen::Vector3d addScaledGradient(const std::vector<Eigen::Vector3d>& x, double scale,
                                      std::vector<Eigen::Vector3d>& out) const;
    Eigen::Vector3d origin(const std::vector<Eigen::Vector3d>& x) const;

    std::vector<Quad> wall_;
    std::vector<Quad> rim_;
    std::vector<int> surface_nodes_;  // distinct nodes of the surface, for the origin
    std::size_t num_nodes_ = 0;
    GasCavityParams p_;
    double V0_ = 0;
};

}  // namespace catapult::fe

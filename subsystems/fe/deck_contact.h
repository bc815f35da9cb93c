#pragma once
/// Penalty contact of the tyre's tread nodes (slaves) with the deck (master),
/// Eqs. 6–17 as notes.md reads them. SI units throughout. The deck is fixed;
/// the tread nodes come into and leave contact as the wheel rolls.
///
/// Deck (subsystems/deck_surface.h): z = z_d(x), flat up to the bow, then
/// rounded; it does not depend on y. At a slave node x_s the master point is
/// the deck point below it, x_m = (x, y, z_d(x)), with the unit outward normal
///   n = (−z_d'(x), 0, 1)/sqrt(1 + z_d'(x)²)
/// and the gap (Eq. 6) g_N = (x_s − x_m)·n; penetration δ = −g_N > 0 in contact.
///
/// Normal force, on the node along n:
///   k   = n_p·m_node/Δt_k²                                  (Eqs. 13–14, deck mass ∞)
///   k_N = (1 + (ε − 1)·δ²/H_cont²)·k,   f_se = k_N·δ         (Eq. 11)
///   f_sv = −2ξ·v_n·sqrt(k_N·m_node),    v_n = v·n            (Eq. 12)
///   f_s  = max(0, f_se + f_sv)                               (Eq. 9)
/// Readings: Eq. 9's f_cv is Eq. 12's f_sv. Eq. 12's ξ is called tangential
/// in the paper's sentence, but Eq. 9 adds f_sv to the normal elastic force, so
/// ξ is read as the fraction of critical damping (2·sqrt(k_N·m)) on the normal
/// relative velocity, as explicit codes' contact damping is. Eq. 9's |·| is
/// read as "the deck pushes and never pulls": when a separating node's damping
/// would exceed the spring, f_s = 0 (the node is released, not held, and not
/// pushed either). Δt_k is a parameter, the FE step the penalty is sized for,
/// so that the spring is the same every step (a stiffness that followed a
/// varying step would not be conservative). The explicit step dt is stable
/// for the contact spring while dt·sqrt(k_N/m) < 2 (less with damping); step()
/// reports that ratio's half so that ε-stiffening can be watched.
///
/// Friction, elastic stick spring with a Coulomb cap (Eqs. 10, 16, 17), as a
/// return mapping on the elastic tangential displacement u_e (in the deck's
/// tangent plane) accumulated since the node came into contact:
///   k_t = 3/(2(2 − ν)(1 + ν))·k_N                            (Eq. 16)
///   u_trial = u_e + Δx_t,   Δx_t = tangential part of the node's displacement
///   f_trial = −k_t·u_trial
///   stick if |f_trial| ≤ μ·f_s:  f_c = f_trial, u_e = u_trial
///   slip otherwise:  f_c = μ·f_s·f_trial/|f_trial|, u_e = −f_c/k_t (the stick
///                    anchor slides so that the spring stays at the cap)    (Eqs. 10, 17)
/// On leaving contact u_e is reset.
///
/// Energy books (J): elastic energy in the penalty springs
///   E_el = Σ_contact [k·(δ²/2 + (ε − 1)·δ⁴/(4H_cont²)) + ½·k_t·|u_e|²],
/// damping dissipation as the trapezoidal work of the applied damping force
/// (f_s − f_se, i.e. f_sv or, when f_s is clipped, −f_se) over each step's
/// normal displacement, and friction dissipation μ·f_s·(slip increment) plus
/// the ½·k_t·|u_e|² a node carries when it leaves contact. With velocity-Verlet
/// stepping (notes.md Eq. 3) the work of the contact forces is the trapezoidal
/// one, so kinetic + potential + E_el + dissipated is constant to O(dt²).
/// With ε ≠ 1, k_t follows δ and ½·k_t·|u_e|² is a potential only at fixed δ.
///
/// Forces are external: they are added to f_ext (M·a = f_ext − f_int).

#include <vector>

#include <Eigen/Core>

#include "subsystems/deck_surface.h"

namespace catapult::fe {

struct DeckContactParams {
    catapult::DeckSurface deck;        ///< the deck surface z_d(x) and its slope
    double penalty_scale = 0.1;        ///< n_p of Eq. 13 (> 0); stable below 4 for ε = 1
    double penalty_time_step = 1.0e-6; ///< Δt_k of Eq. 14, s (> 0): the FE step the penalty is sized for
    double stiffening = 1.0;           ///< ε of Eq. 11 (≥ 1); 1 is a linear penalty
    double contact_thickness = 5.0e-3; ///< H_cont of Eq. 11, m (> 0)
    double damping_ratio = 0.1;        ///< ξ of Eq. 12, fraction of critical, normal direction (≥ 0)
    double friction = 0.8;             ///< μ, Coulomb coefficient tyre–deck (≥ 0)
    double poisson_ratio = 0.49;       ///< ν of Eq. 16 (the tread rubber's), in (−1, 0.5]
};

/// What one step() applied.
struct DeckContactReport {
    Eigen::Vector3d force_on_deck = Eigen::Vector3d::Zero(); ///< −Σ contact forces on the nodes, N
    double normal_load = 0;     ///< Σ f_s, N
    int nodes_in_contact = 0;
    double stability = 0;       ///< max over contacting nodes of ½·dt·sqrt(k_N/m) (< 1 to be stable)
};

class DeckContact final {
public:
    /// slave_nodes: indices (into the node array) of the nodes that can touch
    /// the deck, each once. x0: the node positions at the start (the reference
    /// of the first step's displacement). Throws std::invalid_argument for an
    /// invalid parameter or a slave index outside x0 or repeated.
    DeckContact(std::vector<int> slave_nodes, const std::vector<Eigen::Vector3d>& x0,
                const DeckContactParams& params);

    /// Once per explicit step, after the positions have been updated: finds
    /// the penetrating slave nodes at positions x (m) with velocities v (m/s;
    /// the half-step velocity in velocity-Verlet), adds their contact forces
    /// (N) into f_ext, and updates the contact history and energy books. m:
    /// lumped nodal masses (kg); dt: the step just taken (s), used only for
    /// the stability report. All arrays have one entry per node.
    DeckContactReport step(double dt, const std::vector<Eigen::Vector3d>& x,
                           const std::vector<Eigen::Vector3d>& v, const std::vector<double>& m,
                           std::vector<Eigen::Vector3d>& f_ext);

    /// Elastic energy stored in the normal and stick springs now (J).
    double elasticEnergy() const;
    /// Energy dissipated by the normal damping since construction (J).
    double dampingDissipation() const { return damping_dissipation_; }
    /// Energy dissipated by friction slip since construction (J).
    double frictionDissipation() const { return friction_dissipation_; }
    double dissipatedEnergy() const { return damping_dissipation_ + friction_dissipation_; }

    const std::vector<int>& slaveNodes() const { return slaves_; }
    /// Contact state of slave s (index into slaveNodes()).
    bool inContact(std::size_t s) const { return in_contact_[s] != 0; }
    /// Normal force f_s on slave s at the last step (N).
    double normalForce(std::size_t s) const { return normal_force_[s]; }
    /// Elastic tangential displacement u_e of slave s (m).
    const Eigen::Vector3d& stickDisplacement(std::size_t s) const { return u_elastic_[s]; }
    const DeckContactParams& params() const { return p_; }

    /// The slaves moved rigidly, x → dR·(x − from) + to (a tyre relocated
    /// with its footprint): the contact history moves with them, so the stick
    /// springs keep their loads instead of seeing the move as slip.
    void moveRigidly(const Eigen::Matrix3d& dR, const Eigen::Vector3d& from, const Eigen::Vector3d& to);
    /// Takes the state of `other` (the same contact: the same slave nodes)
    /// reflected by the linear map M: node node_map[i] of `other` is node i
    /// here; positions and stick displacements are mapped by M, the rest
    /// copied. Throws std::invalid_argument if a slave's image is not a slave.
    void mirrorFrom(const DeckContact& other, const std::vector<int>& node_map, const Eigen::Matrix3d& M);

private:
    std::vector<int> slaves_;
    std::size_t num_nodes_ = 0;
    DeckContactParams p_;
    double tangential_ratio_ = 0;  // k_t/k_N of Eq. 16

    // Per slave node.
    std::vector<unsigned char> in_contact_;
    std::vector<Eigen::Vector3d> x_prev_;     // position at the previous step
    std::vector<Eigen::Vector3d> u_elastic_;  // u_e
    std::vector<double> normal_force_;        // f_s
    std::vector<double> damping_force_;       // applied damping force along n, for the trapezoid
    std::vector<double> normal_energy_;       // k·(δ²/2 + (ε−1)δ⁴/(4H²))
    std::vector<double> tangential_stiffness_;  // k_t at the last step

    double damping_dissipation_ = 0;
    double friction_dissipation_ = 0;
};

}  // namespace catapult::fe

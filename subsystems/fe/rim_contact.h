#pragma once
/// Penalty contact of a tyre's surface nodes with the rigid rim: the rim
/// seat and its two flanges, so that a tyre pressed deep is carried by its
/// rim where a real one is (the lower sidewall on the flange, the bead
/// against it, and past bottoming the inner tread on the flange tops)
/// instead of only by its bead nodes tied to the seat. SI units.
///
/// The rim contour is axisymmetric about the axle (the wheel frame W's z
/// axis) and symmetric about the mid-plane z = 0. In the section half-plane
/// (ρ, z), ρ the distance from the axle, the rim is the union of
///   - the seat: ρ ≤ r_rim for |z| ≤ b/2 + t_f (the bead seats and the well);
///   - two flanges: walls t_f thick outside the bead faces, b/2 ≤ |z| ≤ b/2 + t_f,
///     from the seat up to ρ = r_rim + h_f with a fully rounded top (radius
///     t_f/2): the points within t_f/2 of the segment from (r_rim, ±z_c) to
///     (r_rim + h_f − t_f/2, ±z_c), z_c = b/2 + t_f/2.
/// with b the width between the flanges (the bead faces' spacing), h_f the
/// flange height above the seat and t_f its axial thickness. The signed
/// distance d(x) to that solid is the smaller of the pieces' (each exact);
/// its gradient n, of unit length, points out of the rim.
///
/// A slave node at x with d(x) < 0 has penetrated by δ = −d; it is pushed out
/// along n by
///   k   = n_p·m_node/Δt_k²                       (as Eqs. 13–14 for the deck)
///   f   = max(0, k·δ − 2ξ·sqrt(k·m_node)·v_rel·n)·n,   v_rel = v − v_rim(x)
/// (frictionless: the rim holds the rubber normally; what friction there is
/// between bead and flange is not modelled). v_rim(x) = v_W + ω_W × (x − p_W)
/// is the rim's material velocity there. The reaction −f acts on the wheel
/// at x: step() returns their sum and moment about the wheel centre.
///
/// Energy books (J): the penalty springs' ½·k·δ²; the damping's dissipation
/// as its force times the relative normal speed over each step; and the work
/// of the moving rim on the tyre through the contact, Σ f·v_rim(x) over each
/// step, which the tyre's rim work counts beside the bead nodes'.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace catapult::fe {

/// The rim's contour (m) and its contact's penalty.
struct RimContour {
    double rim_radius = 0.127;        ///< r_rim, the seat, m (> 0)
    double flange_spacing = 0.118;    ///< b, between the flanges' inner faces, m (> 0)
    double flange_height = 0.0;       ///< h_f above the seat, m (> t_f/2; 0: no rim contact)
    double flange_thickness = 0.01;   ///< t_f, axial, m (> 0)
    double penalty_scale = 0.1;       ///< n_p (> 0)
    double penalty_time_step = 1e-6;  ///< Δt_k, s (> 0): the FE step the penalty is sized for
    double damping_ratio = 0.1;       ///< ξ, fraction of critical (≥ 0)
};

/// The rim solid's signed distance at a point of the section half-plane and
/// its unit outward gradient (n_ρ, n_z).
struct RimDistance {
    double distance = 0;               ///< m, negative inside the rim
    Eigen::Vector2d normal{1.0, 0.0};  ///< (∂d/∂ρ, ∂d/∂z)
};
RimDistance rimDistance(const RimContour& rim, double rho, double z);

/// Throws std::invalid_argument naming the first offending value.
void validateRimContour(const RimContour& rim);

/// The wheel's pose and velocity, deck frame G (a RigidMotion's fields).
struct RimPose {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< R_GW
    Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< wheel centre, m
    Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< m/s
    Eigen::Vector3d w = Eigen::Vector3d::Zero();      ///< rad/s
};

/// What one step() applied.
struct RimContactReport {
    Eigen::Vector3d force_on_rim = Eigen::Vector3d::Zero();   ///< Σ −f, N (G axes)
    Eigen::Vector3d moment_on_rim = Eigen::Vector3d::Zero();  ///< Σ (x − p) × −f, N·m
    double normal_load = 0;   ///< Σ |f|, N
    int nodes_in_contact = 0;
    int inner_in_contact = 0; ///< of them, slaves marked inner (a tyre's inside: it has bottomed)
    double deepest = 0;       ///< largest δ, m
};

class RimContact final {
public:
    /// slave_nodes: node indices that can touch the rim, each once, below
    /// num_nodes; inner (empty, or one flag per slave): the slaves on the
    /// tyre's inside, whose contact with the rim is bottoming. Throws
    /// std::invalid_argument for an invalid contour or slave list.
    RimContact(std::vector<int> slave_nodes, std::size_t num_nodes, const RimContour& rim,
               std::vector<char> inner = {});

    /// Once per explicit step, after the positions have been updated: the
    /// slaves' contact forces at positions x (m) with velocities v (m/s, the
    /// half-step velocity in velocity Verlet) against the rim at `rim` (its
    /// pose at the end of the step) are added into f_ext; m: lumped nodal
    /// masses (kg); dt: the step just taken (s), for the books.
    RimContactReport step(double dt, const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v,
                          const std::vector<double>& m, const RimPose& rim, std::vector<Eigen::Vector3d>& f_ext);

    double elasticEnergy() const { return elastic_; }
    double dissipatedEnergy() const { return dissipated_; }
    /// Work of the rim on the tyre through the contact so far, J.
    double rimWork() const { return rim_work_; }
    /// Takes the books of `other` (a mirror image has the same energies).
    void copyBooks(const RimContact& other);

    const RimContour& contour() const { return rim_; }
    const std::vector<int>& slaveNodes() const { return slaves_; }

private:
    std::vector<int> slaves_;
    std::vector<char> inner_;  // per slave
    RimContour rim_;
    double elastic_ = 0, dissipated_ = 0, rim_work_ = 0;
};

}  // namespace catapult::fe

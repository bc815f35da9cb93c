#pragma once
/// One finite-element tyre: the rubber (hexahedra, Eq. 23), the fabric layer
/// (membranes on the rubber's inner nodes), the gas (Eq. 22) and the tread's
/// contact with the deck (Eqs. 6–17), integrated by the explicit central
/// difference of notes.md (velocity Verlet, Eq. 3) with lumped mass.
///
/// The bead nodes (TyreMesh::rim_nodes) follow the wheel rigidly: their
/// motion is prescribed from the wheel's pose, and the force the tyre puts on
/// each of them, F_i = f_ext,i − f_int,i (their own inertia belongs to the
/// wheel body), is summed into the wrench on the wheel. advance() sub-cycles
/// over a macro step H of the multibody model with the rim moving from one
/// pose to the next, and returns the mean wrench over the step.
///
/// With FeTyreParams::subcycle_bead and a bead region, advance() integrates
/// the bead region's free nodes at their own shorter step inside the step of
/// the rest (multiple time stepping; see subcycle_bead). Each part's step is
/// the safety factor times its own critical step, estimated as below with the
/// other part's elements left out (the bead region's with every node but its
/// own free nodes held).
///
/// Stable step: the largest eigenvalue λ_max of M⁻¹K of the assembled free
/// nodes (rubber, fabric and gas together, the bead nodes held), by power
/// iteration on finite differences of the internal forces; Δt_crit = 2/√λ_max,
/// and the step is safety·Δt_crit. Eq. 5 element by element (L/c per block)
/// is reported beside it: with the fabric sharing the rubber's nodes, the
/// fabric's own wave speed (over its own density) is far too pessimistic.
///
/// Frames: the tyre is built in the wheel frame W (axle +z, origin at the
/// wheel centre) and lives in the deck frame G; SI units.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "subsystems/deck_surface.h"
#include "subsystems/fe/deck_contact.h"
#include "subsystems/fe/gas_cavity.h"
#include "subsystems/fe/hex8.h"
#include "subsystems/fe/membrane.h"
#include "subsystems/fe/mooney_rivlin.h"
#include "subsystems/fe/rim_contact.h"
#include "subsystems/fe/tyre_mesh.h"

namespace catapult::fe {

struct FeTyreParams {
    std::string name = "tyre";           ///< for messages ("gear nose tyre 1")
    TyreGeometry geometry;
    MooneyRivlinParams rubber;
    double rubber_damping = 0.0;         ///< stiffness-proportional β, s
    MembraneMaterial fabric;
    double inflation_pressure = 2.4e6;   ///< gauge, in the inflated, unloaded tyre, Pa
    double ambient_pressure = 101325.0;  ///< Pa
    DeckSurface deck;
    double friction = 0.8;               ///< tread–deck μ
    double penalty_scale = 0.1;          ///< n of Eq. 13
    double stiffening = 1.0;             ///< ε of Eq. 11
    double contact_thickness = 5e-3;     ///< H_cont of Eq. 11, m
    double contact_damping = 0.1;        ///< ξ of Eq. 12
    /// The rim's flanges (RimContour): height above the seat and axial
    /// thickness, m. With a flange the tyre's inner and outer surface nodes
    /// are in penalty contact with the rim's seat and flanges (the deck
    /// contact's n_p, step and ξ); 0: only the bead nodes hold the tyre.
    double flange_height = 0.0;
    double flange_thickness = 0.01;
    /// The bead and apex region (the bead bundle, the apex filler and the
    /// chafer over them): the rubber hexahedra whose nodes all lie within
    /// bead_height above the rim seat, of their own, stiffer material
    /// bead_rubber; 0: the whole rubber is `rubber`.
    double bead_height = 0.0;
    MooneyRivlinParams bead_rubber;
    double step_safety = 0.9;            ///< FE step over the critical step
    /// Multiple time stepping: the bead region (stiff, small, the tyre's
    /// highest modes) integrated at its own stable step inside the step of
    /// the rest of the tyre: the bead region's free nodes take velocity
    /// Verlet sub-steps under its forces and the rest's force at the start
    /// of the step, held, the change of the rest's force over the step
    /// coming as a half kick at its end; the rest's nodes take the step.
    /// Used by advance() and by the pre-launch relaxations (inflate(),
    /// pressTo()). Without a bead region it changes nothing.
    bool subcycle_bead = false;
    double gravity = 0.0;                ///< on the free nodes, along −z of G, m/s²
};

/// Pose and velocity of the wheel frame W in G.
struct RigidMotion {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< R_GW
    Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< wheel centre, m
    Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< centre velocity, m/s
    Eigen::Vector3d w = Eigen::Vector3d::Zero();      ///< angular velocity, rad/s
};

/// Force and moment (about the wheel centre) of the tyre on the wheel, G axes.
struct Wrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< N·m
};

struct FeTyreEnergies {
    double kinetic = 0;        ///< free nodes, J
    /// ½Σm·v₋·v₊ with the half-step speeds v± = v ± ½Δt·a: the kinetic part
    /// of the energy the central difference conserves exactly for a linear
    /// system (the plain kinetic energy swings by (ωΔt)²/4 of itself in
    /// the stiffest modes near the stable step). For the one step: with the
    /// bead region subcycled it takes the slow part's step and accelerations.
    double kinetic_leapfrog = 0;
    double strain = 0;         ///< rubber and fabric, J
    double gas = 0;            ///< the gas's potential P·V/(γ−1) + P_amb·V, J
    double contact = 0;        ///< penalty springs, J
    double dissipated = 0;     ///< contact damping and slip, rubber damping, J
    double rim_work = 0;       ///< work of the rim on the tyre, J
    double gravity = 0;        ///< potential of the free nodes' weight, Σ m·g·z, J
    double total() const { return kinetic + strain + gas + contact + gravity; }
};

/// What the last step saw.
struct FeTyreStatus {
    double time = 0;
    double deck_load = 0;      ///< Σ normal contact forces, N
    int nodes_in_contact = 0;
    double rim_load = 0;       ///< Σ normal forces of the rim contact, N
    int nodes_on_rim = 0;      ///< nodes in contact with the rim's seat or flanges
    int inner_nodes_on_rim = 0;  ///< of them, on the tread's inside: the tyre has bottomed on its rim
    double pressure = 0;       ///< gas, absolute, Pa
    double volume = 0;         ///< gas, m³
    double min_det_F = 1;      ///< smallest det F in the rubber
    int min_det_F_element = -1;  ///< the hexahedron it is in
};

/// The rim contact of a tyre mesh: every node of the rubber's inner and
/// outer surfaces but the bead nodes (held on the seat) is a slave, ascending;
/// those of the tread's inside (the inner faces of tread-region hexahedra)
/// are marked inner, their contact with the rim being bottoming (the lower
/// sidewalls' inside may lean on the flanges from inflation on).
RimContact tyreRimContact(const TyreMesh& mesh, const RimContour& contour);

/// Copyable: an inflated tyre can be copied to the other wheels of its size.
class FeTyre final {
public:
    /// Builds the mesh, the blocks, the gas (at the inflation pressure in the
    /// reference shape; see inflate()) and the contact, placed at `at`.
    /// Throws std::invalid_argument naming the tyre and the attribute for a
    /// geometry that cannot be meshed or an invalid material.
    FeTyre(const FeTyreParams& p, const RigidMotion& at);

    /// Inflate with the rim held at its pose: damped relaxation until the gas
    /// is at the inflation pressure and the tyre at rest (the gas is re-charged
    /// to the inflation pressure between passes).
    void inflate();

    /// Quasi-static: move the held, non-spinning rim straight down (or up) at
    /// `speed` to axle height `height` above the flat deck, then relax
    /// (damped) at rest; returns the deck load then (N). For the static
    /// load–deflection curve (calibration) and the hook-up.
    double pressTo(double height, double speed = 0.2);

    /// Advance by H with the rim moving from m0 (now) to m1 (at t + H), the
    /// pose interpolated (cubic Hermite in position, constant-rate rotation).
    /// Returns the mean wrench of the tyre on the wheel over the step.
    /// Throws std::runtime_error naming the tyre, the element and the time if
    /// an element inverts or the step goes unstable.
    Wrench advance(double H, const RigidMotion& m0, const RigidMotion& m1);

    /// Holds the tyre at rest in its current shape with the rim at `at`
    /// (a rigid move of the whole tyre), keeping its deformation and the
    /// tread's contact history.
    void moveRigidly(const RigidMotion& at);

    /// In the air the tyre can be carried rigidly by its wheel instead of
    /// integrated: its shape is frozen as it is (the gas, the strain and the
    /// tread's contact history with it) and every node moves with the rim.
    /// freeze() starts it: the kinetic energy of the tyre's vibration about
    /// the rigid motion of its rim (the part the rubber's hysteresis would
    /// damp out) is counted as dissipated and returned (J). thaw() resumes
    /// the integration from the frozen shape moving rigidly.
    double freeze();
    void thaw();
    bool carried() const { return carried_; }
    /// A carried tyre moved rigidly from its rim's pose now to m1 (after H):
    /// the mean wrench of the tyre on the wheel over the step is its weight
    /// and the change of its momentum, −(ΔP/H + m·g), and about the wheel
    /// centre the change of its angular momentum, except the spin about the
    /// axle: the rim keeps the tyre's spin (nothing in the air torques it),
    /// and that part of the inertia held one step late would make the
    /// wheel's spin unstable (the tyre has several times the rim's inertia).
    Wrench carry(double H, const RigidMotion& m1);
    /// Mirror images through the plane y = 0 of G (the aircraft's plane of
    /// symmetry on the deck's centreline): a wheel's motion (M·p, M·v,
    /// −M·ω for the axial vector ω, M·R·S with S the wheel frame's reflection
    /// z → −z, which keeps R a rotation) and a wrench (M·F, −M·moment).
    static RigidMotion mirrored(const RigidMotion& m);
    static Wrench mirrored(const Wrench& w);
    /// Whether the mesh is its own mirror image about the wheel's mid-plane
    /// (every node has a node at its position reflected z → −z, within
    /// 1e-9 m): then mirrorFrom() can make this tyre another one's image.
    bool mirrorSymmetric() const { return !mirror_node_.empty(); }
    /// Becomes the mirror image of `other` (the same tyre: the same mesh and
    /// parameters) through the plane y = 0 of G: node i takes the state of
    /// the node at its mirror position, positions and vectors reflected, the
    /// gas, the energies, the step and the contact's state taken over. An
    /// image is a valid state of this tyre (the reflection of the deck frame
    /// and of the wheel frame together keep every element's orientation), and
    /// integrated on, it stays the image of `other` integrated under the
    /// mirrored rim motion (to round-off). Throws std::invalid_argument if
    /// the tyres differ or the mesh is not mirror-symmetric.
    void mirrorFrom(const FeTyre& other);
    /// Height of the lowest tread node above the deck, m.
    double deckClearance() const;
    /// The rim's spin about the axle less the tyre's mean spin (its angular
    /// momentum about the axle over its moment of inertia), rad/s: the
    /// sidewalls' torsional swing of the tyre against its rim.
    double spinLag() const;

    /// Re-estimate the critical step in the current state (the stiffness
    /// grows with inflation and load); warm-started from the last mode.
    void updateStableStep();
    /// The step advance() takes: the whole tyre's, or with the bead region
    /// subcycled, that of the rest of the tyre (s).
    double step() const { return split_ ? slow_dt_ : dt_; }
    /// The bead region's own step inside step() when it is subcycled; else
    /// step() (s).
    double beadStep() const { return split_ ? fast_dt_ : dt_; }
    bool subcycled() const { return split_; }
    /// Use `fraction` of the critical step (of each part, when subcycled)
    /// from now on (tests of stability).
    void setStepFraction(double fraction);
    /// Free nodes' velocities: `speed` times the highest mode found by the
    /// stable-step estimate, scaled to that largest nodal speed (a free
    /// vibration of the stiffest mode, for stability tests).
    void exciteHighestMode(double speed);
    /// The whole tyre's critical step (one step for every element), s.
    double criticalStep() const { return dt_crit_; }
    /// When subcycled: the critical steps of the rest of the tyre without the
    /// bead region, and of the bead region alone, s (else criticalStep()).
    double slowCriticalStep() const { return split_ ? slow_crit_ : dt_crit_; }
    double beadCriticalStep() const { return split_ ? fast_crit_ : dt_crit_; }
    /// Power iterations the last stable-step estimate took.
    int lastPowerIterations() const { return last_power_iterations_; }
    /// Eq. 5 estimates, L_min/c, for the rubber and the fabric alone, s.
    double rubberElementStep() const;
    double fabricElementStep() const;

    /// Mass of the free (non-bead) nodes, kg, and their moment of inertia
    /// about the axle, kg·m² (the wheel body carries the rest).
    double freeMass() const;
    double freeSpinInertia() const;

    FeTyreEnergies energies() const;
    const FeTyreStatus& status() const { return status_; }
    const TyreMesh& mesh() const { return mesh_; }
    const std::vector<Eigen::Vector3d>& positions() const { return x_; }
    const std::vector<Eigen::Vector3d>& velocities() const { return v_; }
    const FeTyreParams& params() const { return p_; }
    double time() const { return status_.time; }
    void setTime(double t) { status_.time = t; }
    /// Unloaded outer radius after inflation (largest distance of a tread
    /// node from the axle), m.
    double inflatedRadius() const;

private:
    // Which elements a force evaluation or a stable-step estimate takes: all,
    // all but the bead region, or the bead region alone (subcycling).
    enum class Part { Whole, Slow, Fast };
    void evaluateForces(double dt, Part part = Part::Whole);  // f_int, f_ext, accelerations at x_
    void evaluateBead();                       // the bead region's forces and its free nodes' a_fast_
    void splitForces();                        // a whole evaluation split into the two parts
    void throwIfInverted(const Hex8ForceResult& r) const;
    Wrench advanceSubcycled(double H, const RigidMotion& m0, const RigidMotion& m1);
    Wrench rimWrench(const RigidMotion& m, bool bead_part) const;
    void prescribeRim(const RigidMotion& m);   // bead nodes to the rigid motion
    void placeRigidly(const RigidMotion& at);  // every node moved with the rim to `at`
    double estimateCriticalStep(Part part = Part::Whole);
    void estimatePartSteps();                  // slow_ and fast_ crit and dt from the two parts' estimates
    void relaxAtRest(double max_duration);  // damped, rim held, until at rest
    double relaxationStepLength() const;    // the step relaxationStep() takes, s
    double relaxationStep(const RigidMotion& to);  // one step with the rim moving to `to`; its length
    void substep(double dt, const RigidMotion& rim_end);
    Eigen::Vector3d rimForce(int i) const;

    FeTyreParams p_;
    TyreMesh mesh_;
    MooneyRivlin rubber_, bead_rubber_;
    std::vector<int> rubber_elements_, bead_elements_;  // the mesh's hexahedra in each block, ascending
    Hex8Block hex_;
    std::optional<Hex8Block> bead_hex_;    // the bead region, when it has elements
    MembraneBlock membrane_;
    std::optional<GasCavity> gas_;         // rebuilt when the gas is re-charged
    std::optional<DeckContact> contact_;   // sized for the step, so built after it
    std::optional<RimContact> rim_contact_;  // with flanges; sized for the step too
    RimContactReport rim_reaction_;        // the rim contact's load on the wheel at the last evaluation
    std::vector<char> is_rim_;
    std::vector<Eigen::Vector3d> X_W_;         // reference positions, wheel frame
    std::vector<Eigen::Vector3d> x_, v_, a_, v_half_, f_int_, f_ext_, f_damp_;
    std::vector<double> m_, inv_m_;
    std::vector<Eigen::Vector3d> mode_;        // highest mode, power iteration's warm start
    std::vector<Eigen::Vector3d> mode_slow_, mode_fast_;  // the same for the two parts
    std::vector<Eigen::Vector3d> pi_x_, pi_f_, pi_f0_, pi_pe_;  // power iteration's work arrays
    int last_power_iterations_ = 0;
    unsigned power_estimates_ = 0;             // seeds the warm starts' random part
    unsigned part_estimates_ = 0;              // the same for the parts' estimates (subcycling)
    std::vector<Eigen::Vector3d> rim_before_;  // bead positions at the start of a step
    double dt_ = 0, dt_crit_ = 0;
    double strain_energy_ = 0, damping_dissipation_ = 0, rim_work_ = 0;
    double relax_damping_ = 0;                 // mass-proportional, 1/s (pre-launch only)
    bool carried_ = false;                     // frozen, moved rigidly with the rim
    std::vector<int> mirror_node_;             // node at each node's mirror position (empty: none)
    // Subcycling (split_): the bead region's free nodes (fast_nodes_) and
    // every node of a bead element (bead_nodes_); the slow part's node-update
    // mask (rim and fast nodes held). a_ holds the slow part's
    // accelerations (gravity in it), a_fast_ the bead region's; f_int_,
    // f_damp_ the slow part's forces, f_fast_int_, f_fast_damp_ the bead
    // region's; v_half_fast_ the fast and rim nodes' sub-step velocities.
    bool split_ = false;
    bool split_valid_ = false;                 // a_ and a_fast_ split at the present state
    std::vector<int> fast_nodes_, bead_nodes_;
    std::vector<char> not_slow_;
    std::vector<Eigen::Vector3d> a_fast_, f_fast_int_, f_fast_damp_, v_half_fast_, x_fast_start_, a_slow_start_;
    Hex8ForceResult fast_result_;              // the bead region's last evaluation
    double slow_dt_ = 0, slow_crit_ = 0, fast_dt_ = 0, fast_crit_ = 0;
    double penalty_step_ = 0;                  // the step the contacts' penalties are sized for
    FeTyreStatus status_;
    RigidMotion rim_;                          // the rim's current motion
};

}  // namespace catapult::fe

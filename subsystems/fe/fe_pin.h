#pragma once
/// The holdback's breaking pin in finite elements: a necked tension bar of
/// elastic–plastic metal with damage (ElastoPlastic, PlasticHex8Block), its
/// elements removed when their equivalent strain (Eq. 26) reaches ε_m, in
/// series with the holdback bar. The release of the holdback is the pin
/// breaking: nothing here knows a release load or time.
///
/// Frame: the pin's own, axis +x from the deck end (x = 0) to the fitting
/// end. The deck end face is clamped. The fitting end face is a rigid grip
/// (its nodes move together along x, laterally held) joined to the fitting
/// by the holdback bar, a spring of stiffness k_bar: the fitting's
/// displacement d along the holdback line (from the model) stretches the bar
/// by d − u_grip, and the bar's force k_bar·(d − u_grip) is the holdback's
/// pull on the nose gear. The grip's inertia is the end nodes' mass.
/// A quarter section (PinGeometry::quarter) carries a quarter of everything:
/// it is solved with symmetry planes y = 0 and z = 0 and a quarter of the
/// bar, and its forces and masses are reported for the whole pin.
///
/// Integration: central difference (velocity Verlet) at the stable step
/// safety·min(L/c) of Eq. 5 with lumped mass. Mass scaling: the pin's
/// tensioning is quasi-static (about 0.3 s against a first axial mode near
/// 0.05 ms), so where an element's own step L/c is below the target step,
/// its density is raised until it reaches it. Necking and fracture are not
/// quasi-static: once the neck softens the bar's stored energy drives the
/// grip within milliseconds, and a heavy grip holds the load up (measured in
/// the default launch, scaling to 20, 10, 5 µs throughout: fracture loads
/// 195.5, 182.3, 176.2 kN). So from the necking onset on (the largest
/// plastic strain of an element reaching the uniform strain ε_u, where
/// Considère's condition puts the peak load of a tensile bar) the scaling
/// is lowered to necking_time_step; the kinetic energy the lighter nodes
/// lose at the switch is booked as dissipated. The mass added is reported
/// (addedMass, and the largest, addedMassTensioning); tests show the
/// release does not depend on it.
///
/// Failure (seed §3.3.2, notes.md): the stress of an element is scaled by
/// 1 − D, D from the damage law of its equivalent strain; once that strain
/// reaches ε_m the element fails and its resistance is removed linearly over
/// removal_steps steps (100) while its mass stays. Regularisation of the
/// localisation: the equivalent strain that drives damage and failure is the
/// element strains averaged over a sphere of radius regularisation_length
/// (weights V_j·(1 − r²/ℓ²)², r between centroids in the reference), so that
/// the strain at fracture describes a material volume of that size and not
/// one element; 0 uses each element's own strain. The pin has broken when no
/// chain of live elements joins the grip to the deck face (separated()); the
/// bar's force on the fitting then goes with the removal of the last
/// elements: it is ramped out over removal_steps more steps, and the bar's
/// and the fitting-side fragment's energies are booked as dissipated (the
/// loose fragment's motion, with its scaled mass, is not physics anyone needs).
///
/// Energy: the work of the fitting on the bar equals the bar's energy, the
/// kinetic energy, the elastic energy of the elements and what plasticity,
/// damage, removal and viscosity dissipated (the internal work not stored),
/// to the central difference's accuracy (energies()).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "subsystems/fe/elastoplastic.h"
#include "subsystems/fe/pin_mesh.h"
#include "subsystems/fe/plastic_hex8.h"

namespace catapult::fe {

struct FePinParams {
    std::string name = "release element";  ///< for messages
    PinGeometry geometry;
    ElastoPlasticParams material;
    double bar_stiffness = 1.0e8;       ///< k_bar, the holdback bar and its fittings, N/m (> 0)
    double time_step = 10e-6;           ///< mass-scaling target step while tensioning, s (0: no mass scaling)
    double necking_time_step = 2e-6;    ///< the target from the necking onset on, s (0: the physical mass)
    double step_safety = 0.8;           ///< step over the smallest element step L/c
    double hourglass = 0.01;            ///< PlasticHex8Block's hourglass coefficient (see the pin test)
    double damping = 0.05;              ///< viscous β as a fraction of the step (ζ of the highest mode)
    double regularisation_length = 0.005;  ///< radius of the strain average for damage and failure, m (≥ 0)
    int removal_steps = 100;            ///< steps over which a failed element's resistance goes
    /// The ends held along x only, free laterally (with symmetry planes
    /// through the axis: a uniaxial specimen) instead of clamped (the deck
    /// face held, the grip rigid): for tests against closed forms.
    bool lateral_free_ends = false;
};

struct FePinEnergies {
    double work_in = 0;     ///< by the fitting on the bar, ∫F·ḋ, J
    double bar = 0;         ///< ½k_bar(d − u)², J
    double kinetic = 0;     ///< J
    double elastic = 0;     ///< elements' elastic and hourglass energy, J
    double dissipated = 0;  ///< internal work not stored (plastic, damage, removal, viscosity) + released at separation, J
    double residual() const { return work_in - bar - kinetic - elastic - dissipated; }
};

struct FePinStatus {
    double time = 0;                  ///< s
    double force = 0;                 ///< bar force on the fitting, tension positive, whole pin, N
    double resistance = 0;            ///< the elements' pull on the grip (internal forces), whole pin, N
    double grip_displacement = 0;     ///< u, m
    double elongation = 0;            ///< d, fitting displacement, m
    double max_equivalent_strain = 0; ///< largest regularised ε_eq of a live element
    double max_plastic_strain = 0;    ///< largest ε̄p
    int failed_elements = 0;          ///< elements that reached ε_m (being removed or gone)
    double first_failure_time = -1;   ///< s, < 0 before any
    double separation_time = -1;      ///< s, < 0 while a chain of live elements joins the ends
    double min_det_F = 1;             ///< smallest det F of a live element
};

class FePin final {
public:
    /// Throws std::invalid_argument naming the attribute for bad parameters
    /// (the mesh's and the material's own checks, and the pin's).
    explicit FePin(const FePinParams& p);
    /// On a mesh of one's own (its node sets as PinMesh's; p.geometry unused).
    FePin(const FePinParams& p, PinMesh mesh);

    /// Advance over [t, t + H] while the fitting moves linearly from where
    /// it is to elongation d1 (m); returns the mean bar force over the step
    /// (whole pin, N), which is also the work's: the fitting's work over the
    /// step is that force times d1 − d. Throws std::runtime_error naming the
    /// pin, the element and the time if a live element inverts.
    double advance(double H, double d1);

    /// Bring the pin to rest carrying the bar force F (N) from the unloaded
    /// state (elastic or not): the fitting is drawn until the bar carries F,
    /// then held while the vibration is relaxed away (kinetic damping).
    /// Returns the fitting's elongation d at which it does. The energy
    /// books start afresh afterwards (work_in counts from here).
    double preload(double force);

    double step() const { return dt_; }
    double time() const { return status_.time; }
    void setTime(double t) { status_.time = t; }
    bool separated() const { return status_.separation_time >= 0; }
    const FePinStatus& status() const { return status_; }
    FePinEnergies energies() const;

    /// The whole pin's physical mass and the mass added by scaling, kg.
    double physicalMass() const { return mass_physical_ / section_; }
    /// The lumped nodal masses summed (scaled), kg: eliminated elements keep theirs.
    double totalMass() const;
    double addedMass() const { return (mass_total_ - mass_physical_) / section_; }
    double addedMassTensioning() const { return added_tensioning_ / section_; }
    /// When the scaling was lowered at the necking onset, s (< 0: not yet).
    double neckingTime() const { return necking_time_; }
    /// The smallest element step L/c without scaling (the step a full-mass
    /// pin would need), s.
    double unscaledStep() const { return dt_unscaled_; }

    const PinMesh& mesh() const { return mesh_; }
    const PlasticHex8Block& block() const { return block_; }
    const std::vector<Eigen::Vector3d>& positions() const { return x_; }
    const FePinParams& params() const { return p_; }
    /// The regularised equivalent strain of element e (what failure sees).
    double drivingStrain(int e) const { return eq_reg_[e]; }
    /// Per element: 1 alive, in (0, 1) being removed, 0 gone.
    double survival(int e) const { return removal_[e]; }

private:
    void evaluate();                       // forces and accelerations at x_, grip at u_
    void scaleMasses(double target);       // densities for the target step, masses, dt_
    void substep(double dt, double d_end);
    void updateFailure();                  // regularised strains, damage, failures, removal
    bool endsJoined() const;               // a chain of live elements from the grip to the deck face

    FePinParams p_;
    PinMesh mesh_;
    ElastoPlastic material_;
    PlasticHex8Block block_;
    double section_ = 1;                   // share of the pin the mesh is
    double k_bar_ = 0;                     // the bar's share for the mesh, N/m
    std::vector<Eigen::Vector3d> X_, x_, v_, a_, f_;
    std::vector<double> m_;                // lumped (scaled) nodal masses
    std::vector<char> fixed_;              // bit 0/1/2: x/y/z held (clamped face, grip laterally, symmetry)
    std::vector<char> grip_;               // 1: a grip node (x with the grip)
    double grip_mass_ = 0, u_ = 0, ug_v_ = 0, ug_a_ = 0, d_ = 0;
    double bar_force_ = 0;                 // mesh share, N
    double release_ramp_ = 1;              // 1 until separated, then down to 0 over removal_steps
    double dt_ = 0, dt_unscaled_ = 0, mass_total_ = 0, mass_physical_ = 0;
    double added_tensioning_ = 0, necking_time_ = -1;
    std::vector<double> element_length_;   // reference L per element
    std::vector<double> removal_, damage_, eq_reg_;
    std::vector<int> failed_at_step_;      // −1 alive
    std::vector<std::vector<std::pair<int, double>>> neighbours_;  // regularisation weights (normalised)
    long step_count_ = 0;
    // Energy books (mesh share).
    double work_in_ = 0, internal_work_ = 0, released_ = 0, elastic_ = 0;
    std::vector<Eigen::Vector3d> f_prev_;  // internal forces at the last step (trapezoid rule)
    std::vector<Eigen::Vector3d> dx_;      // the drift of the step (work array)
    FePinStatus status_;
};

}  // namespace catapult::fe

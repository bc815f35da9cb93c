#pragma once
/// The model description: plain structs in SI units (m, kg, s, N, Pa, rad).
/// Filled by the XML reader (model/reader.h), consumed by the builder
/// (model/builder.h). Body axes B: origin at the CG, x forward, y port, z up.
#include <string>
#include <vector>

#include "subsystems/aerodynamics.h"
#include "subsystems/fe/membrane.h"
#include "subsystems/fe/mooney_rivlin.h"
#include "subsystems/analytic_tyre.h"
#include "subsystems/linear_motor.h"
#include "subsystems/oleo_strut.h"
#include "subsystems/release_element.h"
#include "subsystems/tail_bumper.h"

namespace catapult {

struct AircraftSpec {
    double mass = 20000;              ///< total, gear and wheels included, kg
    double Ixx = 1.40e5, Iyy = 1.70e5, Izz = 2.95e5, Ixz = 0;  ///< about the CG, kg·m²
    /// The CG's position along body x (forward) from the reference point the
    /// model's body positions are given from (gears, thrust point, tail
    /// bumper, the aerodynamic coefficients' moment centre, the bow's
    /// distance), m. readModel moves every one of them to be from the CG;
    /// the inertias stay as given (a shift d adds m·d² to Iyy: 50 kg·m² for
    /// 5 cm at 20 t, 0.03 % of it).
    double cg_x = 0;
    AeroParams aero;
    EngineParams engine;
    TailBumperParams tail_bumper;     ///< present only if the model has <tail_bumper>
};

/// The rubber of an FE tyre's bead region: the bead bundle, the apex filler
/// and the chafer over them, homogenised into one compressible Mooney–Rivlin
/// (<bead_rubber>, as <rubber>). Defaults (A): 20 times the tread rubber's
/// moduli (a shear modulus of 40 MPa: apex compounds are 10 to 15 times
/// stiffer than tread compounds, and the steel bead bundle stiffer still),
/// 2000 kg/m^3 (rubber with the bundle's steel).
struct BeadRubberSpec : fe::MooneyRivlinParams {
    BeadRubberSpec() {
        A = 16e6;
        B = 4e6;
        density = 2000;
    }
};

/// The finite-element tyre of a gear's wheels (full fidelity): mesh density
/// and thicknesses, the rubber (Eq. 23), the fabric layer and the tread's
/// contact with the deck (Eqs. 6–17). The outer and rim radii, the section
/// width, the inflation pressure and the friction come from the gear's tyre.
struct FeTyreSpec {
    double mesh_outer_radius = 0.0;    ///< the tyre's outer_radius as written (the mesh's); 0: the tyre's
    double rim_width = 0.0;            ///< between the rim flanges, m (0: 0.7 of the section width)
    double tread_thickness = 0.020;    ///< rubber at the crown, m
    double carcass_thickness = 0.010;  ///< sidewall rubber, m
    double bead_thickness = 0.0;       ///< each bead, axially, m (0: carcass_thickness)
    int elements_around = 72;         ///< converged to 1.2 % at rated deflection (tests/fe)
    int elements_across = 16;
    int elements_through = 1;
    fe::MooneyRivlinParams rubber;
    double rubber_damping = 0.0;       ///< stiffness-proportional damping β (hysteresis), s
    fe::MembraneMaterial fabric;
    double penalty_scale = 0.1;        ///< contact penalty scale n of Eq. 13
    double stiffening = 1.0;           ///< ε of Eq. 11 (1: linear penalty)
    double contact_thickness = 5e-3;   ///< H_cont of Eq. 11, m
    double contact_damping = 0.1;      ///< ξ of Eq. 12, fraction of critical
    double flange_height = 0.0;        ///< the rim flanges above the seat, m (0: no rim contact)
    double flange_thickness = 0.010;   ///< the flanges' axial thickness, m
    double bead_height = 0.0;          ///< the bead region's extent above the seat, m (0: none)
    BeadRubberSpec bead_rubber;        ///< its rubber
};

struct GearSpec {
    std::string name;                 ///< nose, main_left, main_right
    double x = 0, y = 0, z = 0;       ///< strut top (attachment) in body axes, m
    double length = 1.5;              ///< attachment to axle, fully extended, along the strut, m
    double rake = 0;                  ///< strut axis tilt from body −z, top leaning aft positive, rad
    double unsprung_mass = 60;        ///< piston, axle, brakes (wheels excluded), kg
    int wheels = 1;                   ///< 1 or 2 (twin, on either side of the axle centre)
    double wheel_spacing = 0.0;       ///< distance between twin wheel centres, m
    OleoStrutParams oleo;
    AnalyticTyreParams tyre;
    FeTyreSpec fe_tyre;
};

struct LaunchBarSpec {
    double length = 0.90;             ///< pivot to shuttle engagement, m
    double mass = 0.40e2;             ///< kg
    double angle = 0.6108652;         ///< to the deck in the tensioned hook-up, rad
    double pivot_x = 0.25;            ///< pivot on the nose strut cylinder, ahead of the fully extended axle, m
    double pivot_z = 0.0;             ///< above the fully extended axle, m
    double retract_stiffness = 2.0e4; ///< uplock spring after separation, N·m/rad
    double retract_damping = 2.0e3;   ///< N·m·s/rad
};

/// The finite-element breaking pin (full fidelity): its shape beyond the
/// neck, the mesh and the explicit integration (fe::FePinParams). The neck
/// and the material are the release element's.
struct FePinSpec {
    double bar_diameter = 0.032;         ///< the shanks either side of the neck, m
    double transition_length = 0.012;    ///< neck to shank (a cosine profile), m
    double shank_length = 0.016;         ///< each shank, m
    int core = 2, ring = 1;              ///< section: elements along the core square's edge, and around it
    int along_neck = 8, along_transition = 3, along_shank = 2;
    bool quarter = true;                 ///< a quarter section with symmetry planes (else the full section)
    double time_step = 10e-6;            ///< mass-scaling target step while tensioning, s (0: none)
    double necking_time_step = 2e-6;     ///< the target from the necking onset on, s (0: none)
    double hourglass = 0.01;             ///< hourglass coefficient (the pin test: at 0.05 the coarse neck peaks 6 % above σ_u·A)
    double damping = 0.05;               ///< viscous damping of the highest mode, fraction of critical
    double regularisation_length = 5e-3;  ///< radius of the strain average for damage and failure, m
};

/// The holdback runs from the fitting on the nose gear piston aft and down to
/// an anchor on the deck; its angle follows from the hook-up geometry.
struct HoldbackSpec {
    double fitting_x = -0.20;         ///< holdback fitting on the nose strut cylinder, behind the fully extended axle, m
    double fitting_z = 0.05;          ///< above the fully extended axle, m
    double length = 1.2;              ///< fitting to the deck anchor (on the deck, aft), m
    ReleaseElementParams element;
    FePinSpec fe_pin;
    /// <release_element pin_calibration>: pinCalibrationHash (model/fe_pin.h)
    /// of the FE pin the element's pull and fracture rows were written from
    /// ("" if none): rows of another pin are stale.
    std::string pin_calibration;
};

struct CatapultSpec {
    double power_stroke = 91.0;       ///< m
    double track_length = 103.0;      ///< m (brake run beyond the power stroke)
    double shuttle_mass = 3000;       ///< kg
    double end_speed = 75.0;          ///< launch setting: commanded end speed, m/s
    double shuttle_friction = 0.0;    ///< shuttle rolling resistance, N
    LinearMotorParams motor;
    ThrustProfileParams profile;      ///< hold_force set from end_speed if hold_force ≤ 0
    ShuttleBrakeParams brake;
};

struct DeckSpec {
    double wind_over_deck = 0;        ///< headwind along the track, m/s
    double bow_x = 110.0;             ///< bow edge, deck X (from the CG at hook-up), m
    double bow_radius = 2.0;          ///< rounding of the bow edge, m
    double gravity = 9.80665;         ///< m/s²
};

enum class Fidelity { Reduced, Full };

struct SimulationSpec {
    double t_end = 5.0;               ///< s
    double output_interval = 1e-3;    ///< s
    double accuracy = 1e-5;           ///< integrator relative accuracy
    double max_step = 5e-3;           ///< s
    double coupling_step = 1e-4;      ///< macro step H of the FE–multibody coupling, s
    double fe_step_safety = 0.9;      ///< the FE step over its stable step (Eq. 5)
    /// The tyres' bead regions at their own shorter step inside the rest's
    /// (fe::FeTyreParams::subcycle_bead); `fe_subcycling`.
    bool fe_subcycle_beads = true;
    Fidelity fidelity = Fidelity::Reduced;
};

struct ModelSpec {
    std::string source;               ///< file the model came from (for messages)
    AircraftSpec aircraft;
    std::vector<GearSpec> gears;      ///< nose first, then main_left, main_right
    LaunchBarSpec launch_bar;
    HoldbackSpec holdback;
    CatapultSpec catapult;
    DeckSpec deck;
    SimulationSpec simulation;

    const GearSpec& gear(const std::string& name) const;
};

}  // namespace catapult

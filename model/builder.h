#pragma once
/// Turns a ModelSpec into the Simbody multibody system of architecture.md:
///   deck ── shuttle (Slider along X) ── bar tip (Translation, locked while
///   engaged) ── launch bar (Ball about the tip) ── fuselage (Pin about the
///   bar pivot) ── gear pistons (Slider along the strut) ── wheels (Pin);
///   holdback: fitting on the nose strut cylinder ─ deck anchor (force element)
/// and solves the tensioned hook-up: every constraint assembled, the launch
/// bar at its specified angle, the aircraft in static equilibrium under full
/// thrust, take-tension and the holdback, all before t = 0.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/spec.h"
#include "subsystems/airframe_force.h"
#include "subsystems/catapult_force.h"
#include "subsystems/gear_force.h"
#include "subsystems/holdback_force.h"
#include "subsystems/tail_bumper_force.h"

namespace catapult {

/// Strut axis in body axes, pointing up (compression): (−sin r, 0, cos r).
SimTK::UnitVec3 strutAxis(double rake);
/// The gear's axle with the strut fully extended, body axes, m.
SimTK::Vec3 axleExtended(const GearSpec& g);
/// Pitch of the body x axis above the deck plane (rad, nose up +).
double pitchAngle(const SimTK::Rotation& R_GB);

/// Options for the pre-launch phases (used while solving the hook-up).
struct BuildOptions {
    double tow_height = 0.2;     ///< shuttle engagement point above the deck, m
    double load_factor = 1.0;    ///< share of the engine's thrust and the take-tension applied
    /// Full fidelity: the wheels' tyres are FE tyres outside Simbody, whose
    /// held loads the gears apply; each wheel body then carries only the
    /// wheel and the tyre's bead nodes: per gear, the FE tyre's free mass (kg)
    /// and spin inertia (kg·m²) are taken off the gear's tyre mass and
    /// spin_inertia.
    bool fe_tyres = false;
    std::vector<double> fe_free_mass, fe_free_spin_inertia;  ///< per gear
};

class LaunchModel {
public:
    /// extend: called before the topology is realized, e.g. to add the
    /// launch driver's event handlers to the system.
    LaunchModel(const ModelSpec& spec, const BuildOptions& options,
                const std::function<void(LaunchModel&)>& extend = {});
    LaunchModel(const LaunchModel&) = delete;
    LaunchModel& operator=(const LaunchModel&) = delete;

    ModelSpec spec;
    BuildOptions options;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter;
    SimTK::GeneralForceSubsystem forces;
    SimTK::Force::Gravity gravity;

    SimTK::MobilizedBody::Slider shuttle;
    SimTK::MobilizedBody::Translation bar_tip;  ///< the bar's shoe in the shuttle
    SimTK::MobilizedBody::Ball launch_bar;      ///< body origin at the pivot, x to the tip
    SimTK::MobilizedBody::Pin pivot;            ///< the fuselage on the bar's pivot
    SimTK::MobilizedBody fuselage;              ///< the same mobilized body as pivot
    std::vector<SimTK::MobilizedBody::Slider> pistons;       ///< per gear
    std::vector<std::vector<SimTK::MobilizedBody>> wheels;   ///< per gear

    std::vector<const GearForce*> gears;  ///< nose, main_left, main_right
    const HoldbackForce* holdback = nullptr;
    const CatapultForce* catapult = nullptr;
    const AirframeForce* airframe = nullptr;
    const TailBumperForce* tail_bumper = nullptr;  ///< null when the model has none

    SimTK::Vec3 pivot_P;          ///< launch bar pivot on the fuselage (nose strut cylinder)
    double fuselage_mass = 0;

    /// Launch bar angle to the deck (rad) and its axial force (N, tension +;
    /// needs Acceleration stage).
    double launchBarAngle(const SimTK::State& s) const;
    double launchBarForce(const SimTK::State& s) const;
    /// Force of the shuttle on the bar's tip, deck axes, N (Acceleration stage).
    SimTK::Vec3 engagementForce(const SimTK::State& s) const;
    bool engaged(const SimTK::State& s) const { return bar_tip.isLocked(s); }
    /// Pose the aircraft: the fuselage at X_GB (in the symmetry plane, pitch
    /// θ = pitchAngle(X_GB.R())) with the bar's tip on the shuttle at the tow
    /// height, the bar on its forward-pointing branch. Throws InputError when
    /// the bar cannot reach the shuttle.
    void setEngagedPose(SimTK::State& s, const SimTK::Transform& X_GB) const;
    /// Potential energy of gravity, J (zero at the deck).
    double gravityEnergy(const SimTK::State& s) const;
    /// Elastic energy stored in struts, tyres, the holdback and the tail bumper, J.
    double storedEnergy(const SimTK::State& s) const;
};

/// The tensioned hook-up: the model and its state at t = 0.
struct Hookup {
    std::unique_ptr<LaunchModel> model;
    SimTK::State state;
    double tow_height = 0;        ///< m
    double shuttle_start = 0;     ///< shuttle coordinate at t = 0, m
    int iterations = 0;
};

/// Copy the mechanical state (q, u, z) and the holdback's geometry and
/// history from a state of another LaunchModel of the same spec.
SimTK::State transferState(const LaunchModel& to, const LaunchModel& from, const SimTK::State& s);

/// Solve the hook-up; throws InputError when the launch bar angle cannot be
/// assembled and std::runtime_error when the static solve fails.
Hookup solveHookup(const ModelSpec& spec);

/// Hold force of the catapult's launch setting: the constant force that, with
/// the nominal static thrust, gives the commanded end speed over the power
/// stroke to the aircraft and shuttle (no losses counted, as a launch officer's
/// setting).
double launchSettingHoldForce(const ModelSpec& spec);

}  // namespace catapult

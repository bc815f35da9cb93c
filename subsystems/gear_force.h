#pragma once
/// Simbody adapter for one landing gear: the oleo strut (OleoStrut) acting
/// along the piston's slider and the tyres of its wheels against the deck.
/// Thin: it reads the state, calls the laws, applies the results, and writes
/// the derivatives of its z block
///   [κ₀, α₀, κ₁, α₁, …, D_strut, D_tyre, W_fe]
/// (tyre slip states, the energy the strut and the analytic tyres
/// dissipated, and the work of finite-element tyres on the wheels, J).
///
/// Tyres are either analytic (AnalyticTyre, reduced fidelity) or finite
/// element (full fidelity): then the FE tyres live outside Simbody and hand
/// their mean wrench over each coupling step to the gear, which holds it
/// (a discrete variable, so a restored State reproduces the run) and applies
/// it to the wheels through the next step (zero-order hold).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Simbody.h>

#include "subsystems/analytic_tyre.h"
#include "subsystems/deck_surface.h"
#include "subsystems/oleo_strut.h"
#include "subsystems/z_block.h"

namespace catapult {

struct GearReport {
    double stroke = 0, stroke_rate = 0;   ///< m, m/s (compression positive)
    OleoStrutForces strut;                ///< N
    double side_load = 0;                 ///< N
    double normal = 0;                    ///< deck normal force, all wheels, N
    double max_deflection = -1;           ///< largest tyre deflection (negative: airborne), m
    int wheels = 0;
    std::array<TyreContact, 2> tyres{};   ///< the first `wheels` are used
    double stored_energy = 0;             ///< gas + end stops + tyre radial, J (report() only)
    double dissipated_strut = 0, dissipated_tyre = 0;  ///< J (integrals)
    double dissipation_rate = 0;          ///< W
};

/// The held load of one FE tyre on its wheel (deck axes), and what it saw.
/// A tyre pressed down to its rim: its deflection past the section height
/// (outer_radius − rim_radius), where the analytic tyre's law ends.
struct TyreOnRim {
    int wheel = 0;           ///< 0-based
    double deflection = 0;   ///< m
    double limit = 0;        ///< outer_radius − rim_radius, m
};

struct HeldTyreLoad {
    SimTK::Vec3 force{0};       ///< on the wheel centre, N
    SimTK::Vec3 moment{0};      ///< about the wheel centre, N·m
    double deck_load = 0;       ///< Σ normal contact forces on the deck, N
    int nodes_in_contact = 0;
};

class GearForce final : public SimTK::Force::Custom::Implementation {
public:
    /// At most two wheels (the reader enforces it). The bearing side load is
    /// the tyres' force normal to the strut (the launch bar and holdback load
    /// the cylinder, not the bearings).
    GearForce(std::string name, const SimTK::GeneralForceSubsystem& forces,
              const SimTK::MobilizedBody& fuselage, const SimTK::MobilizedBody::Slider& piston,
              std::vector<SimTK::MobilizedBody> wheels, const SimTK::UnitVec3& axis_B,
              const OleoStrutParams& strut, const AnalyticTyreParams& tyre, DeckSurface deck,
              bool fe_tyres = false);

    bool feTyres() const { return fe_tyres_; }
    /// FE tyres: the load held through the next coupling step.
    const HeldTyreLoad& heldLoad(const SimTK::State& s, int wheel) const;
    void setHeldLoad(SimTK::State& s, int wheel, const HeldTyreLoad& load) const;
    /// FE tyres: the work of the held loads on the wheels so far, J.
    double feWork(const SimTK::State& s) const;

    GearReport report(const SimTK::State& s) const;
    /// Largest tyre deflection (negative: airborne), m; Position stage, cheap
    /// (the lift-off witness).
    double maxDeflection(const SimTK::State& s) const;
    /// The wheel of report r pressed deepest past its rim, if any (ties:
    /// the first): one rule for the hook-up (bad input) and the run (a
    /// failed run).
    std::optional<TyreOnRim> tyreOnRim(const GearReport& r) const;
    /// The tyres' section height, outer_radius − rim_radius (the unloaded
    /// radius deflections count from), m.
    double sectionHeight() const { return tyre_.params().outer_radius - tyre_.params().rim_radius; }
    const std::string& name() const { return name_; }
    const OleoStrut& strut() const { return strut_; }
    const AnalyticTyre& tyre() const { return tyre_; }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    struct Wheel {
        SimTK::Vec3 p, v;          // centre position and velocity, ground
        SimTK::Vec3 axle;          // axle direction, ground
        double omega;              // absolute spin about the axle
        TyreContact c;
        SimTK::Vec3 F;             // force on the wheel centre, ground
    };
    static constexpr int kMaxWheels = 2;
    // Forces and dissipation rate, no stored energies (not needed to step).
    void evaluate(const SimTK::State& s, GearReport& r, std::array<Wheel, kMaxWheels>& w) const;

    std::string name_;
    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody fuselage_;
    SimTK::MobilizedBody::Slider piston_;
    std::vector<SimTK::MobilizedBody> wheels_;
    SimTK::UnitVec3 axis_B_;
    OleoStrut strut_;
    AnalyticTyre tyre_;
    DeckSurface deck_;
    bool fe_tyres_ = false;
    ZBlock z_;
    mutable SimTK::DiscreteVariableIndex held_ix_;
};

}  // namespace catapult

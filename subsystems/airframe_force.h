#pragma once
/// Simbody adapter for the aerodynamic loads (Aerodynamics, Eq. 18) and the
/// engine thrust (engineThrust) on the fuselage. Wind over deck is a headwind
/// along −X of the deck. z block: [W_aero, W_thrust], J.
#include <Simbody.h>

#include "subsystems/aerodynamics.h"
#include "subsystems/z_block.h"

namespace catapult {

struct AirframeReport {
    AeroLoads aero;
    ThrustLoads thrust;
    SimTK::Vec3 aero_force_G{0}, thrust_force_G{0};
    double work_aero = 0, work_thrust = 0;
};

class AirframeForce final : public SimTK::Force::Custom::Implementation {
public:
    AirframeForce(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& fuselage,
                  const AeroParams& aero, const EngineParams& engine, double wind_over_deck);

    AirframeReport report(const SimTK::State& s) const;

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    struct Applied { AirframeReport r; SimTK::Vec3 torque_G{0}; double P_aero = 0, P_thrust = 0; };
    Applied evaluate(const SimTK::State& s) const;

    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody fuselage_;
    Aerodynamics aero_;
    EngineParams engine_;
    double wind_;
    ZBlock z_;
};

}  // namespace catapult

#pragma once
/// Simbody adapter for the catapult: the linear motor (LinearMotor) under its
/// thrust controller drives the shuttle slider until the end of the power
/// stroke; from then the brake stops the shuttle. The stroke-end flag is a
/// discrete variable set by the stroke-end witness (launch driver).
/// z block: [W_motor, D_brake, E_copper], J.
#include <Simbody.h>

#include "subsystems/linear_motor.h"
#include "subsystems/z_block.h"

namespace catapult {

struct CatapultReport {
    MotorOperatingPoint motor;
    double commanded = 0;     ///< programmed thrust, N
    double brake = 0;         ///< brake force on the shuttle, N
    double force = 0;         ///< net force applied to the shuttle (motor + brake), N
    double travel = 0, speed = 0;
    double work_motor = 0, dissipated_brake = 0, copper_loss = 0;
    bool stroke_ended = false;
};

class CatapultForce final : public SimTK::Force::Custom::Implementation {
public:
    CatapultForce(const SimTK::GeneralForceSubsystem& forces,
                  const SimTK::MobilizedBody::Slider& shuttle, const LinearMotorParams& motor,
                  const ThrustProfileParams& profile, const ShuttleBrakeParams& brake);

    CatapultReport report(const SimTK::State& s) const;
    bool strokeEnded(const SimTK::State& s) const;
    void setStrokeEnded(SimTK::State& s, bool ended) const;
    const ThrustProfileParams& profile() const { return profile_; }

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override { return 0; }
    void realizeTopology(SimTK::State& s) const override;

private:
    const SimTK::GeneralForceSubsystem& forces_;
    SimTK::MobilizedBody::Slider shuttle_;
    LinearMotor motor_;
    ThrustProfileParams profile_;
    ShuttleBrakeParams brake_;
    ZBlock z_;
    mutable SimTK::DiscreteVariableIndex ended_ix_;
};

}  // namespace catapult

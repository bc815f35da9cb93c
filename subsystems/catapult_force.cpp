#include "subsystems/catapult_force.h"

namespace catapult {

using namespace SimTK;

CatapultForce::CatapultForce(const GeneralForceSubsystem& forces,
                             const MobilizedBody::Slider& shuttle, const LinearMotorParams& motor,
                             const ThrustProfileParams& profile, const ShuttleBrakeParams& brake)
    : forces_(forces), shuttle_(shuttle), motor_(motor), profile_(profile), brake_(brake) {}

void CatapultForce::realizeTopology(State& s) const {
    const SubsystemIndex sub = forces_.getMySubsystemIndex();
    z_.allocate(s, sub, 3);
    ended_ix_ = s.allocateDiscreteVariable(sub, Stage::Dynamics, new Value<bool>(false));
}

bool CatapultForce::strokeEnded(const State& s) const {
    return Value<bool>::downcast(s.getDiscreteVariable(forces_.getMySubsystemIndex(), ended_ix_)).get();
}

void CatapultForce::setStrokeEnded(State& s, bool ended) const {
    Value<bool>::updDowncast(s.updDiscreteVariable(forces_.getMySubsystemIndex(), ended_ix_)).upd() = ended;
}

CatapultReport CatapultForce::report(const State& s) const {
    CatapultReport r;
    r.travel = shuttle_.getOneQ(s, 0);
    r.speed = shuttle_.getOneU(s, 0);
    r.stroke_ended = strokeEnded(s);
    if (!r.stroke_ended) {
        r.commanded = programmedThrust(profile_, s.getTime());
        r.motor = motor_.control(r.speed, r.commanded);
    } else {
        r.brake = shuttleBrakeForce(brake_, r.speed);
    }
    r.force = r.motor.force + r.brake;
    r.work_motor = z_.value(s, 0);
    r.dissipated_brake = z_.value(s, 1);
    r.copper_loss = z_.value(s, 2);
    return r;
}

void CatapultForce::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                              Vector& mobilityForces) const {
    const CatapultReport r = report(s);
    shuttle_.applyOneMobilityForce(s, 0, r.force, mobilityForces);
    z_.deriv(s, 0) = r.motor.force * r.speed;
    z_.deriv(s, 1) = -r.brake * r.speed;
    z_.deriv(s, 2) = r.motor.copper_loss;
}

}  // namespace catapult

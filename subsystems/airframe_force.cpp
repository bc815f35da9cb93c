#include "subsystems/airframe_force.h"

namespace catapult {

using namespace SimTK;

AirframeForce::AirframeForce(const GeneralForceSubsystem& forces, const MobilizedBody& fuselage,
                             const AeroParams& aero, const EngineParams& engine,
                             double wind_over_deck)
    : forces_(forces), fuselage_(fuselage), aero_(aero), engine_(engine), wind_(wind_over_deck) {}

void AirframeForce::realizeTopology(State& s) const {
    z_.allocate(s, forces_.getMySubsystemIndex(), 2);
}

AirframeForce::Applied AirframeForce::evaluate(const State& s) const {
    Applied a;
    const Rotation& R_GB = fuselage_.getBodyRotation(s);
    const Vec3 v_G = fuselage_.getBodyOriginVelocity(s);  // body origin = CG
    const Vec3 w_G = fuselage_.getBodyAngularVelocity(s);
    // The air's velocity at the aerodynamic reference point (the CG unless
    // the CG is shifted from it).
    const Vec3 r_ref_G = R_GB * Vec3(aero_.params().ref_x, 0, 0);
    const Vec3 v_air_G = v_G + w_G % r_ref_G + Vec3(wind_, 0, 0);  // headwind: air moves along −X
    const Vec3 v_B = ~R_GB * v_air_G;
    const Vec3 w_B = ~R_GB * w_G;
    const double q_nose_up = -w_B[1];  // body y is port: nose up is −ω_y
    a.r.aero = aero_.loads(v_B[0], v_B[1], v_B[2], q_nose_up);
    a.r.thrust = engineThrust(engine_, a.r.aero.airspeed);
    a.r.aero_force_G = R_GB * Vec3(a.r.aero.X, a.r.aero.Y, a.r.aero.Z);
    a.r.thrust_force_G = R_GB * Vec3(a.r.thrust.Fx, 0, a.r.thrust.Fz);
    // Nose-up moments are negative about body y; the aerodynamic force at
    // the reference point r = (ref_x, 0, 0) adds r × F about the CG.
    const Vec3 lever_B = Vec3(aero_.params().ref_x, 0, 0) % Vec3(a.r.aero.X, a.r.aero.Y, a.r.aero.Z);
    const Vec3 aero_torque_G = R_GB * (Vec3(a.r.aero.L, -a.r.aero.M, a.r.aero.N) + lever_B);
    a.torque_G = aero_torque_G + R_GB * Vec3(0, -a.r.thrust.M, 0);
    const Vec3 thrust_torque_G = R_GB * Vec3(0, -a.r.thrust.M, 0);
    a.P_aero = dot(a.r.aero_force_G, v_G) + dot(aero_torque_G, w_G);
    a.P_thrust = dot(a.r.thrust_force_G, v_G) + dot(thrust_torque_G, w_G);
    a.r.work_aero = z_.value(s, 0);
    a.r.work_thrust = z_.value(s, 1);
    return a;
}

AirframeReport AirframeForce::report(const State& s) const { return evaluate(s).r; }

void AirframeForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                              Vector&) const {
    const Applied a = evaluate(s);
    fuselage_.applyBodyForce(s, SpatialVec(a.torque_G, a.r.aero_force_G + a.r.thrust_force_G),
                             bodyForces);
    z_.deriv(s, 0) = a.P_aero;
    z_.deriv(s, 1) = a.P_thrust;
}

}  // namespace catapult

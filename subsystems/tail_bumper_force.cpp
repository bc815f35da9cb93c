#include "subsystems/tail_bumper_force.h"

namespace catapult {

using namespace SimTK;

TailBumperForce::TailBumperForce(const GeneralForceSubsystem& forces, const MobilizedBody& fuselage,
                                 const TailBumperParams& p, DeckSurface deck)
    : forces_(forces), fuselage_(fuselage), point_B_(p.x, p.y, p.z), law_(p), deck_(deck) {}

void TailBumperForce::realizeTopology(State& s) const {
    z_.allocate(s, forces_.getMySubsystemIndex(), 1);
}

double TailBumperForce::clearance(const State& s) const {
    const Vec3 p = fuselage_.findStationLocationInGround(s, point_B_);
    return p[2] - deck_.height(p[0]);
}

TailBumperReport TailBumperForce::report(const State& s) const {
    TailBumperReport r;
    const Vec3 p = fuselage_.findStationLocationInGround(s, point_B_);
    const Vec3 v = fuselage_.findStationVelocityInGround(s, point_B_);
    const double slope = deck_.slope(p[0]);
    r.clearance = p[2] - deck_.height(p[0]);
    r.contact = law_.contact(r.clearance, v[2] - slope * v[0], v[0]);
    r.dissipated = z_.value(s, 0);
    return r;
}

void TailBumperForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                                Vector&) const {
    const TailBumperReport r = report(s);
    z_.deriv(s, 0) = r.contact.dissipation_rate;
    if (r.contact.normal == 0.0 && r.contact.friction == 0.0) return;
    const double slope = deck_.slope(fuselage_.findStationLocationInGround(s, point_B_)[0]);
    const Vec3 F(r.contact.friction - r.contact.normal * slope, 0, r.contact.normal);
    fuselage_.applyForceToBodyPoint(s, point_B_, F, bodyForces);
}

}  // namespace catapult

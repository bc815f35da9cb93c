#include "subsystems/holdback_force.h"

namespace catapult {

using namespace SimTK;

HoldbackForce::HoldbackForce(const GeneralForceSubsystem& forces, const MobilizedBody& piston,
                             const Vec3& fitting_P, const ReleaseElementParams& element)
    : forces_(forces), piston_(piston), fitting_P_(fitting_P), element_(element) {}

void HoldbackForce::realizeTopology(State& s) const {
    const SubsystemIndex sub = forces_.getMySubsystemIndex();
    z_.allocate(s, sub, 1);
    geometry_ix_ = s.allocateDiscreteVariable(sub, Stage::Instance,
                                              new Value<HoldbackGeometry>(HoldbackGeometry{}));
    history_ix_ = s.allocateAutoUpdateDiscreteVariable(
        sub, Stage::Dynamics, new Value<ReleaseElementHistory>(ReleaseElementHistory{}),
        Stage::Velocity);
    held_ix_ = s.allocateDiscreteVariable(sub, Stage::Dynamics, new Value<HeldHoldbackLoad>(HeldHoldbackLoad{}));
}

const HeldHoldbackLoad& HoldbackForce::heldLoad(const State& s) const {
    return Value<HeldHoldbackLoad>::downcast(s.getDiscreteVariable(forces_.getMySubsystemIndex(), held_ix_)).get();
}

void HoldbackForce::setHeldLoad(State& s, const HeldHoldbackLoad& load) const {
    Value<HeldHoldbackLoad>::updDowncast(s.updDiscreteVariable(forces_.getMySubsystemIndex(), held_ix_)).upd() = load;
}

const HoldbackGeometry& HoldbackForce::geometry(const State& s) const {
    return Value<HoldbackGeometry>::downcast(
               s.getDiscreteVariable(forces_.getMySubsystemIndex(), geometry_ix_)).get();
}

void HoldbackForce::setGeometry(State& s, const HoldbackGeometry& g) const {
    Value<HoldbackGeometry>::updDowncast(
        s.updDiscreteVariable(forces_.getMySubsystemIndex(), geometry_ix_)).upd() = g;
}

const ReleaseElementHistory& HoldbackForce::history(const State& s) const {
    return Value<ReleaseElementHistory>::downcast(
               s.getDiscreteVariable(forces_.getMySubsystemIndex(), history_ix_)).get();
}

void HoldbackForce::setHistory(State& s, const ReleaseElementHistory& h) const {
    Value<ReleaseElementHistory>::updDowncast(
        s.updDiscreteVariable(forces_.getMySubsystemIndex(), history_ix_)).upd() = h;
}

void HoldbackForce::markFailed(State& s, double t) const {
    auto& h = Value<ReleaseElementHistory>::updDowncast(
                  s.updDiscreteVariable(forces_.getMySubsystemIndex(), history_ix_)).upd();
    if (h.failure_time < 0) h.failure_time = t;
}

HoldbackReport HoldbackForce::report(const State& s) const {
    HoldbackReport r;
    const HoldbackGeometry& g = geometry(s);
    r.fitting_G = fittingLocation(s);
    r.work_in = z_.value(s, 0);
    r.element.fracture_margin = -element_.params().fracture_strain;  // unloaded: as far from fracture as ε = 0
    if (!g.attached) return r;
    const Vec3 d = r.fitting_G - g.anchor_G;  // anchor → fitting
    const double L = d.norm();
    const UnitVec3 e(d);
    r.elongation = L - g.rest_length;
    r.elongation_rate = dot(piston_.findStationVelocityInGround(s, fitting_P_), Vec3(e));
    const HeldHoldbackLoad& held = heldLoad(s);
    if (held.active) {
        r.element.force = held.force;
        r.element.strain = held.strain;
        r.element.fracture_margin = held.strain - element_.params().fracture_strain;
    } else {
        r.element = element_.evaluate(r.elongation, s.getTime(), history(s));
    }
    r.force_on_fitting_G = -r.element.force * Vec3(e);  // tension pulls the fitting to the anchor
    return r;
}

void HoldbackForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                              Vector&) const {
    const HoldbackReport r = report(s);
    piston_.applyForceToBodyPoint(s, fitting_P_, r.force_on_fitting_G, bodyForces);
    z_.deriv(s, 0) = r.element.force * r.elongation_rate;
    // Commit the history for the end of this step (auto-update variable);
    // with the FE pin holding the load the lumped element's stays as it is.
    const SubsystemIndex sub = forces_.getMySubsystemIndex();
    auto& next = Value<ReleaseElementHistory>::updDowncast(
                     s.updDiscreteVarUpdateValue(sub, history_ix_)).upd();
    next = heldLoad(s).active ? history(s) : element_.commit(history(s), r.element, s.getTime());
    s.markDiscreteVarUpdateValueRealized(sub, history_ix_);
}

}  // namespace catapult

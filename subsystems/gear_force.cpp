#include "subsystems/gear_force.h"

#include <cmath>
#include <stdexcept>

namespace catapult {

using namespace SimTK;

GearForce::GearForce(std::string name, const GeneralForceSubsystem& forces,
                     const MobilizedBody& fuselage, const MobilizedBody::Slider& piston,
                     std::vector<MobilizedBody> wheels, const UnitVec3& axis_B,
                     const OleoStrutParams& strut, const AnalyticTyreParams& tyre, DeckSurface deck,
                     bool fe_tyres)
    : name_(std::move(name)), forces_(forces), fuselage_(fuselage), piston_(piston),
      wheels_(std::move(wheels)), axis_B_(axis_B), strut_(strut), tyre_(tyre), deck_(deck),
      fe_tyres_(fe_tyres) {
    if (wheels_.empty() || wheels_.size() > kMaxWheels)
        throw std::invalid_argument("gear " + name_ + ": one or two wheels");
}

void GearForce::realizeTopology(State& s) const {
    z_.allocate(s, forces_.getMySubsystemIndex(), 2 * static_cast<int>(wheels_.size()) + 3);
    held_ix_ = s.allocateDiscreteVariable(forces_.getMySubsystemIndex(), Stage::Dynamics,
                                          new Value<std::array<HeldTyreLoad, kMaxWheels>>());
}

const HeldTyreLoad& GearForce::heldLoad(const State& s, int wheel) const {
    return Value<std::array<HeldTyreLoad, kMaxWheels>>::downcast(
               s.getDiscreteVariable(forces_.getMySubsystemIndex(), held_ix_)).get()[wheel];
}

void GearForce::setHeldLoad(State& s, int wheel, const HeldTyreLoad& load) const {
    Value<std::array<HeldTyreLoad, kMaxWheels>>::updDowncast(
        s.updDiscreteVariable(forces_.getMySubsystemIndex(), held_ix_)).upd()[wheel] = load;
}

double GearForce::feWork(const State& s) const { return z_.value(s, 2 * static_cast<int>(wheels_.size()) + 2); }

void GearForce::evaluate(const State& s, GearReport& r, std::array<Wheel, kMaxWheels>& w) const {
    const int nw = static_cast<int>(wheels_.size());
    r.wheels = nw;
    r.stroke = piston_.getOneQ(s, 0);
    r.stroke_rate = piston_.getOneU(s, 0);
    r.normal = 0;
    r.max_deflection = -1e9;
    r.dissipation_rate = 0;
    Vec3 F_lower(0);
    for (int i = 0; i < nw; ++i) {
        Wheel& wh = w[i];
        const MobilizedBody& b = wheels_[i];
        wh.p = b.getBodyOriginLocation(s);
        wh.v = b.getBodyOriginVelocity(s);
        wh.axle = b.getBodyRotation(s) * Vec3(0, 0, 1);  // pin axis (frame z) = axle
        wh.omega = dot(b.getBodyAngularVelocity(s), wh.axle);
        const double zd = deck_.height(wh.p[0]), dz = deck_.slope(wh.p[0]);
        const double h = wh.p[2] - zd;
        const double h_dot = wh.v[2] - dz * wh.v[0];
        if (fe_tyres_) {
            // The FE tyre's held load; the deflection is the axle's height
            // below the tyre's unloaded radius (for output only).
            const HeldTyreLoad& held = heldLoad(s, i);
            wh.c = TyreContact{};
            wh.c.deflection = std::max(0.0, tyre_.params().outer_radius - h);
            wh.c.normal = held.deck_load;
            wh.F = held.force;
            F_lower += wh.F;
            r.tyres[i] = wh.c;
            r.normal += wh.c.normal;
            r.max_deflection = std::max(r.max_deflection, tyre_.params().outer_radius - h);
            continue;
        }
        const double kappa = z_.value(s, 2 * i), alpha = z_.value(s, 2 * i + 1);
        wh.c = tyre_.contact(h, h_dot, wh.v[0], wh.v[1], wh.omega, kappa, alpha);
        // The normal force acts along ∇(z − z_d(x)) so that its power is N·ḣ.
        wh.F = Vec3(wh.c.fx - wh.c.normal * dz, wh.c.fy, wh.c.normal);
        F_lower += wh.F;
        r.tyres[i] = wh.c;
        r.normal += wh.c.normal;
        r.max_deflection = std::max(r.max_deflection, tyre_.params().outer_radius - h);
        // The slip power (the tread's small elastic wind-up included) is booked
        // as dissipated by the tyre.
        const double v_slip = wh.v[0] - wh.omega * wh.c.rolling_radius;
        const double d_radial = (wh.c.normal - wh.c.normal_elastic) * (-h_dot);
        const double d_slip = -(wh.c.fx * v_slip + wh.c.fy * wh.v[1]);
        const double d_roll = -(wh.c.spin_torque + wh.c.fx * wh.c.rolling_radius) * wh.omega;
        r.dissipation_rate += (wh.c.deflection > 0 ? d_radial : 0.0) + d_slip + d_roll;
    }
    const Vec3 a_G = fuselage_.getBodyRotation(s) * Vec3(axis_B_);
    r.side_load = (F_lower - dot(F_lower, a_G) * a_G).norm();
    r.strut = strut_.forces(r.stroke, r.stroke_rate, r.side_load);
    r.dissipated_strut = z_.value(s, 2 * nw);
    r.dissipated_tyre = z_.value(s, 2 * nw + 1);
}

double GearForce::maxDeflection(const State& s) const {
    double d = -1e9;
    for (const MobilizedBody& b : wheels_) {
        const Vec3 p = b.getBodyOriginLocation(s);
        d = std::max(d, tyre_.params().outer_radius - (p[2] - deck_.height(p[0])));
    }
    return d;
}

std::optional<TyreOnRim> GearForce::tyreOnRim(const GearReport& r) const {
    const double limit = sectionHeight();
    std::optional<TyreOnRim> deepest;
    for (int i = 0; i < r.wheels; ++i) {
        const double d = r.tyres[i].deflection;
        if (d > limit && (!deepest || d > deepest->deflection)) deepest = TyreOnRim{i, d, limit};
    }
    return deepest;
}

GearReport GearForce::report(const State& s) const {
    GearReport r;
    std::array<Wheel, kMaxWheels> w;
    evaluate(s, r, w);
    r.stored_energy = strut_.airEnergy(r.stroke) + strut_.stopEnergy(r.stroke);
    if (!fe_tyres_)  // an FE tyre's energy is in the FE books
        for (int i = 0; i < r.wheels; ++i) r.stored_energy += tyre_.elasticEnergy(r.tyres[i].deflection);
    return r;
}

void GearForce::calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                          Vector& mobilityForces) const {
    GearReport r;
    std::array<Wheel, kMaxWheels> w;
    evaluate(s, r, w);
    piston_.applyOneMobilityForce(s, 0, -r.strut.total(), mobilityForces);
    const int nw = static_cast<int>(wheels_.size());
    double fe_power = 0;
    for (int i = 0; i < nw; ++i) {
        if (fe_tyres_) {
            const HeldTyreLoad& held = heldLoad(s, i);
            wheels_[i].applyForceToBodyPoint(s, Vec3(0), held.force, bodyForces);
            wheels_[i].applyBodyTorque(s, held.moment, bodyForces);
            fe_power += dot(held.force, w[i].v) + dot(held.moment, wheels_[i].getBodyAngularVelocity(s));
            z_.deriv(s, 2 * i) = 0;
            z_.deriv(s, 2 * i + 1) = 0;
            continue;
        }
        wheels_[i].applyForceToBodyPoint(s, Vec3(0), w[i].F, bodyForces);
        wheels_[i].applyBodyTorque(s, w[i].c.spin_torque * w[i].axle, bodyForces);
        z_.deriv(s, 2 * i) = w[i].c.kappa_dot;
        z_.deriv(s, 2 * i + 1) = w[i].c.alpha_dot;
    }
    z_.deriv(s, 2 * nw + 2) = fe_power;
    // Strut dissipation: orifice and friction (both ≥ 0) and end-stop damping.
    z_.deriv(s, 2 * nw) = (r.strut.damping + r.strut.friction + r.strut.stop_damping) * r.stroke_rate;
    z_.deriv(s, 2 * nw + 1) = r.dissipation_rate;
}

}  // namespace catapult

#include "model/builder.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/errors.h"

namespace catapult {

using namespace SimTK;

namespace {

// Slider frames: x of the mobilizer frame along the strut axis, pointing up
// (compression); with rake r the axis is (−sin r, 0, cos r) in body axes.
Rotation strutFrame(double rake) { return Rotation(-Pi / 2 - rake, YAxis); }
// Pin frames: z of the mobilizer frame along body y (axles, launch bar pivot).
Rotation axleFrame() { return Rotation(-Pi / 2, XAxis); }

}  // namespace

UnitVec3 strutAxis(double rake) { return UnitVec3(-std::sin(rake), 0, std::cos(rake)); }

Vec3 axleExtended(const GearSpec& g) {
    return Vec3(g.x, g.y, g.z) - g.length * Vec3(strutAxis(g.rake));
}

double pitchAngle(const Rotation& R_GB) {
    const Vec3 x = R_GB.x();
    return std::atan2(x[2], std::sqrt(x[0] * x[0] + x[1] * x[1]));
}

double launchSettingHoldForce(const ModelSpec& spec) {
    const auto& c = spec.catapult;
    const double m = spec.aircraft.mass + c.shuttle_mass;
    // ½·m·v² = F_hold·S + T₀·S, the rise neglected.
    return std::max(0.5 * m * c.end_speed * c.end_speed / c.power_stroke -
                        spec.aircraft.engine.static_thrust,
                    c.profile.take_tension);
}

LaunchModel::LaunchModel(const ModelSpec& s, const BuildOptions& o,
                         const std::function<void(LaunchModel&)>& extend)
    : spec(s), options(o), matter(system), forces(system),
      gravity(forces, matter, -ZAxis, s.deck.gravity) {
    const auto& ac = spec.aircraft;

    // Mass budget: the fuselage carries what the gear, wheels and bar do not;
    // its mass centre is placed so that the aircraft's CG is the body origin
    // with the struts fully extended.
    double m_other = spec.launch_bar.mass;
    Vec3 mr_other(0);
    for (const GearSpec& g : spec.gears) {
        const double m_g = g.unsprung_mass + g.wheels * g.tyre.mass;
        m_other += m_g;
        mr_other += m_g * axleExtended(g);
    }
    fuselage_mass = ac.mass - m_other;
    if (fuselage_mass <= 0) throw InputError(spec.source, 0, fmt::format("<aircraft> attribute 'mass': {} kg does not exceed the gear, wheel and launch bar masses ({} kg)",
        ac.mass, m_other));
    const Vec3 com_fus = -mr_other / fuselage_mass;
    // The given inertia is the aircraft's about its CG; it is used for the
    // fuselage as a whole (the gear's share, about 1 %, is not subtracted).
    Inertia I_cg(Vec3(ac.Ixx, ac.Iyy, ac.Izz), Vec3(0, -ac.Ixz, 0));
    Body::Rigid fus_body(MassProperties(fuselage_mass, com_fus,
                                        I_cg.shiftFromMassCenter(com_fus, fuselage_mass)));

    // The tree hangs from the shuttle while the bar is engaged, so that the
    // engagement is a locked mobilizer (prescribed motion, solved within the
    // tree) instead of a loop-closing constraint, which would double the cost
    // of every evaluation:
    //   deck ─ shuttle (Slider along X at the tow height)
    //        ─ bar tip (Translation in the shuttle, locked while engaged)
    //        ─ launch bar (Ball about its tip)
    //        ─ fuselage (Pin about the bar's pivot on the nose strut cylinder)
    //        ─ pistons ─ wheels.
    // Unlocking the tip at the end of the stroke sets the aircraft free; the
    // bar's uplock then holds the pivot pin, and the tip translation and the
    // Ball carry the aircraft's six degrees of freedom.
    const auto& lb = spec.launch_bar;
    Body::Rigid shuttle_body(MassProperties(spec.catapult.shuttle_mass, Vec3(0), Inertia(1.0)));
    shuttle = MobilizedBody::Slider(matter.Ground(), Transform(Vec3(0, 0, o.tow_height)),
                                    shuttle_body, Transform());
    bar_tip = MobilizedBody::Translation(shuttle, Transform(), Body::Massless(), Transform());
    bar_tip.lockByDefault(Motion::Position);
    const double L = lb.length, mb = lb.mass;
    Inertia I_bar = Inertia(Vec3(1e-3 * mb, mb * L * L / 12, mb * L * L / 12))
                        .shiftFromMassCenter(Vec3(L / 2, 0, 0), mb);
    // Bar frame: origin at the pivot, x toward the tip, z along the pivot
    // axis (the fuselage's y).
    launch_bar = MobilizedBody::Ball(bar_tip, Transform(),
                                     Body::Rigid(MassProperties(mb, Vec3(L / 2, 0, 0), I_bar)),
                                     Transform(Vec3(L, 0, 0)));
    // The bar and the holdback fitting are mounted on the nose strut's
    // cylinder (fixed to the fuselage), so that their pull on the nose goes
    // through the oleo: the strut compresses under tension and extends when
    // the bar lets go, as the seed paper's Figs. 7 and 12 show. (Mounted on
    // the piston, their vertical pull would go straight into the tyres.)
    const Vec3 nose_axle = axleExtended(spec.gears[0]);
    pivot_P = nose_axle + Vec3(lb.pivot_x, 0, lb.pivot_z);
    pivot = MobilizedBody::Pin(launch_bar, Transform(), fus_body, Transform(axleFrame(), pivot_P));
    fuselage = pivot;

    // Gears.
    for (const GearSpec& g : spec.gears) {
        const double m = g.unsprung_mass;
        Body::Rigid piston_body(MassProperties(m, Vec3(0), Inertia(m * 0.04)));
        MobilizedBody::Slider piston(fuselage, Transform(strutFrame(g.rake), axleExtended(g)),
                                     piston_body, Transform(strutFrame(g.rake), Vec3(0)));
        pistons.push_back(piston);
        std::vector<MobilizedBody> ws;
        double m_wheel = g.tyre.mass, Iz = g.tyre.spin_inertia;
        if (o.fe_tyres) {
            const std::size_t gi = pistons.size() - 1;
            m_wheel -= o.fe_free_mass.at(gi);
            Iz -= o.fe_free_spin_inertia.at(gi);
            if (!(m_wheel > 0) || !(Iz > 0))
                throw InputError(spec.source, 0, fmt::format(
                    "<gear name=\"{}\"><tyre> attributes 'mass' and 'spin_inertia': {} kg and {} kg*m^2 do not exceed "
                    "the FE tyre's own {:.3f} kg and {:.4f} kg*m^2 (the wheel and the beads carry the rest); allowed: larger "
                    "mass and spin_inertia, or a thinner <fe> rubber",
                    g.name, g.tyre.mass, g.tyre.spin_inertia, o.fe_free_mass.at(gi), o.fe_free_spin_inertia.at(gi)));
        }
        const double Ix = 0.5 * Iz + 1e-3;
        for (int i = 0; i < g.wheels; ++i) {
            const double y = (g.wheels == 1) ? 0.0 : (i == 0 ? 0.5 : -0.5) * g.wheel_spacing;
            Body::Rigid wheel_body(MassProperties(m_wheel, Vec3(0), Inertia(Ix, Ix, Iz)));
            ws.push_back(MobilizedBody::Pin(piston, Transform(axleFrame(), Vec3(0, y, 0)), wheel_body,
                                            Transform()));
        }
        wheels.push_back(ws);
    }

    // Force elements.
    const DeckSurface deck{spec.deck.bow_x, spec.deck.bow_radius};
    auto* hb = new HoldbackForce(forces, fuselage,
                                 nose_axle + Vec3(spec.holdback.fitting_x, 0, spec.holdback.fitting_z),
                                 spec.holdback.element);
    Force::Custom(forces, hb);
    holdback = hb;

    ThrustProfileParams profile = spec.catapult.profile;
    if (profile.hold_force <= 0) profile.hold_force = launchSettingHoldForce(spec);
    profile.take_tension *= o.load_factor;
    auto* cat = new CatapultForce(forces, shuttle, spec.catapult.motor, profile, spec.catapult.brake);
    Force::Custom(forces, cat);
    catapult = cat;

    EngineParams engine = ac.engine;
    engine.static_thrust *= o.load_factor;
    auto* af = new AirframeForce(forces, fuselage, ac.aero, engine, spec.deck.wind_over_deck);
    Force::Custom(forces, af);
    airframe = af;

    if (ac.tail_bumper.present) {
        auto* tb = new TailBumperForce(forces, fuselage, ac.tail_bumper, deck);
        Force::Custom(forces, tb);
        tail_bumper = tb;
    }

    for (std::size_t i = 0; i < spec.gears.size(); ++i) {
        const GearSpec& g = spec.gears[i];
        auto* gf = new GearForce(g.name, forces, fuselage, pistons[i], wheels[i], strutAxis(g.rake),
                                 g.oleo, g.tyre, deck, o.fe_tyres);
        Force::Custom(forces, gf);
        gears.push_back(gf);
    }


    if (extend) extend(*this);
    system.realizeTopology();
}

State transferState(const LaunchModel& to, const LaunchModel& from, const State& s) {
    State t = to.system.getDefaultState();
    t.setTime(s.getTime());
    t.updQ() = s.getQ();
    t.updU() = s.getU();
    t.updZ() = s.getZ();
    to.holdback->setGeometry(t, from.holdback->geometry(s));
    to.holdback->setHistory(t, from.holdback->history(s));
    return t;
}

void LaunchModel::setEngagedPose(State& s, const Transform& X_GB) const {
    const double L = spec.launch_bar.length;
    const double theta = pitchAngle(X_GB.R());
    const Vec3 p = X_GB * pivot_P;
    // sin φ = (z_pivot − z_tow)/L, φ the bar's angle below the deck plane.
    const double sin_phi = (p[2] - options.tow_height) / L;
    if (std::abs(sin_phi) > 1.0)
        throw InputError(spec.source, 0, fmt::format(
            "<launch_bar> attribute 'angle': {:.2f} deg cannot be assembled: the bar ({} m) does not reach "
            "the shuttle {:.3f} m below its pivot", spec.launch_bar.angle * 180 / Pi, L,
            p[2] - options.tow_height));
    const double phi = std::asin(sin_phi);
    shuttle.setOneQ(s, 0, p[0] + L * std::cos(phi));
    bar_tip.setQToFitTranslation(s, Vec3(0));
    // Bar axes: x from the pivot to the tip, z along the deck's y.
    launch_bar.setQToFitRotation(s, Rotation(phi, YAxis) * Rotation(-Pi / 2, XAxis));
    // The fuselage turns by −(φ + θ) about the pivot from the bar.
    pivot.setOneQ(s, 0, -(phi + theta));
}

double LaunchModel::launchBarAngle(const State& s) const {
    const Vec3 p = launch_bar.getBodyOriginLocation(s);
    const Vec3 tip = launch_bar.findStationLocationInGround(s, Vec3(spec.launch_bar.length, 0, 0));
    return std::atan2(p[2] - tip[2], tip[0] - p[0]);
}

Vec3 LaunchModel::engagementForce(const State& s) const {
    if (!engaged(s)) return Vec3(0);
    // The lock's generalized forces along the shuttle's axes (the deck's).
    // Simbody's tau is the force the prescribed motion needs *removed* from
    // the applied forces (its multiplier convention), so the shuttle's push
    // on the (massless) tip is −tau; the static balance test checks it.
    const Vector tau = bar_tip.getTauAsVector(s);
    return -Vec3(tau[0], tau[1], tau[2]);
}

double LaunchModel::launchBarForce(const State& s) const {
    if (!engaged(s)) return 0.0;
    // Tension pulls the tip away from the pivot.
    const Vec3 p = launch_bar.getBodyOriginLocation(s);
    const Vec3 tip = launch_bar.findStationLocationInGround(s, Vec3(spec.launch_bar.length, 0, 0));
    return dot(engagementForce(s), (tip - p).normalize());
}

double LaunchModel::gravityEnergy(const State& s) const {
    const double g = spec.deck.gravity;
    double E = 0;
    for (MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
        const MobilizedBody& b = matter.getMobilizedBody(i);
        E += b.getBodyMass(s) * g * b.findMassCenterLocationInGround(s)[2];
    }
    return E;
}

double LaunchModel::storedEnergy(const State& s) const {
    double E = holdback->report(s).element.elastic_energy;
    for (const GearForce* g : gears) E += g->report(s).stored_energy;
    if (tail_bumper) E += tail_bumper->report(s).contact.stored_energy;
    return E;
}

}  // namespace catapult

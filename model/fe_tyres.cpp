#include "model/fe_tyres.h"

#include <stdexcept>

#include <fmt/format.h>

#include "model/errors.h"

namespace catapult {

using namespace SimTK;

fe::FeTyreParams feTyreParams(const ModelSpec& spec, std::size_t gear) {
    const GearSpec& g = spec.gears.at(gear);
    const FeTyreSpec& f = g.fe_tyre;
    fe::FeTyreParams p;
    p.name = "gear " + g.name + " tyre";
    p.geometry.outer_radius = f.mesh_outer_radius > 0 ? f.mesh_outer_radius : g.tyre.outer_radius;
    p.geometry.rim_radius = g.tyre.rim_radius;
    p.geometry.section_width = g.tyre.section_width;
    p.geometry.rim_width = f.rim_width;
    p.geometry.tread_thickness = f.tread_thickness;
    p.geometry.carcass_thickness = f.carcass_thickness;
    p.geometry.bead_thickness = f.bead_thickness;
    p.geometry.elements_around = f.elements_around;
    p.geometry.elements_across = f.elements_across;
    p.geometry.elements_through = f.elements_through;
    p.rubber = f.rubber;
    p.rubber_damping = f.rubber_damping;
    p.fabric = f.fabric;
    p.inflation_pressure = g.tyre.pressure;
    p.deck = DeckSurface{spec.deck.bow_x, spec.deck.bow_radius};
    p.friction = g.tyre.friction;
    p.penalty_scale = f.penalty_scale;
    p.stiffening = f.stiffening;
    p.contact_thickness = f.contact_thickness;
    p.contact_damping = f.contact_damping;
    p.flange_height = f.flange_height;
    p.flange_thickness = f.flange_thickness;
    p.bead_height = f.bead_height;
    p.bead_rubber = f.bead_rubber;
    p.step_safety = spec.simulation.fe_step_safety;
    p.subcycle_bead = spec.simulation.fe_subcycle_beads;
    p.gravity = spec.deck.gravity;
    return p;
}

fe::RigidMotion wheelMotion(const LaunchModel& m, const State& s, std::size_t gear, int wheel) {
    const MobilizedBody& b = m.wheels.at(gear).at(wheel);
    const Transform& X = b.getBodyTransform(s);
    fe::RigidMotion r;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) r.R(i, j) = X.R().asMat33()(i, j);
        r.p[i] = X.p()[i];
        r.v[i] = b.getBodyOriginVelocity(s)[i];
        r.w[i] = b.getBodyAngularVelocity(s)[i];
    }
    return r;
}

fe::FeTyre inflatedTyre(const ModelSpec& spec, std::size_t gear) {
    const fe::FeTyreParams p = feTyreParams(spec, gear);
    fe::RigidMotion above;
    above.R = ::Eigen::AngleAxisd(-Pi / 2, ::Eigen::Vector3d::UnitX()).toRotationMatrix();  // axle along the deck's y
    above.p = ::Eigen::Vector3d(0, 0, 2.0 * p.geometry.outer_radius);
    try {
        fe::FeTyre t(p, above);
        t.inflate();
        return t;
    } catch (const std::invalid_argument& e) {
        throw InputError(spec.source, 0, fmt::format("<gear name=\"{}\"><tyre><fe>: {}", spec.gears[gear].name, e.what()));
    }
}

TyreCurve staticCurve(const fe::FeTyre& inflated, const std::vector<double>& fractions) {
    fe::FeTyre t = inflated;
    const fe::TyreGeometry& g = t.params().geometry;
    TyreCurve c;
    c.inflated_radius = t.inflatedRadius();
    c.deflection.push_back(0.0);
    c.load.push_back(0.0);
    for (double f : fractions) {
        const double d = f * (g.outer_radius - g.rim_radius);
        c.deflection.push_back(d);
        c.load.push_back(t.pressTo(c.inflated_radius - d));
    }
    return c;
}

namespace {

// The standard rows, to 0.68 of the section height, and with the deeper ones.
const std::vector<double> kShallowFractions = {0.03, 0.06, 0.10, 0.15, 0.20, 0.26, 0.32,
                                               0.38, 0.44, 0.50, 0.56, 0.62, 0.68};
const std::vector<double> kDeepFractions = [] {
    std::vector<double> d = kShallowFractions;
    for (double x : {0.76, 0.84, 0.90}) d.push_back(x);
    return d;
}();

}  // namespace

const std::vector<double>& calibrationFractions(const fe::FeTyreParams& p) {
    return p.bead_height > 0 ? kDeepFractions : kShallowFractions;
}

std::vector<double> calibrationFractions(double depth) {
    if (!(depth > 0 && depth < 1))
        throw std::invalid_argument("press depth " + std::to_string(depth) +
                                    " is not inside (0, 1) of the section height");
    std::vector<double> f;
    for (double x : kDeepFractions)
        if (x < depth - 1e-12) f.push_back(x);
    f.push_back(depth);
    return f;
}

std::string feTyreKey(const fe::FeTyreParams& p) {
    const fe::TyreGeometry& g = p.geometry;
    return fmt::format(
        "{} {} {} {} {} {} {} {} {} {} | {} {} {} {} {} | {} {} {} {} | {} {} {} {} {} {} {} {} {} {} | {} {} | {} {} {} {} {}",
        g.outer_radius, g.rim_radius, g.section_width, g.rim_width, g.tread_thickness, g.carcass_thickness,
        g.bead_thickness, g.elements_around, g.elements_across, g.elements_through, p.rubber.A, p.rubber.B,
        p.rubber.nu, p.rubber.density, p.rubber_damping, p.fabric.youngs_modulus, p.fabric.poisson_ratio,
        p.fabric.thickness, p.fabric.density, p.inflation_pressure, p.ambient_pressure, p.friction,
        p.penalty_scale, p.stiffening, p.contact_thickness, p.contact_damping, p.step_safety, p.subcycle_bead, p.gravity,
        p.flange_height, p.flange_thickness, p.bead_height, p.bead_rubber.A, p.bead_rubber.B, p.bead_rubber.nu,
        p.bead_rubber.density);
}

}  // namespace catapult

// Solving the tensioned hook-up before t = 0 (see builder.h).
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/builder.h"
#include "model/errors.h"

namespace catapult {

using namespace SimTK;

namespace {

constexpr double kAngleTolerance = 1e-5;   // rad, bar angle match
constexpr int kMaxIterations = 12;

// Fuselage pose with both gear just touching the deck at zero stroke.
Transform guessPose(const ModelSpec& spec) {
    const GearSpec& n = spec.gears[0];
    const GearSpec& m = spec.gears[1];
    const Vec3 an = axleExtended(n), am = axleExtended(m);
    const double theta = ((n.tyre.outer_radius - an[2]) - (m.tyre.outer_radius - am[2])) / (an[0] - am[0]);
    const double h = m.tyre.outer_radius - am[2] - am[0] * theta;
    return Transform(Rotation(-theta, YAxis), Vec3(0, 0, h));
}

// Assemble the launch bar engagement: only the bar angle and the shuttle move.
void assembleEngagement(const LaunchModel& m, State& s) {
    Assembler asmb(m.system);
    asmb.setAccuracy(1e-12);
    for (MobilizedBodyIndex i(1); i < m.matter.getNumBodies(); ++i) {
        if (i != m.launch_bar.getMobilizedBodyIndex() && i != m.shuttle.getMobilizedBodyIndex())
            asmb.lockMobilizer(i);
    }
    try {
        asmb.assemble(s);
    } catch (const std::exception& e) {
        throw InputError(m.spec.source, 0, fmt::format("<launch_bar> attribute 'angle': {:.2f} deg cannot be assembled with the shuttle ({})",
            m.spec.launch_bar.angle * 180 / Pi, e.what()));
    }
}

// Dynamic relaxation: heavily damped motion until the aircraft is at rest.
void relax(const LaunchModel& m, State& s, double duration) {
    m.relax->setEnabled(s, true);
    s.setTime(-duration);
    RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-5);
    integ.setConstraintTolerance(1e-9);
    integ.setMaximumStepSize(5e-3);
    integ.initialize(s);
    // stepTo() also returns at the start of a continuous interval; go on to t = 0.
    while (integ.getTime() < 0.0) integ.stepTo(0.0);
    s = integ.getState();
    s.updU() = 0;
    m.relax->setEnabled(s, false);
    s.setTime(0.0);
}

}  // namespace

Hookup solveHookup(const ModelSpec& spec) {
    const auto& lb = spec.launch_bar;
    const double L = lb.length;
    const Transform X_GB0 = guessPose(spec);
    const double theta0 = pitchAngle(X_GB0.R());
    const Vec3 pivot0 = X_GB0 * (axleExtended(spec.gears[0]) + Vec3(lb.pivot_x, 0, lb.pivot_z));  // on the cylinder

    // Phase A: the aircraft on its gear, engine idle, no tension, no holdback.
    BuildOptions opt;
    opt.tow_height = pivot0[2] - L * std::sin(lb.angle);
    opt.thrust = false;
    opt.take_tension = false;
    auto a = std::make_unique<LaunchModel>(spec, opt);
    State s = a->system.getDefaultState();
    a->fuselage.setQToFitTransform(s, X_GB0);
    a->launch_bar.setOneQ(s, 0, lb.angle + theta0);
    a->shuttle.setOneQ(s, 0, pivot0[0] + L * std::cos(lb.angle));
    HoldbackGeometry detached;
    detached.attached = false;
    a->holdback->setGeometry(s, detached);
    assembleEngagement(*a, s);
    relax(*a, s, spec.simulation.settle_time);

    // Hook the holdback up: anchor on the deck, aft of the fitting, unloaded.
    a->system.realize(s, Stage::Position);
    const Vec3 fit = a->holdback->fittingLocation(s);
    const double Lh = spec.holdback.length;
    if (fit[2] >= Lh) throw InputError(spec.source, 0, fmt::format("<holdback> attribute 'length': {} m does not reach the deck from the fitting {:.3f} m above it",
        Lh, fit[2]));
    HoldbackGeometry hg;
    hg.anchor_G = Vec3(fit[0] - std::sqrt(Lh * Lh - fit[2] * fit[2]), 0, 0);
    hg.rest_length = Lh;

    // Phase B: full thrust and take-tension; adjust the shuttle's engagement
    // height until the tensioned bar sits at its specified angle.
    Hookup h;
    std::unique_ptr<LaunchModel> prev = std::move(a);
    double tow_prev = 0, phi_prev = 0;
    opt.thrust = true;
    opt.take_tension = true;
    for (int it = 0; it < kMaxIterations; ++it) {
        auto b = std::make_unique<LaunchModel>(spec, opt);
        State sb = transferState(*b, *prev, s);
        sb.updU() = 0;
        b->holdback->setGeometry(sb, hg);
        assembleEngagement(*b, sb);
        relax(*b, sb, it == 0 ? spec.simulation.settle_time : 0.5 * spec.simulation.settle_time);
        b->system.realize(sb, Stage::Position);
        const double phi = b->launchBarAngle(sb);
        const double pivot_z = b->launch_bar.getBodyOriginLocation(sb)[2];
        h.iterations = it + 1;
        s = sb;
        prev = std::move(b);
        if (std::abs(phi - lb.angle) < kAngleTolerance) {
            h.model = std::move(prev);
            break;
        }
        // Fixed point first (the bar's pivot height as if it stayed put), then
        // secant steps: at large angles the bar's pull moves the pivot enough
        // for the fixed point to converge slowly.
        double next = pivot_z - L * std::sin(lb.angle);
        if (it > 0 && std::abs(phi - phi_prev) > 1e-12)
            next = opt.tow_height - (phi - lb.angle) * (opt.tow_height - tow_prev) / (phi - phi_prev);
        tow_prev = opt.tow_height;
        phi_prev = phi;
        opt.tow_height = next;
        if (opt.tow_height < 0.0) throw InputError(spec.source, 0, fmt::format("<launch_bar> attribute 'angle': {:.2f} deg cannot be assembled: the bar would reach "
            "{:.3f} m below the deck from its pivot {:.3f} m above it (allowed up to {:.2f} deg)",
            lb.angle * 180 / Pi, -opt.tow_height, pivot_z,
            std::asin(std::min(1.0, pivot_z / L)) * 180 / Pi));
    }
    if (!h.model) throw std::runtime_error(fmt::format(
        "hook-up: the launch bar angle did not converge in {} iterations", kMaxIterations));
    h.state = s;
    h.tow_height = opt.tow_height;
    h.model->system.realize(h.state, Stage::Acceleration);
    h.shuttle_start = h.model->shuttle.getOneQ(h.state, 0);
    return h;
}

}  // namespace catapult

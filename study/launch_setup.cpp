#include "study/launch_setup.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "model/fe_pin.h"
#include "model/fe_tyres.h"
#include "study/cosim/worker_pool.h"
#include "study/run_error.h"
#include "study/wall_clock.h"

namespace catapult {

namespace {

// An inflated FE tyre, once per process for each distinct tyre, and its
// static curve, pressed only when a run needs it (the runs of a study share
// both). Distinct tyres are inflated and pressed at the same time on
// different threads (the nose and main tyres on the two cores); the cases of
// a sweep may ask for the same one at once: it is made once (std::call_once)
// and the others wait for it.
struct CachedTyre {
    std::once_flag inflated, pressed;
    std::optional<fe::FeTyre> tyre;
    std::optional<TyreCurve> curve;
};

CachedTyre& cachedTyre(const ModelSpec& spec, std::size_t gear) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<CachedTyre>> cache;
    CachedTyre* c = nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto& slot = cache[feTyreKey(feTyreParams(spec, gear))];
        if (!slot) slot = std::make_unique<CachedTyre>();
        c = slot.get();
    }
    std::call_once(c->inflated, [&] { c->tyre.emplace(inflatedTyre(spec, gear)); });
    return *c;
}

const TyreCurve& cachedCurve(const ModelSpec& spec, std::size_t gear) {
    CachedTyre& c = cachedTyre(spec, gear);
    // The run needs the curve only for the hook-up, whose static loads sit
    // well inside the first 44 % of the section height (the FE tyres carry
    // the launch itself): six presses instead of calibrate's thirteen.
    std::call_once(c.pressed, [&] { c.curve = staticCurve(*c.tyre, {0.06, 0.12, 0.20, 0.28, 0.36, 0.44}); });
    return *c.curve;
}

// The lumped release element follows the FE pin's pull (the model's rows
// when they describe this pin, else a pull now): the reduced run's holdback
// and the hook-up of both fidelities.
void calibrateReleaseElement(const ModelSpec& spec_in, LaunchSetup& setup) {
    std::string note;
    try {
        setup.spec.holdback.element = calibratedReleaseElement(spec_in, &note);
    } catch (const std::runtime_error& e) {
        throw RunError(fmt::format("release element: calibrating from the FE pin failed: {}", e.what()));
    }
    if (!note.empty()) setup.notes.push_back(note);
}

// Gear g's hook-up tyre made to follow its FE tyre's static curve, from its
// inflated radius.
void followFeCurve(const ModelSpec& spec_in, std::size_t g, ModelSpec& spec) {
    const TyreCurve& c = cachedCurve(spec_in, g);
    AnalyticTyreParams& t = spec.gears[g].tyre;
    t.outer_radius = c.inflated_radius;
    t.table_deflection = c.deflection;
    t.table_load = c.load;
}

// Each distinct FE tyre inflated (and pressed, if the model has no rows for
// it) once, the distinct ones at the same time; the gears without rows
// follow their FE tyre's curve. Returns which gears that calibrated.
std::vector<char> inflateFeTyres(const ModelSpec& spec_in, ModelSpec& spec) {
    std::vector<std::size_t> distinct;
    std::vector<std::string> seen;
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        const std::string key = feTyreKey(feTyreParams(spec_in, g));
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
        seen.push_back(key);
        distinct.push_back(g);
    }
    cosim::WorkerPool(2).run(distinct.size(), [&](std::size_t j) {
        const std::size_t g = distinct[j];
        cachedTyre(spec_in, g);
        if (spec_in.gears[g].tyre.table_deflection.size() < 2) cachedCurve(spec_in, g);
    });
    std::vector<char> calibrated(spec.gears.size(), 0);
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        if (spec.gears[g].tyre.table_deflection.size() >= 2) continue;
        followFeCurve(spec_in, g, spec);
        calibrated[g] = 1;
    }
    return calibrated;
}

void placeFeTyres(const ModelSpec& spec_in, bool mirror, LaunchSetup& setup) {
    std::vector<const fe::FeTyre*> inflated;
    for (std::size_t g = 0; g < spec_in.gears.size(); ++g) inflated.push_back(&*cachedTyre(spec_in, g).tyre);
    setup.tyres = std::make_unique<cosim::FeTyreSet>(spec_in, *setup.hook.model, setup.hook.state, inflated, mirror);
}

// The gears whose <load_point> rows do not describe their FE tyres: the FE
// tyres' load at the hook-up off the rows' by more than 2 % (the tyre edited
// since it was calibrated); the run's notes say so.
std::vector<std::size_t> staleGears(const std::vector<char>& calibrated, LaunchSetup& setup) {
    const LaunchModel& hm = *setup.hook.model;
    hm.system.realize(setup.hook.state, SimTK::Stage::Dynamics);
    std::vector<std::size_t> stale;
    for (std::size_t g = 0; g < setup.spec.gears.size(); ++g) {
        const double F = setup.tyres->deckLoadAtRest(g);
        const double A = hm.gears[g]->report(setup.hook.state).normal;
        if (calibrated[g] || !(std::abs(F - A) > 0.02 * A)) continue;
        stale.push_back(g);
        setup.notes.push_back(fmt::format(
            "gear {}: the FE tyres carry {:.1f} kN at the hook-up where the model's load_point rows give {:.1f} kN; "
            "calibrated from the FE tyre for this run (catapult calibrate writes the rows)",
            setup.spec.gears[g].name, F / 1e3, A / 1e3));
    }
    return stale;
}

}  // namespace

// Full fidelity: an inflated FE tyre per gear, and the hook-up solved with
// analytic tyres that follow its static load-deflection curve (from its
// inflated radius), so that the hook-up's gear loads are what the FE tyres
// carry when pressed to the same axle heights. The curve is the model's
// <load_point> rows when it has them (written by `catapult calibrate`),
// else the FE tyre is pressed for it now. Rows that do not describe this FE
// tyre are replaced by a fresh calibration, the hook-up solved again, and
// the run says so.
LaunchSetup setUpLaunch(const ModelSpec& spec_in, bool mirror_tyres) {
    const auto wall0 = WallClock::now();
    const bool full = spec_in.simulation.fidelity == Fidelity::Full;
    LaunchSetup setup;
    setup.spec = spec_in;
    calibrateReleaseElement(spec_in, setup);
    std::vector<char> calibrated(setup.spec.gears.size(), 0);
    if (full) calibrated = inflateFeTyres(spec_in, setup.spec);
    setup.calibration_wall = secondsSince(wall0);

    setup.hook = solveHookup(setup.spec);
    setup.hookup_wall = secondsSince(wall0) - setup.calibration_wall;
    setup.build = setup.hook.model->options;
    if (!full) return setup;

    placeFeTyres(spec_in, mirror_tyres, setup);
    const std::vector<std::size_t> stale = staleGears(calibrated, setup);
    if (!stale.empty()) {
        const auto r0 = WallClock::now();
        for (std::size_t g : stale) followFeCurve(spec_in, g, setup.spec);
        setup.hook = solveHookup(setup.spec);
        setup.build = setup.hook.model->options;
        placeFeTyres(spec_in, mirror_tyres, setup);
        setup.recalibration_wall = secondsSince(r0);
    }
    for (const std::string& n : setup.tyres->pairingNotes()) setup.notes.push_back(n);
    setup.build.fe_tyres = true;
    for (std::size_t g = 0; g < setup.spec.gears.size(); ++g) {
        const fe::FeTyre& t = *cachedTyre(spec_in, g).tyre;
        setup.build.fe_free_mass.push_back(t.freeMass());
        setup.build.fe_free_spin_inertia.push_back(t.freeSpinInertia());
    }
    return setup;
}

}  // namespace catapult

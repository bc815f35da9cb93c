#include "study/launch.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <memory>
#include <map>
#include <mutex>
#include <optional>

#include <fmt/format.h>

#include "model/builder.h"
#include "model/errors.h"
#include "model/fe_pin.h"
#include "model/fe_tyres.h"
#include "subsystems/fe/vtk_writer.h"
#include "study/stepper.h"

namespace catapult {

using namespace SimTK;

std::size_t TimeSeries::index(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::out_of_range("no time-series column " + name);
    return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> TimeSeries::column(const std::string& name) const {
    const std::size_t i = index(name);
    std::vector<double> c;
    c.reserve(rows.size());
    for (const auto& r : rows) c.push_back(r[i]);
    return c;
}

namespace {

const double kDeg = 180.0 / SimTK::Pi;

/// Times at which the events happened, filled by the handlers.
struct EventLog {
    std::optional<double> release, stroke_end, separation, liftoff, tail_strike;
    std::vector<std::optional<double>> gear_liftoff;
    double end_speed = 0, stroke_length = 0;
    double event_energy_loss = 0;  // kinetic energy removed by impulsive events, J
    std::vector<std::string> order;
    void note(double t, const std::string& what) { order.push_back(fmt::format("{:.6f} {}", t, what)); }
};

// Release: the neck strain reaches the fracture strain ε_m.
class ReleaseWitness final : public TriggeredEventHandler {
public:
    ReleaseWitness(const LaunchModel& m, EventLog& log)
        : TriggeredEventHandler(Stage::Velocity), m_(m), log_(log) {
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
    }
    Real getValue(const State& s) const override {
        if (m_.holdback->heldLoad(s).active) return -1.0;  // the FE pin breaks on its own (exchange)
        if (m_.holdback->history(s).failure_time >= 0) return 1.0;
        return m_.holdback->report(s).element.fracture_margin;
    }
    void handleEvent(State& s, Real, bool&) const override {
        if (log_.release) return;
        m_.holdback->markFailed(s, s.getTime());
        log_.release = s.getTime();
        log_.note(s.getTime(), "release");
    }

private:
    const LaunchModel& m_;
    EventLog& log_;
};

// End of the power stroke: the shuttle reaches the end of the stroke. The
// motor stops, the brake takes the shuttle, and the shuttle's spreader lets
// the launch bar go: the bar's tip is unlocked from the shuttle and the bar
// is held by its uplock (its pivot locked), the bar's small relative motion
// being removed impulsively (booked in the energy audit).
class StrokeEndWitness final : public TriggeredEventHandler {
public:
    StrokeEndWitness(const LaunchModel& m, EventLog& log, double end, double x0)
        : TriggeredEventHandler(Stage::Position), m_(m), log_(log), end_(end), x0_(x0) {
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
    }
    Real getValue(const State& s) const override { return m_.shuttle.getOneQ(s, 0) - end_; }
    void handleEvent(State& s, Real, bool&) const override {
        if (m_.catapult->strokeEnded(s)) return;
        m_.catapult->setStrokeEnded(s, true);
        log_.stroke_end = s.getTime();
        log_.note(s.getTime(), "stroke_end");
        m_.system.realize(s, Stage::Velocity);
        const double ke0 = m_.system.calcKineticEnergy(s);
        log_.separation = s.getTime();
        log_.end_speed = m_.fuselage.getBodyOriginVelocity(s)[0];
        log_.stroke_length = m_.fuselage.getBodyOriginLocation(s)[0] - x0_;
        m_.bar_tip.unlock(s);
        m_.pivot.lock(s, Motion::Velocity);
        m_.system.realize(s, Stage::Velocity);
        log_.event_energy_loss += ke0 - m_.system.calcKineticEnergy(s);
        log_.note(s.getTime(), "separation");
    }

private:
    const LaunchModel& m_;
    EventLog& log_;
    double end_, x0_;
};

// Lift-off of one gear: its tyres' largest deflection falls through zero.
class LiftoffWitness final : public TriggeredEventHandler {
public:
    LiftoffWitness(const LaunchModel& m, EventLog& log, std::size_t gear)
        : TriggeredEventHandler(Stage::Velocity), m_(m), log_(log), gear_(gear) {
        getTriggerInfo().setTriggerOnRisingSignTransition(false);
    }
    Real getValue(const State& s) const override { return m_.gears[gear_]->maxDeflection(s); }
    void handleEvent(State& s, Real, bool&) const override {
        if (!log_.gear_liftoff[gear_]) {
            log_.gear_liftoff[gear_] = s.getTime();
            log_.note(s.getTime(), "liftoff " + m_.gears[gear_]->name());
        }
        if (log_.liftoff) return;
        for (const GearForce* g : m_.gears)
            if (g->maxDeflection(s) > 0) return;
        log_.liftoff = s.getTime();
        log_.note(s.getTime(), "liftoff");
    }

private:
    const LaunchModel& m_;
    EventLog& log_;
    std::size_t gear_;
};

// Tail strike: the tail bumper's clearance falls through zero.
class TailStrikeWitness final : public TriggeredEventHandler {
public:
    TailStrikeWitness(const LaunchModel& m, EventLog& log)
        : TriggeredEventHandler(Stage::Position), m_(m), log_(log) {
        getTriggerInfo().setTriggerOnRisingSignTransition(false);
    }
    Real getValue(const State& s) const override { return m_.tail_bumper->clearance(s); }
    void handleEvent(State& s, Real, bool&) const override {
        if (!log_.tail_strike) log_.tail_strike = s.getTime();
        log_.note(s.getTime(), "tail_strike");
    }

private:
    const LaunchModel& m_;
    EventLog& log_;
};

// Energy books: total mechanical energy plus the work and dissipation
// integrals; constant for an exact solution.
struct EnergyBooks {
    double ke = 0, pe = 0, stored = 0, w_motor = 0, w_thrust = 0, w_aero = 0, dissipated = 0;
    double fe = 0;  ///< FE tyres: their energy and what they dissipated, J
    double balance() const { return ke + pe + stored - w_motor - w_thrust - w_aero + dissipated + fe; }
};

// Every force element's report at one state, evaluated once.
struct Snapshot {
    std::vector<GearReport> gears;
    HoldbackReport holdback;
    CatapultReport catapult;
    AirframeReport airframe;
    TailBumperReport tail;  ///< zero without a tail bumper
};

Snapshot snapshot(const LaunchModel& m, const State& s) {
    Snapshot r;
    for (const GearForce* g : m.gears) r.gears.push_back(g->report(s));
    r.holdback = m.holdback->report(s);
    r.catapult = m.catapult->report(s);
    r.airframe = m.airframe->report(s);
    if (m.tail_bumper) r.tail = m.tail_bumper->report(s);
    return r;
}

EnergyBooks energyBooks(const LaunchModel& m, const State& s, const Snapshot& r, double event_loss) {
    EnergyBooks e;
    e.ke = m.system.calcKineticEnergy(s);
    e.pe = m.gravityEnergy(s);
    e.w_motor = r.catapult.work_motor;
    e.w_thrust = r.airframe.work_thrust;
    e.w_aero = r.airframe.work_aero;
    e.dissipated = r.catapult.dissipated_brake + event_loss;
    for (const GearReport& g : r.gears) {
        e.stored += g.stored_energy;
        e.dissipated += g.dissipated_strut + g.dissipated_tyre;
    }
    // Work done on the holdback: its elastic energy plus what it dissipated.
    e.stored += r.holdback.work_in;
    e.stored += r.tail.contact.stored_energy;
    e.dissipated += r.tail.dissipated;
    return e;
}

// A tyre pressed down to its rim: the analytic tyre's law ends there, so
// the run cannot go on honestly.
void checkTyres(const LaunchModel& m, const Snapshot& r, double t) {
    for (std::size_t g = 0; g < r.gears.size(); ++g) {
        const AnalyticTyreParams& p = m.spec.gears[g].tyre;
        const double limit = p.outer_radius - p.rim_radius;
        for (int i = 0; i < r.gears[g].wheels; ++i) {
            const double d = r.gears[g].tyres[i].deflection;
            if (d > limit)
                throw RunError(fmt::format("gear {} tyre {}: pressed down to its rim (deflection {:.4f} m, "
                                           "limit outer_radius - rim_radius = {:.4f} m) at t = {:.4f} s",
                                           m.spec.gears[g].name, i + 1, d, limit, t));
        }
    }
}

// Largest values over the run.
struct Peaks {
    double nlg_force = 0, mlg_force = 0, nlg_stroke = 0, mlg_stroke = 0, holdback_force = 0;
    double tail_clearance = std::numeric_limits<double>::infinity(), tail_force = 0;
    void add(const Snapshot& r) {
        tail_clearance = std::min(tail_clearance, r.tail.clearance);
        tail_force = std::max(tail_force, r.tail.contact.normal);
        const GearReport &n = r.gears[0], &l = r.gears[1], &rr = r.gears[2];
        nlg_force = std::max(nlg_force, n.normal);
        mlg_force = std::max(mlg_force, l.normal + rr.normal);
        nlg_stroke = std::max(nlg_stroke, n.stroke);
        mlg_stroke = std::max(mlg_stroke, 0.5 * (l.stroke + rr.stroke));
        holdback_force = std::max(holdback_force, r.holdback.element.force);
    }
};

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

// Runs job(i) for i in [0, n) on up to two threads (this one and another:
// the machine's two cores), rethrowing the first exception.
template <class Job>
void onTwoCores(std::size_t n, const Job& job) {
    auto every_other = [&](std::size_t from) {
        for (std::size_t i = from; i < n; i += 2) job(i);
    };
    if (n < 2) {
        every_other(0);
        return;
    }
    std::future<void> other = std::async(std::launch::async, every_other, 1);
    try {
        every_other(0);
    } catch (...) {
        other.wait();
        throw;
    }
    other.get();
}

// One FE tyre on its wheel, and the wheel's motion at the last exchange.
struct FeWheel {
    std::size_t gear = 0;
    int wheel = 0;
    fe::FeTyre tyre;
    fe::RigidMotion m0;
    HeldTyreLoad held{};  // its load at rest on the deck after placing
    double off_deck_since = -1;  // since when no node has touched the deck, s (−1: on it)
    double spin_lag = std::numeric_limits<double>::quiet_NaN();  // FeTyre::spinLag at the last exchange, rad/s
    int image_of = -1;  // while its wheel moves as the mirror image of that one's: not integrated
    std::string name{};  // "nose tyre 2", for the run's events
};

// What a gear holds for one wheel: the tyre's mean wrench over the step and
// its contact with the deck.
HeldTyreLoad heldLoad(const fe::Wrench& W, const fe::FeTyreStatus& status) {
    HeldTyreLoad held;
    held.force = Vec3(W.force.x(), W.force.y(), W.force.z());
    held.moment = Vec3(W.moment.x(), W.moment.y(), W.moment.z());
    held.deck_load = status.deck_load;
    held.nodes_in_contact = status.nodes_in_contact;
    return held;
}

// Whether two wheel motions are mirror images through the plane y = 0 of G,
// to 1e-9 (m, m/s, rad/s and in the rotation matrix): far above the
// round-off of a symmetric run (its lateral motion stays near 1e-15 m),
// far below anything that loads a tyre.
bool mirrorImages(const fe::RigidMotion& a, const fe::RigidMotion& b) {
    const fe::RigidMotion m = fe::FeTyre::mirrored(a);
    constexpr double tol = 1e-9;
    return (m.p - b.p).norm() < tol && (m.v - b.v).norm() < tol && (m.w - b.w).norm() < tol &&
           (m.R - b.R).norm() < tol;
}

// In the air a tyre is carried rigidly by its wheel (FeTyre::freeze) once
// none of its nodes has touched the deck for kAirborneBeforeCarry and its
// tread is kCarryClearance clear of the deck, at an instant when it spins
// with its rim (its torsional swing against the rim, set going when the
// tread lets go of the deck, passes through zero): frozen then, the tyre's
// spin stays its own and its rim's. It is integrated again as soon as it
// comes within kThawClearance (at 5 m/s of descent still 30 coupling steps
// away). After lift-off this saves the integration of tyres whose loads are
// their weight and inertia.
constexpr double kAirborneBeforeCarry = 0.02;  // s
constexpr double kCarryClearance = 0.03;       // m
constexpr double kThawClearance = 0.015;       // m
// Macro steps while all are carried, in coupling steps: 1 ms at the default
// 0.1 ms, 5 mm of a 5 m/s descent, a third of kThawClearance.
constexpr int kCarriedCouplingSteps = 10;

// The FE tyres placed on the wheels of a solved hook-up: each a copy of its
// gear's inflated tyre, placed just clear of the deck under its wheel and
// pressed down to the hook-up's axle height. A wheel like one already placed
// (the same tyre at the same height and attitude: the twin nose wheels, the
// left and right mains of the symmetric aircraft) takes a copy of it; the
// distinct ones are pressed at the same time on the two cores.
std::vector<FeWheel> placeFeTyres(const ModelSpec& spec, const LaunchModel& m, State& s, bool mirror) {
    std::vector<FeWheel> fe;
    m.system.realize(s, Stage::Velocity);
    std::vector<std::string> keys;
    for (std::size_t g = 0; g < spec.gears.size(); ++g) keys.push_back(feTyreKey(feTyreParams(spec, g)));
    std::vector<std::size_t> twin_of;  // per wheel: the first wheel like it
    for (std::size_t g = 0; g < spec.gears.size(); ++g) {
        for (int i = 0; i < spec.gears[g].wheels; ++i) {
            FeWheel w{g, i, *cachedTyre(spec, g).tyre, wheelMotion(m, s, g, i)};
            w.name = fmt::format("{} tyre {}", spec.gears[g].name, i + 1);
            std::size_t twin = fe.size();
            for (std::size_t k = 0; k < fe.size() && twin == fe.size(); ++k) {
                const FeWheel& o = fe[k];
                if (keys[o.gear] == keys[g] && std::abs(o.m0.p.z() - w.m0.p.z()) < 1e-9 &&
                    (o.m0.R - w.m0.R).norm() < 1e-9)
                    twin = twin_of[k];
            }
            twin_of.push_back(twin);
            fe.push_back(std::move(w));
        }
    }
    std::vector<std::size_t> distinct;
    for (std::size_t k = 0; k < fe.size(); ++k)
        if (twin_of[k] == k) distinct.push_back(k);
    onTwoCores(distinct.size(), [&](std::size_t j) {
        FeWheel& w = fe[distinct[j]];
        fe::RigidMotion clear = w.m0;
        clear.p.z() = w.tyre.inflatedRadius() + 5e-3;
        w.tyre.moveRigidly(clear);
        w.tyre.pressTo(w.m0.p.z());
    });
    std::vector<fe::Wrench> at_rest(fe.size());
    for (std::size_t k = 0; k < fe.size(); ++k) {
        FeWheel& w = fe[k];
        if (twin_of[k] != k) w.tyre = fe[twin_of[k]].tyre;
        w.tyre.moveRigidly(w.m0);
        w.tyre.updateStableStep();  // loaded, it is stiffer than in the air
        w.tyre.setTime(0.0);
        at_rest[k] = w.tyre.advance(w.tyre.step(), w.m0, w.m0);
        w.held = heldLoad(at_rest[k], w.tyre.status());
    }
    // Mirror pairs: a wheel whose motion is the image of an earlier one's
    // with the same, mirror-symmetric tyre becomes that tyre's image.
    if (!mirror) return fe;
    for (std::size_t j = 0; j < fe.size(); ++j) {
        for (std::size_t k = 0; k < j; ++k) {
            bool taken = fe[k].image_of >= 0;
            for (const FeWheel& o : fe) taken = taken || o.image_of == static_cast<int>(k);
            if (taken || keys[fe[k].gear] != keys[fe[j].gear] || !fe[k].tyre.mirrorSymmetric() ||
                !mirrorImages(fe[k].m0, fe[j].m0))
                continue;
            fe[j].tyre.mirrorFrom(fe[k].tyre);
            fe[j].image_of = static_cast<int>(k);
            fe[j].held = heldLoad(fe::FeTyre::mirrored(at_rest[k]), fe[k].tyre.status());
            break;
        }
    }
    return fe;
}

double feEnergy(const std::vector<FeWheel>& fe) {
    double e = 0;
    for (const FeWheel& w : fe) {
        const fe::FeTyreEnergies t = (w.image_of >= 0 ? fe[w.image_of] : w).tyre.energies();
        e += t.total() + t.dissipated;
    }
    return e;
}

// The component a mobilized body belongs to, for messages.
std::string componentName(const LaunchModel& m, MobilizedBodyIndex i) {
    if (i == m.fuselage.getMobilizedBodyIndex()) return "fuselage";
    if (i == m.shuttle.getMobilizedBodyIndex()) return "shuttle";
    if (i == m.launch_bar.getMobilizedBodyIndex()) return "launch bar";
    if (i == m.bar_tip.getMobilizedBodyIndex()) return "launch bar tip";
    for (std::size_t g = 0; g < m.pistons.size(); ++g) {
        if (i == m.pistons[g].getMobilizedBodyIndex()) return "gear " + m.spec.gears[g].name + " strut";
        for (const auto& w : m.wheels[g])
            if (i == w.getMobilizedBodyIndex()) return "gear " + m.spec.gears[g].name + " wheel";
    }
    return fmt::format("body {}", int(i));
}

// The first component with a non-finite coordinate, speed or force state, if any.
std::string nonFinite(const LaunchModel& m, const State& s) {
    for (MobilizedBodyIndex i(1); i < m.matter.getNumBodies(); ++i) {
        const MobilizedBody& b = m.matter.getMobilizedBody(i);
        for (int k = 0; k < b.getNumQ(s); ++k)
            if (!std::isfinite(b.getOneQ(s, k))) return componentName(m, i);
        for (int k = 0; k < b.getNumU(s); ++k)
            if (!std::isfinite(b.getOneU(s, k))) return componentName(m, i);
    }
    for (int k = 0; k < s.getNZ(); ++k)
        if (!std::isfinite(s.getZ()[k])) return fmt::format("force element state {}", k);
    return {};
}

const std::vector<std::string> kColumns = {
    "t_s", "x_m", "h_m", "vx_mps", "vz_mps", "ax_mps2", "pitch_deg", "pitch_rate_dps",
    "nlg_force_N", "mlg_force_N", "nlg_stroke_m", "mlg_stroke_m", "holdback_force_N",
    "launch_bar_force_N", "catapult_force_N", "airspeed_mps", "alpha_deg",
    // beyond the contract
    "az_mps2", "mlg_left_force_N", "mlg_right_force_N", "mlg_left_stroke_m", "mlg_right_stroke_m",
    "nlg_strut_force_N", "nlg_tyre_deflection_m", "mlg_tyre_deflection_m", "launch_bar_angle_deg",
    "holdback_strain", "shuttle_x_m", "shuttle_v_mps", "brake_force_N", "motor_voltage_V",
    "motor_current_A", "lift_N", "drag_N", "thrust_N", "energy_balance_J"};

}  // namespace

LaunchResult runLaunch(const ModelSpec& spec_in, const LaunchOptions& options) {
    const auto wall0 = std::chrono::steady_clock::now();
    const bool full = spec_in.simulation.fidelity == Fidelity::Full;
    ModelSpec spec = spec_in;

    // Full fidelity: an inflated FE tyre per gear, and the hook-up solved
    // with analytic tyres that follow its static load-deflection curve (from
    // its inflated radius), so that the hook-up's gear loads are what the FE
    // tyres carry when pressed to the same axle heights. The curve is the
    // model's <load_point> rows when it has them (written by `catapult
    // calibrate`), else the FE tyre is pressed for it now. Rows that do not
    // describe this FE tyre (its gear's FE load at the hook-up off the rows'
    // by more than 2 %: the tyre edited since it was calibrated) are replaced
    // by a fresh calibration, the hook-up solved again, and the run says so.
    std::vector<std::string> setup_notes;
    // The lumped release element follows the FE pin's pull (the model's rows
    // when they describe this pin, else a pull now): the reduced run's
    // holdback and the hook-up of both fidelities.
    {
        std::string note;
        try {
            spec.holdback.element = calibratedReleaseElement(spec_in, &note);
        } catch (const std::runtime_error& e) {
            throw RunError(fmt::format("release element: calibrating from the FE pin failed: {}", e.what()));
        }
        if (!note.empty()) setup_notes.push_back(note);
    }
    std::vector<char> calibrated(spec.gears.size(), 0);
    auto calibrate = [&](std::size_t g) {
        const TyreCurve& c = cachedCurve(spec_in, g);
        AnalyticTyreParams& t = spec.gears[g].tyre;
        t.outer_radius = c.inflated_radius;
        t.table_deflection = c.deflection;
        t.table_load = c.load;
        calibrated[g] = 1;
    };
    if (full) {
        // Each distinct tyre inflated (and pressed, if the model has no rows
        // for it) once, the distinct ones at the same time.
        std::vector<std::size_t> distinct;
        std::vector<std::string> seen;
        for (std::size_t g = 0; g < spec.gears.size(); ++g) {
            const std::string key = feTyreKey(feTyreParams(spec_in, g));
            if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
            seen.push_back(key);
            distinct.push_back(g);
        }
        onTwoCores(distinct.size(), [&](std::size_t j) {
            const std::size_t g = distinct[j];
            cachedTyre(spec_in, g);
            if (spec_in.gears[g].tyre.table_deflection.size() < 2) cachedCurve(spec_in, g);
        });
        for (std::size_t g = 0; g < spec.gears.size(); ++g)
            if (spec.gears[g].tyre.table_deflection.size() < 2) calibrate(g);
    }
    const double calibration_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

    Hookup hook = solveHookup(spec);
    const double hookup_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - calibration_wall;
    std::vector<FeWheel> fe;
    double recalibration_wall = 0;
    if (full) {
        fe = placeFeTyres(spec_in, *hook.model, hook.state, options.mirror_tyres);
        hook.model->system.realize(hook.state, Stage::Dynamics);
        const Snapshot at_rest = snapshot(*hook.model, hook.state);
        std::vector<std::size_t> stale;
        for (std::size_t g = 0; g < spec.gears.size(); ++g) {
            double F = 0;
            for (const FeWheel& w : fe)
                if (w.gear == g) F += w.held.deck_load;
            const double A = at_rest.gears[g].normal;
            if (!calibrated[g] && std::abs(F - A) > 0.02 * A) {
                stale.push_back(g);
                setup_notes.push_back(fmt::format(
                    "gear {}: the FE tyres carry {:.1f} kN at the hook-up where the model's load_point rows give {:.1f} kN; "
                    "calibrated from the FE tyre for this run (catapult calibrate writes the rows)",
                    spec.gears[g].name, F / 1e3, A / 1e3));
            }
        }
        if (!stale.empty()) {
            const auto r0 = std::chrono::steady_clock::now();
            for (std::size_t g : stale) calibrate(g);
            hook = solveHookup(spec);
            fe = placeFeTyres(spec_in, *hook.model, hook.state, options.mirror_tyres);
            recalibration_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
        }
    }
    for (const FeWheel& w : fe)
        if (w.image_of >= 0)
            setup_notes.push_back(fmt::format("{} is the mirror image of {} while their wheels' motions are images "
                                              "(integrated once)",
                                              w.name, fe[w.image_of].name));
    EventLog log;
    log.gear_liftoff.resize(spec.gears.size());
    for (const std::string& n : setup_notes) log.note(0.0, n);
    const double x0 = hook.model->fuselage.getBodyOriginLocation(hook.state)[0];
    const double stroke_end_q = hook.shuttle_start + spec.catapult.power_stroke;

    BuildOptions opt = hook.model->options;
    if (full) {
        opt.fe_tyres = true;
        for (std::size_t g = 0; g < spec.gears.size(); ++g) {
            const fe::FeTyre& t = *cachedTyre(spec_in, g).tyre;
            opt.fe_free_mass.push_back(t.freeMass());
            opt.fe_free_spin_inertia.push_back(t.freeSpinInertia());
        }
    }
    LaunchModel m(spec, opt, [&](LaunchModel& lm) {
        lm.system.addEventHandler(new ReleaseWitness(lm, log));
        lm.system.addEventHandler(new StrokeEndWitness(lm, log, stroke_end_q, x0));
        // With FE tyres lift-off is when a gear's tyres have no node on the
        // deck, seen at the coupling steps (below).
        if (!full)
            for (std::size_t g = 0; g < lm.gears.size(); ++g)
                lm.system.addEventHandler(new LiftoffWitness(lm, log, g));
        if (lm.tail_bumper) lm.system.addEventHandler(new TailStrikeWitness(lm, log));
    });
    State s = transferState(m, *hook.model, hook.state);

    // The FE tyres' loads at rest are the first held loads.
    if (full) {
        m.system.realize(s, Stage::Velocity);
        for (FeWheel& w : fe) {
            w.m0 = wheelMotion(m, s, w.gear, w.wheel);  // the same pose: the state was copied
            m.gears[w.gear]->setHeldLoad(s, w.wheel, w.held);
        }
    }
    // The FE pin: preloaded at rest to the hook-up's holdback force (the
    // holdback's length at hook-up is what makes it carry that load), from
    // then on driven by the fitting's elongation along the holdback line.
    std::optional<fe::FePin> pin;
    double pin_d0_model = 0, pin_d0 = 0, pin_setup_wall = 0, pin_wall = 0, pin_fracture_force = 0;
    bool pin_separation_noted = false;
    if (full) {
        const auto p0 = std::chrono::steady_clock::now();
        pin.emplace(fePinParams(spec_in));
        m.system.realize(s, Stage::Velocity);
        const HoldbackReport h0 = m.holdback->report(s);
        pin_d0_model = h0.elongation;
        try {
            pin_d0 = pin->preload(h0.element.force);
        } catch (const std::runtime_error& e) {
            throw RunError(fmt::format("{} at the hook-up (t = 0)", e.what()));
        }
        pin->setTime(0.0);
        m.holdback->setHeldLoad(s, {true, pin->status().force, pin->status().max_equivalent_strain});
        log.note(0.0, fmt::format("release element (FE pin): {} elements, step {:.3g} us (unscaled {:.3g} us), "
                                  "mass {:.3f} kg with {:.1f} kg added by mass scaling, preloaded to {:.1f} kN",
                                  pin->block().elementCount(), 1e6 * pin->step(), 1e6 * pin->unscaledStep(),
                                  pin->physicalMass(), pin->addedMassTensioning(), h0.element.force / 1e3));
        pin_setup_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
    }
    const double fe_setup_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() -
                                 calibration_wall - hookup_wall - recalibration_wall;

    RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(spec.simulation.accuracy);
    integ.setConstraintTolerance(1e-8);
    integ.setMaximumStepSize(spec.simulation.max_step);
    integ.setAllowInterpolation(true);
    integ.setProjectInterpolatedStates(false);
    integ.initialize(s);

    LaunchResult res;
    res.fidelity = full ? "full" : "reduced";
    res.series.columns = kColumns;
    if (m.tail_bumper) {
        res.series.columns.push_back("tail_clearance_m");
        res.series.columns.push_back("tail_bumper_force_N");
    }
    const double dt = spec.simulation.output_interval;
    const int n_out = static_cast<int>(std::floor(spec.simulation.t_end / dt + 1e-9));
    res.series.rows.reserve(n_out + 1);

    m.system.realize(integ.getState(), Stage::Acceleration);
    auto books = [&](const State& st, const Snapshot& snap) {
        EnergyBooks e = energyBooks(m, st, snap, log.event_energy_loss);
        e.fe = feEnergy(fe);  // as of the last exchange
        return e;
    };
    const double balance0 = books(integ.getState(), snapshot(m, integ.getState())).balance();
    const bool tty = options.progress && isatty(fileno(stderr));

    Peaks peaks;
    auto record = [&](const State& st) {
        m.system.realize(st, Stage::Acceleration);
        const Transform& X = m.fuselage.getBodyTransform(st);
        const Vec3 v = m.fuselage.getBodyOriginVelocity(st);
        const Vec3 a = m.fuselage.getBodyOriginAcceleration(st);
        const Vec3 w = m.fuselage.getBodyAngularVelocity(st);
        const Snapshot snap = snapshot(m, st);
        checkTyres(m, snap, st.getTime());
        const GearReport &n = snap.gears[0], &l = snap.gears[1], &r = snap.gears[2];
        const HoldbackReport& h = snap.holdback;
        const CatapultReport& c = snap.catapult;
        const AirframeReport& af = snap.airframe;
        peaks.add(snap);
        const double e_bal = books(st, snap).balance() - balance0;
        res.series.rows.push_back({
            st.getTime(), X.p()[0] - x0, X.p()[2], v[0], v[2], a[0], pitchAngle(X.R()) * kDeg,
            -dot(w, Vec3(X.R().y())) * kDeg, n.normal, l.normal + r.normal, n.stroke,
            0.5 * (l.stroke + r.stroke), h.element.force, m.launchBarForce(st), c.motor.force,
            af.aero.airspeed, af.aero.alpha * kDeg, a[2], l.normal, r.normal, l.stroke, r.stroke,
            n.strut.total(), std::max(0.0, n.max_deflection), std::max(0.0, 0.5 * (l.max_deflection + r.max_deflection)),
            m.launchBarAngle(st) * kDeg, h.element.strain, c.travel - hook.shuttle_start, c.speed,
            c.brake, c.motor.voltage, c.motor.current, af.aero.lift, af.aero.drag, af.thrust.thrust, e_bal});
        if (m.tail_bumper) {
            res.series.rows.back().push_back(snap.tail.clearance);
            res.series.rows.back().push_back(snap.tail.contact.normal);
        }
    };
    auto check = [&](const State& st) {
        const std::string bad = nonFinite(m, st);
        if (!bad.empty())
            throw RunError(fmt::format("{}: the state became NaN at t = {:.4f} s (divergence)",
                                       bad, st.getTime()));
        m.system.realize(st, Stage::Velocity);
        const double h = m.fuselage.getBodyOriginLocation(st)[2];
        if (std::abs(h) > 1e3 || m.fuselage.getBodyOriginVelocity(st).norm() > 1e3)
            throw RunError(fmt::format("fuselage: diverged (height {:.3g} m) at t = {:.4f} s", h, st.getTime()));
    };

    record(integ.getState());
    // Peaks are taken at every accepted step as well as at every report, so
    // they do not depend on the output interval.
    StepperHooks hooks;
    int k_report = 0;
    hooks.report = [&](const State& st) {
        check(st);
        record(st);
        if (tty && ++k_report % 100 == 0) {
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            std::fprintf(stderr, "\r  t = %.2f / %.2f s   wall %.1f s   ", st.getTime(), spec.simulation.t_end, wall);
        }
    };
    hooks.step = [&](const State& st) {
        const Snapshot snap = snapshot(m, st);
        checkTyres(m, snap, st.getTime());
        peaks.add(snap);
    };
    hooks.sync = [&](const State& adv, State& rep) {
        m.holdback->setHistory(rep, m.holdback->history(adv));
        m.holdback->setHeldLoad(rep, m.holdback->heldLoad(adv));
        if (full)
            for (const FeWheel& w : fe) m.gears[w.gear]->setHeldLoad(rep, w.wheel, m.gears[w.gear]->heldLoad(adv, w.wheel));
    };
    // The multirate coupling, FE first: at every boundary t_n the FE tyres
    // advance over the coming macro step [t_n, t_n + H], their rims moving
    // from where they are to the wheels' poses now extrapolated by H at the
    // wheels' present velocities, and their mean wrench over that step is
    // held by the gears while Simbody takes the same step (two cores, half
    // the tyres each). The force and the motion then cover the same interval;
    // holding the previous step's wrench instead (a lag of H) made the stiff
    // bead-rim mode grow, at H = 0.1 ms within 0.16 s. The rims' paths always
    // aim at the wheels' actual poses plus one step, so no error accumulates.
    double fe_wall = 0, t_exchange = 0, next_restep = 5e-3;
    // ParaView output of the tyre meshes.
    std::unique_ptr<fe::VtkSeries> vtk;
    std::vector<fe::VtkGrid> grids;
    double next_vtk = 0;
    fe::VtkGrid pin_grid;
    if (pin) {
        pin_grid.hexahedra = pin->mesh().hexahedra;
        const std::size_t ne = pin_grid.hexahedra.size();
        pin_grid.cell_scalars = {{"plastic_strain", std::vector<double>(ne)},
                                 {"equivalent_strain", std::vector<double>(ne)},
                                 {"survival", std::vector<double>(ne)}};
    }
    auto writeVtk = [&](double t) {
        if (!vtk || t + 1e-12 < next_vtk) return;
        std::vector<fe::VtkPart> parts;
        for (std::size_t k = 0; k < fe.size(); ++k) {
            if (fe[k].image_of >= 0) fe[k].tyre.mirrorFrom(fe[fe[k].image_of].tyre);
            grids[k].points = fe[k].tyre.positions();
            grids[k].point_vectors[0].values = fe[k].tyre.velocities();
            parts.push_back({fmt::format("{}_{}", spec.gears[fe[k].gear].name, fe[k].wheel + 1), &grids[k]});
        }
        if (pin) {
            // The pin laid along the holdback line from the deck anchor (its
            // own x), with each element's state.
            const HoldbackReport h = m.holdback->report(integ.getAdvancedState());
            const Vec3 anchor = m.holdback->geometry(integ.getAdvancedState()).anchor_G;
            const Vec3 axis = (h.fitting_G - anchor).normalize();
            const Eigen::Vector3d ex(axis[0], axis[1], axis[2]);
            Eigen::Vector3d ey = Eigen::Vector3d::UnitY() - ex.y() * ex;
            ey.normalize();
            const Eigen::Vector3d ez = ex.cross(ey), o(anchor[0], anchor[1], anchor[2]);
            pin_grid.points.clear();
            for (const Eigen::Vector3d& p : pin->positions()) pin_grid.points.push_back(o + p.x() * ex + p.y() * ey + p.z() * ez);
            for (int e = 0; e < pin->block().elementCount(); ++e) {
                pin_grid.cell_scalars[0].values[e] = pin->block().plasticStrain(e);
                pin_grid.cell_scalars[1].values[e] = pin->drivingStrain(e);
                pin_grid.cell_scalars[2].values[e] = pin->survival(e);
            }
            parts.push_back({"release_element", &pin_grid});
        }
        vtk->writeFrame(t, parts);
        next_vtk += options.vtk_interval;
    };
    if (full && !options.vtk_dir.empty()) {
        vtk = std::make_unique<fe::VtkSeries>(options.vtk_dir, "tyres");
        for (const FeWheel& w : fe) {
            fe::VtkGrid g;
            g.hexahedra = w.tyre.mesh().hexahedra;
            g.quads = w.tyre.mesh().inner_quads;  // the fabric
            g.point_vectors.push_back({"velocity", {}});
            grids.push_back(std::move(g));
        }
        writeVtk(0.0);
    }
    std::vector<int> gear_contact(spec.gears.size(), 1), contact(spec.gears.size(), 0);
    std::vector<fe::RigidMotion> m1;  // the exchange's work arrays
    std::vector<std::size_t> active;  // the tyres integrated (not mirror images)
    std::vector<fe::Wrench> W;
    if (full) {
        hooks.macro_step = spec.simulation.coupling_step;
        m1.resize(fe.size());
        W.resize(fe.size());
        hooks.exchange = [&](State& adv) {
            const auto w0 = std::chrono::steady_clock::now();
            m.system.realize(adv, Stage::Velocity);
            // With every tyre carried rigidly (in the air) nothing stiff
            // couples the FE side to the aircraft: the macro step grows to
            // kCarriedCouplingSteps coupling steps until one is integrated again.
            bool all_carried = true;
            for (const FeWheel& w : fe) all_carried = all_carried && (w.image_of >= 0 || w.tyre.carried());
            const double H_step = (all_carried ? kCarriedCouplingSteps : 1) * spec.simulation.coupling_step;
            const double H = std::min(H_step, spec.simulation.t_end - adv.getTime());
            if (H <= 1e-12) return H_step;
            for (std::size_t k = 0; k < fe.size(); ++k) {
                fe::RigidMotion w = wheelMotion(m, adv, fe[k].gear, fe[k].wheel);
                w.p += H * w.v;
                const double angle = w.w.norm() * H;
                if (angle > 0) w.R = Eigen::AngleAxisd(angle, w.w.normalized()).toRotationMatrix() * w.R;
                m1[k] = w;
            }
            // The tyres stiffen under load: their stable step is estimated
            // again every 5 ms of simulated time (warm-started power
            // iteration, about 2 % of the work).
            const bool restep = adv.getTime() >= next_restep;
            if (restep) next_restep = adv.getTime() + 5e-3;
            // A mirror pair whose wheels no longer move as images: the image
            // becomes its own tyre, from its partner's state now.
            for (FeWheel& w : fe) {
                if (w.image_of < 0) continue;
                const std::size_t k = &w - fe.data();
                if (mirrorImages(m1[w.image_of], m1[k])) continue;
                w.tyre.mirrorFrom(fe[w.image_of].tyre);
                log.note(adv.getTime(), fmt::format("{} integrated on its own: its wheel no longer moves as the mirror "
                                                    "image of {}'s",
                                                    w.name, fe[w.image_of].name));
                w.image_of = -1;
            }
            active.clear();
            for (std::size_t k = 0; k < fe.size(); ++k)
                if (fe[k].image_of < 0) active.push_back(k);
            // The pin, while it holds anything, is one more job: the fitting
            // aims at its elongation now extrapolated by H.
            const bool pin_live = pin && !(pin->separated() && pin->status().force == 0.0);
            double pin_target = 0, pin_force = 0;
            if (pin_live) {
                const HoldbackReport h = m.holdback->report(adv);
                pin_target = h.elongation - pin_d0_model + pin_d0 + H * h.elongation_rate;
            }
            auto work = [&](std::size_t a) {
                if (a == active.size()) {
                    const auto p0 = std::chrono::steady_clock::now();
                    pin_force = pin->advance(H, pin_target);
                    pin_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
                    return;
                }
                const std::size_t k = active[a];
                fe::FeTyre& tyre = fe[k].tyre;
                if (tyre.carried()) {
                    W[k] = tyre.carry(H, m1[k]);
                    return;
                }
                if (restep) tyre.updateStableStep();
                W[k] = tyre.advance(H, fe[k].m0, m1[k]);
            };
            // Carried tyres cost microseconds: a second thread only for two
            // or more integrated ones.
            std::size_t integrated = pin_live ? 1 : 0;
            for (std::size_t k : active) integrated += fe[k].tyre.carried() ? 0 : 1;
            const std::size_t jobs = active.size() + (pin_live ? 1 : 0);
            try {
                if (integrated < 2) {
                    for (std::size_t a = 0; a < jobs; ++a) work(a);
                } else {
                    onTwoCores(jobs, work);
                }
            } catch (const RunError&) {
                throw;
            } catch (const std::runtime_error& e) {
                throw RunError(e.what());  // names the tyre, the element and the time
            }
            std::fill(contact.begin(), contact.end(), 0);
            for (std::size_t k = 0; k < fe.size(); ++k) {
                const int image_of = fe[k].image_of;
                if (image_of >= 0) W[k] = fe::FeTyre::mirrored(W[image_of]);
                const fe::FeTyre& source = (image_of >= 0 ? fe[image_of] : fe[k]).tyre;
                const HeldTyreLoad held = heldLoad(W[k], source.status());
                contact[fe[k].gear] += held.nodes_in_contact;
                m.gears[fe[k].gear]->setHeldLoad(adv, fe[k].wheel, held);
                fe[k].m0 = m1[k];
            }
            if (pin && !pin_live) m.holdback->setHeldLoad(adv, {true, 0.0, pin->status().max_equivalent_strain});
            if (pin_live) {
                const fe::FePinStatus& ps = pin->status();
                m.holdback->setHeldLoad(adv, {true, pin_force, ps.max_equivalent_strain});
                if (ps.first_failure_time >= 0 && !log.release) {
                    log.release = ps.first_failure_time;
                    pin_fracture_force = pin_force;
                    log.note(ps.first_failure_time, "release");
                    log.note(ps.first_failure_time,
                             fmt::format("release element (FE pin): first element failed (regularised equivalent "
                                         "strain {:.3f} >= fracture strain), holding {:.1f} kN",
                                         ps.max_equivalent_strain, pin_force / 1e3));
                }
                if (pin->separated() && !pin_separation_noted) {
                    pin_separation_noted = true;
                    log.note(ps.separation_time,
                             fmt::format("release element (FE pin): broken through ({} elements failed); the bar "
                                         "lets go over the next {} steps",
                                         ps.failed_elements, pin->params().removal_steps));
                }
            }
            // Tyres in the air are carried rigidly; near the deck integrated again.
            const double t_end_step = adv.getTime() + H;
            for (FeWheel& w : fe) {
                if (w.image_of >= 0) continue;  // its partner's state is its own
                const std::string& name = w.name;
                auto noteImages = [&](const std::string& what) {
                    for (const FeWheel& o : fe)
                        if (o.image_of == &w - fe.data())
                            log.note(t_end_step, fmt::format("{} {} (the mirror image of {})", o.name, what, name));
                };
                if (w.tyre.carried()) {
                    if (w.tyre.deckClearance() < kThawClearance) {
                        w.tyre.thaw();
                        w.off_deck_since = t_end_step;
                        log.note(t_end_step, fmt::format("{} integrated again ({:.1f} mm above the deck)", name,
                                                         1e3 * w.tyre.deckClearance()));
                        noteImages("integrated again");
                    }
                    continue;
                }
                if (w.tyre.status().nodes_in_contact > 0) {
                    w.off_deck_since = -1;
                    w.spin_lag = std::numeric_limits<double>::quiet_NaN();
                    continue;
                }
                if (w.off_deck_since < 0) w.off_deck_since = t_end_step;
                const double clearance = w.tyre.deckClearance();
                const double lag = w.tyre.spinLag();
                const bool in_step = lag * w.spin_lag <= 0;  // through zero since the last exchange
                w.spin_lag = lag;
                if (t_end_step - w.off_deck_since >= kAirborneBeforeCarry && clearance > kCarryClearance &&
                    in_step) {
                    const double vibration = w.tyre.freeze();
                    log.note(t_end_step, fmt::format("{} carried rigidly ({:.0f} mm above the deck; its vibration, "
                                                     "{:.2f} J, counted as dissipated)",
                                                     name, 1e3 * clearance, vibration));
                    noteImages("carried rigidly");
                }
            }
            // Lift-off: a gear whose tyres have left the deck, at the coupling
            // step's resolution.
            const double t = adv.getTime();
            for (std::size_t g = 0; g < contact.size(); ++g) {
                if (gear_contact[g] > 0 && contact[g] == 0 && !log.gear_liftoff[g]) {
                    log.gear_liftoff[g] = t;
                    log.note(t, "liftoff " + m.gears[g]->name());
                }
                gear_contact[g] = contact[g];
            }
            bool all_off = true;
            for (int c : contact) all_off = all_off && c == 0;
            if (all_off && !log.liftoff) {
                log.liftoff = t;
                log.note(t, "liftoff");
            }
            t_exchange = t;
            writeVtk(t);
            fe_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
            return H;
        };
    }
    try {
        runWithDenseOutput(m.system, integ, spec.simulation.t_end, dt, hooks);
    } catch (const RunError&) {
        throw;
    } catch (const std::exception& e) {
        throw RunError(fmt::format("integrator: {} at t = {:.4f} s", e.what(), integ.getAdvancedState().getTime()));
    }
    if (tty) std::fprintf(stderr, "\n");

    const State& sf = integ.getState();
    m.system.realize(sf, Stage::Acceleration);
    const EnergyBooks eb = books(sf, snapshot(m, sf));

    // Summary.
    auto& S = res.summary;
    const TimeSeries& ser = res.series;
    const auto t = ser.column("t_s");
    S["release_time_s"] = log.release;
    S["stroke_end_time_s"] = log.stroke_end;
    S["separation_time_s"] = log.separation;
    S["liftoff_time_s"] = log.liftoff;
    S["nlg_liftoff_time_s"] = log.gear_liftoff[0];
    S["end_speed_mps"] = log.separation ? std::optional<double>(log.end_speed) : std::nullopt;
    S["stroke_length_m"] = log.separation ? std::optional<double>(log.stroke_length) : std::nullopt;
    S["max_nlg_force_N"] = peaks.nlg_force;
    S["max_mlg_force_N"] = peaks.mlg_force;
    S["max_nlg_stroke_m"] = peaks.nlg_stroke;
    S["max_mlg_stroke_m"] = peaks.mlg_stroke;
    {
        const auto p = ser.column("pitch_deg");
        double mn = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] <= 1.0 + 1e-12) mn = std::min(mn, p[i]);
        S["min_pitch_deg_first_1s"] = mn;
        S["pitch_deg_end"] = p.back();
        if (log.stroke_end) {
            const auto q = ser.column("pitch_rate_dps");
            double mx = -std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < t.size(); ++i)
                if (t[i] >= *log.stroke_end) mx = std::max(mx, q[i]);
            S["max_pitch_rate_dps_after_stroke_end"] = std::isfinite(mx) ? std::optional<double>(mx) : std::nullopt;
        } else {
            S["max_pitch_rate_dps_after_stroke_end"] = std::nullopt;
        }
    }
    S["release_load_N"] = peaks.holdback_force;
    S["tail_strike_time_s"] = log.tail_strike;
    S["min_tail_clearance_m"] = m.tail_bumper ? std::optional<double>(peaks.tail_clearance) : std::nullopt;
    S["max_tail_bumper_force_N"] = m.tail_bumper ? std::optional<double>(peaks.tail_force) : std::nullopt;
    S["release_element_fracture_load_N"] = pin ? pin_fracture_force : m.holdback->element().fractureForce();
    S["hold_force_N"] = m.catapult->profile().hold_force;
    S["tow_height_m"] = hook.tow_height;
    S["hookup_holdback_force_N"] = ser.rows.front()[ser.index("holdback_force_N")];
    S["hookup_nlg_stroke_m"] = ser.rows.front()[ser.index("nlg_stroke_m")];
    S["climb_speed_end_mps"] = ser.rows.back()[ser.index("vz_mps")];
    S["height_end_m"] = ser.rows.back()[ser.index("h_m")];
    S["work_catapult_J"] = eb.w_motor;
    S["work_thrust_J"] = eb.w_thrust;
    S["work_aero_J"] = eb.w_aero;
    S["dissipated_J"] = eb.dissipated;
    S["energy_residual"] = std::abs(eb.balance() - balance0) / std::max(eb.w_motor, 1.0);
    S["simulated_time_s"] = sf.getTime();
    S["hookup_wall_time_s"] = hookup_wall;
    if (full) {
        S["fe_calibration_wall_time_s"] = calibration_wall + recalibration_wall;
        S["fe_setup_wall_time_s"] = fe_setup_wall;
        S["fe_wall_time_s"] = fe_wall;
        S["fe_energy_J"] = eb.fe;
        S["fe_step_s"] = fe.empty() ? 0.0 : fe.front().tyre.step();
        const fe::FePinEnergies pe = pin->energies();
        S["pin_elements"] = pin->block().elementCount();
        S["pin_step_s"] = pin->step();
        S["pin_unscaled_step_s"] = pin->unscaledStep();
        S["pin_mass_kg"] = pin->physicalMass();
        S["pin_added_mass_kg"] = pin->addedMassTensioning();
        S["pin_added_mass_necking_kg"] = pin->addedMass();
        S["pin_necking_time_s"] = pin->neckingTime() >= 0 ? std::optional<double>(pin->neckingTime()) : std::nullopt;
        S["pin_separation_time_s"] = pin->separated() ? std::optional<double>(pin->status().separation_time) : std::nullopt;
        S["pin_failed_elements"] = pin->status().failed_elements;
        S["pin_energy_residual"] = std::abs(pe.residual()) / std::max(pe.work_in, 1.0);
        S["pin_setup_wall_time_s"] = pin_setup_wall;
        S["pin_wall_time_s"] = pin_wall;
    }
    S["hookup_iterations"] = hook.iterations;
    S["steps"] = integ.getNumStepsTaken();
    S["realizations"] = integ.getNumRealizations();
    S["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    res.events = log.order;
    return res;
}

}  // namespace catapult

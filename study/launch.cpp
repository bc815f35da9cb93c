#include "study/launch.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "model/builder.h"
#include "model/errors.h"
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
        if (m_.holdback->history(s).failure_time >= 0) return 1.0;
        return m_.holdback->report(s).element.strain - m_.spec.holdback.element.fracture_strain;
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
    double balance() const { return ke + pe + stored - w_motor - w_thrust - w_aero + dissipated; }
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

LaunchResult runLaunch(const ModelSpec& spec, const LaunchOptions& options) {
    const auto wall0 = std::chrono::steady_clock::now();
    if (spec.simulation.fidelity == Fidelity::Full)
        throw InputError(spec.source, 0,
                         "<simulation> attribute 'fidelity': 'full' needs the FE tyres and FE pin, which "
                         "this build does not have yet; allowed: reduced");

    Hookup hook = solveHookup(spec);
    const double hookup_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    EventLog log;
    log.gear_liftoff.resize(spec.gears.size());
    const double x0 = hook.model->fuselage.getBodyOriginLocation(hook.state)[0];
    const double stroke_end_q = hook.shuttle_start + spec.catapult.power_stroke;

    BuildOptions opt = hook.model->options;
    LaunchModel m(spec, opt, [&](LaunchModel& lm) {
        lm.system.addEventHandler(new ReleaseWitness(lm, log));
        lm.system.addEventHandler(new StrokeEndWitness(lm, log, stroke_end_q, x0));
        for (std::size_t g = 0; g < lm.gears.size(); ++g)
            lm.system.addEventHandler(new LiftoffWitness(lm, log, g));
        if (lm.tail_bumper) lm.system.addEventHandler(new TailStrikeWitness(lm, log));
    });
    State s = transferState(m, *hook.model, hook.state);

    RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(spec.simulation.accuracy);
    integ.setConstraintTolerance(1e-8);
    integ.setMaximumStepSize(spec.simulation.max_step);
    integ.setAllowInterpolation(true);
    integ.setProjectInterpolatedStates(false);
    integ.initialize(s);

    LaunchResult res;
    res.fidelity = "reduced";
    res.series.columns = kColumns;
    if (m.tail_bumper) {
        res.series.columns.push_back("tail_clearance_m");
        res.series.columns.push_back("tail_bumper_force_N");
    }
    const double dt = spec.simulation.output_interval;
    const int n_out = static_cast<int>(std::floor(spec.simulation.t_end / dt + 1e-9));
    res.series.rows.reserve(n_out + 1);

    m.system.realize(integ.getState(), Stage::Acceleration);
    const double balance0 = energyBooks(m, integ.getState(), snapshot(m, integ.getState()), 0).balance();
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
        const double e_bal = energyBooks(m, st, snap, log.event_energy_loss).balance() - balance0;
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
    hooks.sync = [&](const State& adv, State& rep) { m.holdback->setHistory(rep, m.holdback->history(adv)); };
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
    const EnergyBooks eb = energyBooks(m, sf, snapshot(m, sf), log.event_energy_loss);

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
    S["release_element_fracture_load_N"] = m.holdback->element().fractureForce();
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
    S["hookup_iterations"] = hook.iterations;
    S["steps"] = integ.getNumStepsTaken();
    S["realizations"] = integ.getNumRealizations();
    S["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    res.events = log.order;
    return res;
}

}  // namespace catapult

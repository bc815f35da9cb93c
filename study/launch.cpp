#include "study/launch.h"

#include "subsystems/fe/simd_target.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "model/fe_pin.h"
#include "study/background_rows.h"
#include "study/cosim/coupling.h"
#include "study/cosim/fe_pin_link.h"
#include "study/energy_books.h"
#include "study/launch_events.h"
#include "study/launch_setup.h"
#include "study/launch_summary.h"
#include "study/interrupt.h"
#include "study/recorder.h"
#include "study/stepper.h"
#include "study/wall_clock.h"
#include "subsystems/fe/vtk_writer.h"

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

void configure(RungeKuttaMersonIntegrator& integ, const SimulationSpec& sim) {
    integ.setAccuracy(sim.accuracy);
    integ.setConstraintTolerance(1e-8);
    integ.setMaximumStepSize(sim.max_step);
    integ.setAllowInterpolation(true);
    integ.setProjectInterpolatedStates(false);
}

// The FE meshes as a ParaView series, a frame every interval (none without
// a folder or without participants).
class VtkFrames {
public:
    VtkFrames(const std::string& dir, double interval, cosim::Coupling* coupling)
        : interval_(interval), coupling_(coupling) {
        if (coupling && !dir.empty()) series_ = std::make_unique<fe::VtkSeries>(dir, "tyres");
    }
    void frame(const State& s) {
        const double t = s.getTime();
        if (!series_ || t + 1e-12 < next_) return;
        series_->writeFrame(t, coupling_->vtkParts(s));
        next_ += interval_;
    }

private:
    double interval_, next_ = 0;
    cosim::Coupling* coupling_;
    std::unique_ptr<fe::VtkSeries> series_;
};

// Simulated and wall time on stderr every 100 reports, when it is a terminal.
class ProgressLine {
public:
    ProgressLine(bool wanted, double t_end, WallClock::time_point wall0)
        : on_(wanted && isatty(fileno(stderr))), t_end_(t_end), wall0_(wall0) {}
    ~ProgressLine() {
        if (on_ && shown_) std::fprintf(stderr, "\n");
    }
    void report(double t) {
        if (!on_ || ++k_ % 100 != 0) return;
        shown_ = true;
        std::fprintf(stderr, "\r  t = %.2f / %.2f s   wall %.1f s   ", t, t_end_, secondsSince(wall0_));
    }

private:
    bool on_, shown_ = false;
    double t_end_;
    WallClock::time_point wall0_;
    int k_ = 0;
};

// The stepper's hooks: a row at every report (after the checks), peaks at
// every accepted step, the held loads carried to the report state, and at
// full fidelity the coupling's exchange at every boundary.
// With rows (BackgroundRows), the rows are recorded there and the
// report state kept there too.
StepperHooks launchHooks(const LaunchModel& m, Recorder& rec, BackgroundRows* rows, ProgressLine& progress,
                         cosim::Coupling* coupling, EventLog& log, VtkFrames& vtk) {
    StepperHooks hooks;
    if (rows) {
        hooks.report = [rows, &log, &progress](const State& st) {
            rows->row(st.getTime(), st.getY(), log.event_energy_loss);
            progress.report(st.getTime());
        };
        hooks.step = [&rec, rows](const State& st) {
            rec.step(st);
            rows->flush();
            throwIfInterrupted(st.getTime());
        };
        hooks.sync = [&m, rows](const State& adv, State&) { rows->sync(StepUpdates::take(m, adv)); };
        hooks.restart = [rows](const State& adv) { rows->restart(adv); };
    } else {
        hooks.report = [&](const State& st) {
            rec.check(st);
            rec.record(st);
            progress.report(st.getTime());
        };
        // Peaks are taken at every accepted step as well as at every report, so
        // they do not depend on the output interval.
        hooks.step = [&](const State& st) {
            rec.step(st);
            throwIfInterrupted(st.getTime());
        };
        hooks.sync = [&m](const State& adv, State& rep) { StepUpdates::take(m, adv).apply(m, rep); };
    }
    if (coupling) {
        hooks.macro_step = m.spec.simulation.coupling_step;
        hooks.exchange = [coupling, &log, &vtk](State& adv) {
            const double H = coupling->exchange(adv, log);
            if (coupling->exchanged()) vtk.frame(adv);
            return H;
        };
    }
    return hooks;
}

}  // namespace

LaunchResult runLaunch(const ModelSpec& spec_in, const LaunchOptions& options) {
    const auto wall0 = WallClock::now();
    const bool full = spec_in.simulation.fidelity == Fidelity::Full;
    LaunchSetup setup = setUpLaunch(spec_in, options.mirror_tyres);
    const ModelSpec& spec = setup.spec;

    std::vector<std::string> gear_names;
    for (const GearSpec& g : spec.gears) gear_names.push_back(g.name);
    EventLog log(gear_names);
    for (const std::string& n : setup.notes) log.note(0.0, n);
    const Hookup& hook = setup.hook;
    const double x0 = hook.model->fuselage.getBodyOriginLocation(hook.state)[0];
    const double stroke_end_q = hook.shuttle_start + spec.catapult.power_stroke;
    const auto extend = [&](LaunchModel& lm) { addWitnesses(lm, log, stroke_end_q, x0, full); };
    LaunchModel m(spec, setup.build, extend);
    State s = transferState(m, *hook.model, hook.state);

    // The FE participants join the launch model: the tyres' loads at rest
    // and the pin's preload are the first held loads.
    std::optional<cosim::FePinLink> pin;
    std::optional<cosim::Coupling> coupling;
    if (full) {
        setup.tyres->attach(m, s);
        pin.emplace(fePinParams(spec_in), m, s, log);
        coupling.emplace(m.system, std::vector<cosim::Participant*>{setup.tyres.get(), &*pin},
                         spec.simulation.coupling_step, spec.simulation.t_end);
    }
    const double fe_setup_wall =
        secondsSince(wall0) - setup.calibration_wall - setup.hookup_wall - setup.recalibration_wall;

    RungeKuttaMersonIntegrator integ(m.system);
    configure(integ, spec.simulation);
    integ.initialize(s);
    m.system.realize(integ.getState(), Stage::Acceleration);
    EnergyAudit audit(
        m, [&log] { return log.event_energy_loss; }, [&coupling] { return coupling ? coupling->bookedEnergy() : 0.0; });
    audit.start(integ.getState());

    const double dt = spec.simulation.output_interval;
    const int n_out = static_cast<int>(std::floor(spec.simulation.t_end / dt + 1e-9));
    Recorder rec(m, audit, x0, hook.shuttle_start, std::size_t(n_out + 1));
    // The rows on a second thread, with a model of their own built as m
    // (reduced fidelity: at full fidelity the FE participants' threads have
    // the cores).
    std::unique_ptr<BackgroundRows> rows;
    if (options.background_rows && !full) {
        rows = std::make_unique<BackgroundRows>(std::make_unique<LaunchModel>(spec, setup.build, extend), x0,
                                                hook.shuttle_start, std::size_t(n_out + 1));
        rows->startBooks(integ.getState());
        rows->restart(integ.getState());
        rows->row(integ.getState().getTime(), integ.getState().getY(), log.event_energy_loss);
    } else {
        rec.record(integ.getState());
    }
    VtkFrames vtk(options.vtk_dir, options.vtk_interval, coupling ? &*coupling : nullptr);
    vtk.frame(integ.getAdvancedState());
    {
        ProgressLine progress(options.progress, spec.simulation.t_end, wall0);
        const StepperHooks hooks = launchHooks(m, rec, rows.get(), progress, coupling ? &*coupling : nullptr, log, vtk);
        // A row's failure comes before any failure here after it in time:
        // finish() rethrows it first.
        // A run that stops early keeps what it recorded (LaunchResult::status).
        const auto stopped = [&](std::string what, int signal) -> StoppedRun {
            if (rows) {
                try {
                    rows->finish();
                } catch (const RunError& first) {  // the rows' failure came first in time
                    what = first.what();
                    signal = 0;
                } catch (const std::exception&) {
                }
                rec.absorbRows(rows->rowsSoFar());
            }
            LaunchResult part;
            part.fidelity = full ? "full" : "reduced";
            part.cpu = fe::cpuModel();
            part.simd_target = fe::simdTarget();
            part.series = rec.takeSeries();
            part.events = log.order;
            part.status = signal ? "interrupted" : "failed";
            part.message = what;
            part.stopped_at_s = integ.getAdvancedState().getTime();
            part.summary["wall_time_s"] = secondsSince(wall0);
            return StoppedRun(what, std::move(part), signal);
        };
        try {
            runWithDenseOutput(m.system, integ, spec.simulation.t_end, dt, hooks);
        } catch (const Interrupted& e) {
            throw stopped(e.what(), e.signal);
        } catch (const RunError& e) {
            throw stopped(e.what(), 0);
        } catch (const std::exception& e) {
            throw stopped(fmt::format("integrator: {} at t = {:.4f} s", e.what(), integ.getAdvancedState().getTime()), 0);
        }
        if (rows) {
            rows->finish();
            rec.absorbRows(rows->recorder());
        }
    }

    const State& sf = integ.getState();
    m.system.realize(sf, Stage::Acceleration);
    LaunchResult res;
    res.fidelity = full ? "full" : "reduced";
    res.cpu = fe::cpuModel();
    res.simd_target = fe::simdTarget();
    res.summary = summarise({m, hook, log, rec, audit.books(sf, snapshot(m, sf)), audit.startBalance(),
                             setup.tyres.get(), pin ? &*pin : nullptr, sf.getTime(), integ.getNumStepsTaken(),
                             integ.getNumRealizations()});
    WallTimes wall;
    wall.hookup = setup.hookup_wall;
    wall.fe_calibration = setup.calibration_wall + setup.recalibration_wall;
    wall.fe_setup = fe_setup_wall;
    wall.fe = coupling ? coupling->wallTime() : 0.0;
    wall.pin_setup = pin ? pin->setupWallTime() : 0.0;
    wall.pin = pin ? pin->wallTime() : 0.0;
    wall.total = secondsSince(wall0);
    addWallTimes(res.summary, wall, full);
    res.series = rec.takeSeries();
    res.events = log.order;
    return res;
}

}  // namespace catapult

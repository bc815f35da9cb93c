// The co-simulation layer (study/cosim): the worker pool's share of jobs and
// its exceptions; the macro-step loop's contract with its participants (the
// step it picks, prepare → jobs → hold, which jobs go to the threads, errors
// as RunError, energy and VTK parts gathered); and the coupling scheme itself
// on a rigid mass held by a participant spring, against the closed-form
// oscillation: its error falls at second order in the macro step.
#include "study/cosim/coupling.h"
#include "study/cosim/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <Simbody.h>

#include "study/run_error.h"
#include "study/stepper.h"

namespace catapult::cosim {
namespace {

using SimTK::State;

// --- WorkerPool ------------------------------------------------------------

TEST(WorkerPool, EveryJobRunsOnceOnItsThreadOfTheShare) {
    WorkerPool pool(2);
    ASSERT_EQ(pool.threads(), 2);
    const std::thread::id caller = std::this_thread::get_id();
    for (int round = 0; round < 200; ++round) {  // reused, not restarted
        const std::size_t n = 1 + round % 7;
        std::vector<std::thread::id> ran_on(n);
        std::vector<int> runs(n, 0);
        pool.run(n, [&](std::size_t i) {
            ran_on[i] = std::this_thread::get_id();
            ++runs[i];
        });
        std::thread::id other{};
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_EQ(runs[i], 1) << "job " << i << " of " << n;
            if (i % 2 == 0) {
                EXPECT_EQ(ran_on[i], caller) << "job " << i;
            } else {
                EXPECT_NE(ran_on[i], caller) << "job " << i;
                if (other == std::thread::id{}) other = ran_on[i];
                EXPECT_EQ(ran_on[i], other) << "the odd jobs share one worker";
            }
        }
    }
}

TEST(WorkerPool, OneThreadRunsEverythingInOrderOnTheCaller) {
    WorkerPool pool(1);
    const std::thread::id caller = std::this_thread::get_id();
    std::vector<std::size_t> order;
    pool.run(5, [&](std::size_t i) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        order.push_back(i);
    });
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
    pool.run(0, [&](std::size_t) { ADD_FAILURE() << "no job to run"; });
}

TEST(WorkerPool, TheCallersExceptionWinsThenTheWorkersAndThePoolStaysUsable) {
    WorkerPool pool(2);
    auto thrown = [&](std::size_t n, const std::function<void(std::size_t)>& job) -> std::string {
        try {
            pool.run(n, job);
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "";
    };
    std::atomic<int> finished{0};
    // Both threads fail: the caller's (job 0's) is the one rethrown, after
    // the worker has finished its own share up to its failure.
    EXPECT_EQ(thrown(4,
                     [&](std::size_t i) {
                         if (i == 0) throw std::runtime_error("caller");
                         if (i == 3) throw std::runtime_error("worker");
                         ++finished;
                     }),
              "caller");
    EXPECT_EQ(finished.load(), 1);  // job 1 only: each thread stops at its first failure
    EXPECT_EQ(thrown(3, [&](std::size_t i) {
                  if (i == 1) throw std::runtime_error("worker");
              }),
              "worker");
    std::atomic<int> runs{0};
    EXPECT_EQ(thrown(6, [&](std::size_t) { ++runs; }), "");
    EXPECT_EQ(runs.load(), 6);
}

// --- The macro-step loop ----------------------------------------------------

// A rigid mass m on a slider along x, pushed by a force that the state holds
// (a discrete variable: what a participant hands back).
struct MassOnSlider {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::MobilizedBody::Slider body;
    SimTK::Force::MobilityConstantForce held;
    explicit MassOnSlider(double mass)
        : body(matter.Ground(), SimTK::Transform(), SimTK::Body::Rigid(SimTK::MassProperties(mass, SimTK::Vec3(0),
                                                                                           SimTK::Inertia(1))),
               SimTK::Transform()),
          held(forces, body, SimTK::MobilizerUIndex(0), 0.0) {
        system.realizeTopology();
    }
};

// What participants told, in order.
struct Told final : EventSink {
    std::vector<std::string> lines;
    void note(double t, const std::string& text) override { lines.push_back(std::to_string(t) + " " + text); }
    void released(double t) override { lines.push_back("released"); }
    void gearLiftedOff(std::size_t gear, double) override { lines.push_back("gear " + std::to_string(gear)); }
    void liftedOff(double) override { lines.push_back("liftoff"); }
};

// A participant that records what the loop asks of it.
struct Probe final : Participant {
    std::string name;
    int limit = 1;
    std::vector<bool> heavy_jobs{true};
    double energy = 0;
    std::vector<std::string>* calls = nullptr;  // shared by the probes of a test
    std::mutex* mutex = nullptr;
    std::map<std::size_t, std::thread::id> ran_on;
    double prepared_H = 0, held_H = 0;
    std::function<void(std::size_t)> fail;  // thrown from run(j)
    fe::VtkGrid grid;

    void log(const std::string& what) {
        std::lock_guard<std::mutex> lock(*mutex);
        calls->push_back(name + " " + what);
    }
    int macroStepLimit() const override { return limit; }
    void prepare(const State& s, double H, EventSink& events) override {
        prepared_H = H;
        log("prepare");
        events.note(s.getTime(), name + " prepared");
    }
    std::size_t jobs() const override { return heavy_jobs.size(); }
    bool heavy(std::size_t j) const override { return heavy_jobs[j]; }
    void run(std::size_t j) override {
        if (fail) fail(j);
        {
            std::lock_guard<std::mutex> lock(*mutex);
            ran_on[j] = std::this_thread::get_id();
        }
        log("run " + std::to_string(j));
    }
    void hold(State& s, double H, EventSink& events) override {
        held_H = H;
        log("hold");
        events.note(s.getTime() + H, name + " held");
    }
    double bookedEnergy() const override { return energy; }
    void vtkParts(const State&, std::vector<fe::VtkPart>& parts) override { parts.push_back({name, &grid}); }
};

struct Rig {
    MassOnSlider mass{1.0};
    State s = mass.system.getDefaultState();
    std::vector<std::string> calls;
    std::mutex mutex;
    Probe a, b;
    Told told;
    Rig() {
        for (Probe* p : {&a, &b}) {
            p->calls = &calls;
            p->mutex = &mutex;
        }
        a.name = "a";
        b.name = "b";
    }
};

TEST(Coupling, TheMacroStepIsTheSmallestLimitCutAtTheEnd) {
    Rig r;
    r.a.limit = 10;
    r.b.limit = Participant::kUnlimited;
    Coupling c(r.mass.system, {&r.a, &r.b}, 1e-4, 1.0);
    EXPECT_DOUBLE_EQ(c.exchange(r.s, r.told), 10 * 1e-4);
    EXPECT_TRUE(c.exchanged());
    EXPECT_DOUBLE_EQ(r.a.prepared_H, 1e-3);
    EXPECT_DOUBLE_EQ(r.b.held_H, 1e-3);
    r.b.limit = 1;
    EXPECT_DOUBLE_EQ(c.exchange(r.s, r.told), 1e-4);
    // Near the end the step is what is left of the run ...
    r.s.setTime(1.0 - 3e-5);
    EXPECT_NEAR(c.exchange(r.s, r.told), 3e-5, 1e-15);
    EXPECT_NEAR(r.a.prepared_H, 3e-5, 1e-15);
    // ... and within 1e-12 s of it nothing steps.
    r.calls.clear();
    r.s.setTime(1.0 - 1e-13);
    EXPECT_DOUBLE_EQ(c.exchange(r.s, r.told), 1e-4);
    EXPECT_FALSE(c.exchanged());
    EXPECT_TRUE(r.calls.empty());
}

TEST(Coupling, EveryParticipantPreparesThenTheJobsRunThenEveryOneHolds) {
    Rig r;
    r.a.heavy_jobs = {true, true, false};
    r.b.heavy_jobs = {true};
    r.a.energy = 2.5;
    r.b.energy = -1.0;
    Coupling c(r.mass.system, {&r.a, &r.b}, 1e-4, 1.0);
    c.exchange(r.s, r.told);
    ASSERT_EQ(r.calls.size(), 8u);
    EXPECT_EQ(r.calls[0], "a prepare");
    EXPECT_EQ(r.calls[1], "b prepare");
    EXPECT_EQ(r.calls[6], "a hold");
    EXPECT_EQ(r.calls[7], "b hold");
    std::vector<std::string> runs(r.calls.begin() + 2, r.calls.begin() + 6);
    std::sort(runs.begin(), runs.end());
    EXPECT_EQ(runs, (std::vector<std::string>{"a run 0", "a run 1", "a run 2", "b run 0"}));
    // Jobs numbered in participant order, the odd ones on the worker: a's 1
    // and b's 0 (jobs 1 and 3); a's 0 and 2 on this thread.
    const std::thread::id here = std::this_thread::get_id();
    EXPECT_EQ(r.a.ran_on[0], here);
    EXPECT_NE(r.a.ran_on[1], here);
    EXPECT_EQ(r.a.ran_on[2], here);
    EXPECT_NE(r.b.ran_on[0], here);
    // What they told, in their order.
    ASSERT_EQ(r.told.lines.size(), 4u);
    EXPECT_NE(r.told.lines[0].find("a prepared"), std::string::npos);
    EXPECT_NE(r.told.lines[3].find("b held"), std::string::npos);
    EXPECT_DOUBLE_EQ(c.bookedEnergy(), 1.5);
    const std::vector<fe::VtkPart> parts = c.vtkParts(r.s);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].name, "a");
    EXPECT_EQ(parts[1].grid, &r.b.grid);
}

TEST(Coupling, OneHeavyJobRunsEverythingOnTheCallingThread) {
    Rig r;
    r.a.heavy_jobs = {false, false, false};
    r.b.heavy_jobs = {true};
    Coupling c(r.mass.system, {&r.a, &r.b}, 1e-4, 1.0);
    c.exchange(r.s, r.told);
    const std::thread::id here = std::this_thread::get_id();
    for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(r.a.ran_on[j], here) << j;
    EXPECT_EQ(r.b.ran_on[0], here);
}

TEST(Coupling, AParticipantsFailureIsARunErrorWithItsMessage) {
    Rig r;
    r.a.heavy_jobs = {true, true};
    r.a.fail = [](std::size_t j) {
        if (j == 1) throw std::runtime_error("gear nose tyre: rubber element 7 inverted at t = 0.4 s");
    };
    Coupling c(r.mass.system, {&r.a, &r.b}, 1e-4, 1.0);
    try {
        c.exchange(r.s, r.told);
        ADD_FAILURE() << "no RunError";
    } catch (const RunError& e) {
        EXPECT_EQ(std::string(e.what()), "gear nose tyre: rubber element 7 inverted at t = 0.4 s");
    }
    r.a.fail = [](std::size_t) { throw RunError("already a RunError"); };
    EXPECT_THROW(c.exchange(r.s, r.told), RunError);
    // Something else than a run's failure is not made one.
    r.a.fail = [](std::size_t) { throw std::logic_error("a bug"); };
    EXPECT_THROW(c.exchange(r.s, r.told), std::logic_error);
}

// --- The coupling scheme ----------------------------------------------------

// A spring k from the origin to the mass, as a participant: over each macro
// step its end moves from where the last step left it to the mass's
// position now extrapolated by H at its velocity (as an FE tyre's rim does),
// and it hands back its mean force along that straight path, which the mass
// feels over the same step.
struct SpringParticipant final : Participant {
    const MassOnSlider& mass;
    double k, x_from = 0, x_to = 0, force = 0, H = 0;
    SpringParticipant(const MassOnSlider& m, double stiffness, double x0) : mass(m), k(stiffness), x_from(x0) {}
    int macroStepLimit() const override { return 1; }
    void prepare(const State& s, double step, EventSink&) override {
        H = step;
        x_to = mass.body.getOneQ(s, 0) + step * mass.body.getOneU(s, 0);
    }
    std::size_t jobs() const override { return 1; }
    bool heavy(std::size_t) const override { return true; }
    void run(std::size_t) override { force = -k * 0.5 * (x_from + x_to); }
    void hold(State& s, double, EventSink&) override {
        mass.held.setForce(s, force);
        x_from = x_to;
    }
    double bookedEnergy() const override { return 0.5 * k * x_from * x_from; }
    void vtkParts(const State&, std::vector<fe::VtkPart>&) override {}
};

// The coupled oscillation x(t) against A·cos(ωt) over about two periods:
// the largest error over the run, relative to A.
double oscillationError(double H) {
    const double mass = 2.0, k = 800.0, A = 0.01, t_end = 0.6;  // ω = 20 rad/s, period 0.31 s
    MassOnSlider m(mass);
    State s = m.system.getDefaultState();
    m.body.setOneQ(s, 0, A);
    SpringParticipant spring(m, k, A);
    Told told;
    Coupling c(m.system, {&spring}, H, t_end);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-10);
    integ.initialize(s);
    double worst = 0;
    const double omega = std::sqrt(k / mass);
    StepperHooks hooks;
    hooks.macro_step = H;
    hooks.exchange = [&](State& adv) { return c.exchange(adv, told); };
    hooks.report = [&](const State& st) {
        worst = std::max(worst, std::abs(m.body.getOneQ(st, 0) - A * std::cos(omega * st.getTime())));
    };
    runWithDenseOutput(m.system, integ, t_end, 1e-3, hooks);
    return worst / A;
}

TEST(CouplingScheme, TheHeldSpringOscillatesAsTheClosedFormAtSecondOrderInTheMacroStep) {
    // ωH = 0.02, 0.01, 0.005: the default tyres' 0.1 ms against their
    // bead-rim mode is of this order.
    const double e1 = oscillationError(1e-3), e2 = oscillationError(5e-4), e4 = oscillationError(2.5e-4);
    RecordProperty("errors", std::to_string(e1) + " " + std::to_string(e2) + " " + std::to_string(e4));
    // Second order: the error quarters as H halves (3.5 leaves room for the
    // integrator's own 1e-10 and the dense output's interpolation).
    EXPECT_GT(e1 / e2, 3.5) << e1 << " " << e2;
    EXPECT_GT(e2 / e4, 3.5) << e2 << " " << e4;
    // Measured 7.4e-4, 1.8e-4, 4.6e-5 of the amplitude (ratios 4.0): a held
    // force lagging one step behind its motion is first order and fails both.
    EXPECT_LT(e1, 1.5e-3) << "two periods at omega*H = 0.02";
}

}  // namespace
}  // namespace catapult::cosim

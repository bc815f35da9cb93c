#include "study/launch_events.h"

#include <fmt/format.h>

namespace catapult {

using namespace SimTK;

EventLog::EventLog(std::vector<std::string> gear_names)
    : gear_liftoff(gear_names.size()), gear_names_(std::move(gear_names)) {}

void EventLog::note(double t, const std::string& what) { order.push_back(fmt::format("{:.6f} {}", t, what)); }

void EventLog::released(double t) {
    if (release) return;
    release = t;
    note(t, "release");
}

void EventLog::gearLiftedOff(std::size_t gear, double t) {
    if (gear_liftoff[gear]) return;
    gear_liftoff[gear] = t;
    note(t, "liftoff " + gear_names_[gear]);
}

void EventLog::liftedOff(double t) {
    if (liftoff) return;
    liftoff = t;
    note(t, "liftoff");
}

namespace {

// Release: the neck strain reaches the fracture strain ε_m.
class ReleaseWitness final : public TriggeredEventHandler {
public:
    ReleaseWitness(const LaunchModel& m, EventLog& log)
        : TriggeredEventHandler(Stage::Velocity), m_(m), log_(log) {
        getTriggerInfo().setTriggerOnFallingSignTransition(false);
    }
    Real getValue(const State& s) const override {
        if (m_.holdback->heldLoad(s).active) return -1.0;  // the FE pin breaks on its own (its participant)
        if (m_.holdback->history(s).failure_time >= 0) return 1.0;
        return m_.holdback->report(s).element.fracture_margin;
    }
    void handleEvent(State& s, Real, bool&) const override {
        if (log_.release) return;
        m_.holdback->markFailed(s, s.getTime());
        log_.released(s.getTime());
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
        log_.gearLiftedOff(gear_, s.getTime());
        if (log_.liftoff) return;
        for (const GearForce* g : m_.gears)
            if (g->maxDeflection(s) > 0) return;
        log_.liftedOff(s.getTime());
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

}  // namespace

void addWitnesses(LaunchModel& lm, EventLog& log, double stroke_end_q, double x0, bool fe_tyres) {
    lm.system.addEventHandler(new ReleaseWitness(lm, log));
    lm.system.addEventHandler(new StrokeEndWitness(lm, log, stroke_end_q, x0));
    // With FE tyres lift-off is when a gear's tyres have no node on the
    // deck, seen at the coupling steps (their participant).
    if (!fe_tyres)
        for (std::size_t g = 0; g < lm.gears.size(); ++g) lm.system.addEventHandler(new LiftoffWitness(lm, log, g));
    if (lm.tail_bumper) lm.system.addEventHandler(new TailStrikeWitness(lm, log));
}

}  // namespace catapult

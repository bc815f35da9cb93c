#pragma once
/// The co-simulation's participants: finite-element bodies coupled to the
/// Simbody launch model by the multirate scheme of architecture.md (FE
/// first, then Simbody over the same macro step). A participant does not
/// know how it is coupled: the macro-step loop (coupling.h) asks each one,
/// through this interface only, for the step it allows, its work for the
/// step (jobs the loop spreads over its threads), what Simbody holds over
/// the step, its energy and its VTK parts. What it finds worth telling (an
/// event of the launch, a change of how it is integrated) goes to the
/// EventSink it is given.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Simbody.h>

#include "subsystems/fe/vtk_writer.h"

namespace catapult::cosim {

/// What participants tell the launch.
class EventSink {
public:
    virtual ~EventSink() = default;
    /// A line of the run's events (a state change, a figure worth keeping).
    virtual void note(double t, const std::string& text) = 0;
    /// The holdback has let go: the release element's first failure.
    virtual void released(double t) = 0;
    /// Gear `gear`'s tyres have left the deck.
    virtual void gearLiftedOff(std::size_t gear, double t) = 0;
    /// Every tyre has left the deck.
    virtual void liftedOff(double t) = 0;
};

class Participant {
public:
    /// No limit on the macro step (macroStepLimit).
    static constexpr int kUnlimited = std::numeric_limits<int>::max();

    virtual ~Participant() = default;

    /// The longest macro step it allows from now, in coupling steps (≥ 1;
    /// kUnlimited: it has nothing stiff to couple, e.g. a broken pin).
    virtual int macroStepLimit() const = 0;
    /// The start of the macro step [t, t + H], t = s.getTime(): read its
    /// bodies' poses and velocities at t from s (realized to Velocity) and
    /// aim at their poses extrapolated by H; decide what its jobs are.
    virtual void prepare(const SimTK::State& s, double H, EventSink& events) = 0;
    /// The step's independent pieces of work, each safe on its own thread.
    virtual std::size_t jobs() const = 0;
    /// Whether job j integrates an FE body (milliseconds) rather than only
    /// carrying one (microseconds): the loop starts threads for two or more.
    virtual bool heavy(std::size_t j) const = 0;
    /// Job j over [t, t + H]. Throws std::runtime_error (naming the
    /// component, the element and the time) when the FE body fails.
    virtual void run(std::size_t j) = 0;
    /// After every job: write into s what Simbody holds over [t, t + H]
    /// (its discrete variables: the held wrenches or forces), and tell what
    /// happened over the step.
    virtual void hold(SimTK::State& s, double H, EventSink& events) = 0;
    /// Its part of the launch's energy books beyond what the Simbody force
    /// elements book themselves, J (as of the last step).
    virtual double bookedEnergy() const = 0;
    /// Its meshes at the last step, for a VTK frame at the state s; the
    /// grids stay valid until its next step.
    virtual void vtkParts(const SimTK::State& s, std::vector<fe::VtkPart>& parts) = 0;
};

}  // namespace catapult::cosim

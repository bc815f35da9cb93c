#pragma once
/// The FE tyres as one participant of the co-simulation: a tyre per wheel,
/// its rim moving with the wheel body over each macro step, its mean wrench
/// on the wheel held by the gear (GearForce::setHeldLoad).
///
/// - Mirror pairs: a pair of like tyres whose wheels move as mirror images
///   through the deck's plane y = 0 (a symmetric aircraft on the centreline)
///   is integrated once, the second tyre the image of the first, for as long
///   as their wheels' motions stay images to 1e-9 (checked at every step).
/// - In the air a tyre is carried rigidly by its wheel (FeTyre::freeze) and
///   integrated again near the deck; while every tyre is carried the macro
///   step grows to kCarriedCouplingSteps coupling steps.
/// - Lift-off of a gear: the step at whose start its tyres have no node on
///   the deck.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "model/builder.h"
#include "model/spec.h"
#include "study/cosim/participant.h"
#include "subsystems/fe/fe_tyre.h"
#include "subsystems/gear_force.h"

namespace catapult::cosim {

/// Macro steps while all tyres are carried, in coupling steps: 1 ms at the
/// default 0.1 ms, 5 mm of a 5 m/s descent, a third of the clearance at
/// which a carried tyre is integrated again.
constexpr int kCarriedCouplingSteps = 10;

class FeTyreSet final : public Participant {
public:
    /// The FE tyres placed on the wheels of a solved hook-up (model m, state
    /// s): each a copy of its gear's inflated tyre (inflated[g]), placed just
    /// clear of the deck under its wheel and pressed down to the hook-up's
    /// axle height. A wheel like one already placed (the same tyre at the
    /// same height and attitude: the twin nose wheels, the left and right
    /// mains of the symmetric aircraft) takes a copy of it; the distinct ones
    /// are pressed at the same time on two threads. `mirror`: pair mirror
    /// images (false: integrate every tyre, for tests).
    FeTyreSet(const ModelSpec& spec, const LaunchModel& m, SimTK::State& s,
              const std::vector<const fe::FeTyre*>& inflated, bool mirror);

    /// What gear g's tyres carry on the deck at rest after placing, N.
    double deckLoadAtRest(std::size_t gear) const;
    /// The run's notes on the mirror pairs found at placing.
    std::vector<std::string> pairingNotes() const;
    /// Joins the launch model m (of the same spec, state s a copy of the
    /// placing's): the tyres' loads at rest are the gears' first held loads.
    void attach(const LaunchModel& m, SimTK::State& s);
    /// The stable step of the first tyre, s (the run's summary).
    double step() const;
    /// The step of gear g's first tyre (with its bead region subcycled, the
    /// rest's), and its bead region's step, s, at the last estimate.
    double step(std::size_t gear) const;
    double beadStep(std::size_t gear) const;
    /// Whether the tyres can bottom on their rims (they have flanges to
    /// bottom on), and how long a tyre of gear g was bottomed (its inside on
    /// the rim) over the run, s.
    bool canBottom() const;
    double bottomedTime(std::size_t gear) const { return bottomed_time_[gear]; }
    /// The wall time gear g's tyres took to integrate (or carry) over the
    /// run so far, s: each integrated tyre's own job, on whichever thread
    /// ran it (a mirror image costs nothing). Against the coupling's wall
    /// time it shows how evenly the tyres share the threads.
    double steppingWallTime(std::size_t gear) const;

    int macroStepLimit() const override;
    void prepare(const SimTK::State& s, double H, EventSink& events) override;
    std::size_t jobs() const override { return active_.size(); }
    bool heavy(std::size_t j) const override;
    void run(std::size_t j) override;
    void hold(SimTK::State& s, double H, EventSink& events) override;
    /// The tyres' energy and what they dissipated (each mirror image counted
    /// as its partner), J: the gears book only the work of the held loads.
    double bookedEnergy() const override;
    void vtkParts(const SimTK::State& s, std::vector<fe::VtkPart>& parts) override;

private:
    // One FE tyre on its wheel, and the wheel's motion at the last exchange.
    struct Wheel {
        std::size_t gear = 0;
        int wheel = 0;
        fe::FeTyre tyre;
        fe::RigidMotion m0;          // at the start of the coming step
        fe::RigidMotion m1;          // its aim at the end of the step
        fe::Wrench wrench;           // mean over the last step
        HeldTyreLoad held{};         // its load at rest on the deck after placing
        double off_deck_since = -1;  // since when no node has touched the deck, s (−1: on it)
        double spin_lag = std::numeric_limits<double>::quiet_NaN();  // FeTyre::spinLag at the last exchange, rad/s
        int image_of = -1;  // while its wheel moves as the mirror image of that one's: not integrated
        bool bottomed = false;  // its inside on the rim at the last exchange
        std::string name{};  // "nose tyre 2", for the run's events
        std::string part{};  // "nose_2", its VTK part
        double stepping_wall = 0;  // its own integration (or carrying) so far, wall s
    };
    void pairMirrorImages(const std::vector<std::string>& keys, const std::vector<fe::Wrench>& at_rest);
    void carryOrThaw(double t_end_step, EventSink& events);
    void noteLiftoff(double t, EventSink& events);
    void noteBottoming(double t, double H, EventSink& events);

    const LaunchModel* m_ = nullptr;  // the launch model, once attached
    std::vector<Wheel> w_;
    std::vector<std::size_t> active_;  // the step's integrated tyres (not mirror images)
    double H_ = 0;                     // the step's length, s
    bool restep_ = false;              // the step re-estimates the stable steps
    double next_restep_ = 5e-3;        // s
    std::vector<int> gear_contact_, contact_;  // per gear: nodes on the deck at the last and this step
    std::vector<double> bottomed_time_;        // per gear, s
    std::vector<char> gear_bottomed_;          // per gear: a tyre bottomed in this step
    std::vector<fe::VtkGrid> grids_;    // made at the first frame
};

}  // namespace catapult::cosim

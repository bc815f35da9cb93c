#pragma once
/// The launch's energy books: what every force element reports at one state
/// (a snapshot, evaluated once), and the total mechanical energy plus the
/// work and dissipation integrals, constant for an exact solution.
#include <functional>
#include <vector>

#include <Simbody.h>

#include "model/builder.h"

namespace catapult {

/// Every force element's report at one state, evaluated once.
struct Snapshot {
    std::vector<GearReport> gears;
    HoldbackReport holdback;
    CatapultReport catapult;
    AirframeReport airframe;
    TailBumperReport tail;  ///< zero without a tail bumper
};

/// Needs the Dynamics stage (the reports' forces).
Snapshot snapshot(const LaunchModel& m, const SimTK::State& s);

struct EnergyBooks {
    double ke = 0, pe = 0, stored = 0, w_motor = 0, w_thrust = 0, w_aero = 0, dissipated = 0;
    double fe = 0;  ///< the FE participants' part (cosim::Participant::bookedEnergy), J
    double balance() const { return ke + pe + stored - w_motor - w_thrust - w_aero + dissipated + fe; }
};

/// The books at state s (Acceleration stage) from its snapshot r.
/// event_loss: kinetic energy removed by impulsive events so far, J; fe: the
/// FE participants' part, J. The holdback's work ∫F·ḋ is booked as stored
/// (its elastic energy plus what it dissipated).
EnergyBooks energyBooks(const LaunchModel& m, const SimTK::State& s, const Snapshot& r, double event_loss,
                        double fe);

/// The books of one run against their balance at its start.
class EnergyAudit {
public:
    /// event_loss and fe give the impulsive events' loss and the FE part as
    /// of now (the event log's and the coupling's).
    EnergyAudit(const LaunchModel& m, std::function<double()> event_loss, std::function<double()> fe);
    /// Takes the start's balance at s (Acceleration stage).
    void start(const SimTK::State& s);
    EnergyBooks books(const SimTK::State& s, const Snapshot& r) const;
    /// The balance at s less the start's, J.
    double drift(const SimTK::State& s, const Snapshot& r) const { return books(s, r).balance() - balance0_; }
    double startBalance() const { return balance0_; }

private:
    const LaunchModel& m_;
    std::function<double()> event_loss_, fe_;
    double balance0_ = 0;
};

}  // namespace catapult

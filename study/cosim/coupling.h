#pragma once
/// The macro-step loop of the co-simulation: at every boundary t_n the FE
/// participants advance over the coming macro step [t_n, t_n + H] towards
/// their bodies' poses extrapolated by H, and what they hand back (the mean
/// wrench or force over that step) is held while Simbody takes the same step
/// (study/stepper.h calls exchange() at every boundary). The force and the
/// motion then cover the same interval; holding the previous step's wrench
/// instead (a lag of H) made the stiff bead–rim mode of the FE tyres grow,
/// at H = 0.1 ms within 0.16 s. The bodies' paths always aim at their actual
/// poses plus one step, so no error accumulates.
///
/// The loop knows the participants only through cosim::Participant and owns
/// the threads their jobs run on.
#include <vector>

#include <Simbody.h>

#include "study/cosim/participant.h"
#include "study/cosim/worker_pool.h"

namespace catapult::cosim {

class Coupling {
public:
    /// participants in the order their jobs are numbered (and their events
    /// told); coupling_step H₀ (s): the macro step is the smallest of the
    /// participants' macroStepLimit() times H₀, cut at t_end; `threads` in
    /// all, this one counted.
    Coupling(const SimTK::System& system, std::vector<Participant*> participants, double coupling_step,
             double t_end, int threads = 2);

    /// The exchange at the boundary t = s.getTime(): prepare, run the jobs
    /// (on the threads when two or more are heavy), hold. Returns the macro
    /// step H (s); exchanged() says whether the participants stepped (not
    /// within 1e-12 s of t_end). A participant's std::runtime_error comes
    /// out as RunError with its message.
    double exchange(SimTK::State& s, EventSink& events);
    bool exchanged() const { return exchanged_; }

    /// Σ bookedEnergy() of the participants, J.
    double bookedEnergy() const;
    /// Every participant's VTK parts at the last exchange.
    std::vector<fe::VtkPart> vtkParts(const SimTK::State& s);
    /// Wall time spent in exchange(), s.
    double wallTime() const { return wall_; }

private:
    struct Job {
        Participant* participant;
        std::size_t index;
    };
    const SimTK::System& system_;
    std::vector<Participant*> participants_;
    double coupling_step_, t_end_;
    WorkerPool pool_;
    std::vector<Job> jobs_;  // the step's, reused
    bool exchanged_ = false;
    double wall_ = 0;
};

}  // namespace catapult::cosim

#include "study/cosim/coupling.h"

#include <algorithm>
#include <stdexcept>

#include "study/run_error.h"
#include "study/wall_clock.h"

namespace catapult::cosim {

Coupling::Coupling(const SimTK::System& system, std::vector<Participant*> participants, double coupling_step,
                   double t_end, int threads)
    : system_(system), participants_(std::move(participants)), coupling_step_(coupling_step), t_end_(t_end),
      pool_(threads) {}

double Coupling::exchange(SimTK::State& s, EventSink& events) {
    const auto w0 = WallClock::now();
    exchanged_ = false;
    system_.realize(s, SimTK::Stage::Velocity);
    int steps = Participant::kUnlimited;
    for (const Participant* p : participants_) steps = std::min(steps, p->macroStepLimit());
    const double H_step = std::max(steps, 1) * coupling_step_;
    const double H = std::min(H_step, t_end_ - s.getTime());
    if (H <= 1e-12) return H_step;

    jobs_.clear();
    std::size_t heavy = 0;
    for (Participant* p : participants_) {
        p->prepare(s, H, events);
        for (std::size_t j = 0; j < p->jobs(); ++j) {
            jobs_.push_back({p, j});
            heavy += p->heavy(j) ? 1 : 0;
        }
    }
    auto run = [&](std::size_t i) { jobs_[i].participant->run(jobs_[i].index); };
    try {
        if (heavy < 2) {
            for (std::size_t i = 0; i < jobs_.size(); ++i) run(i);
        } else {
            pool_.run(jobs_.size(), run);
        }
    } catch (const RunError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw RunError(e.what());  // names the component, the element and the time
    }
    for (Participant* p : participants_) p->hold(s, H, events);
    exchanged_ = true;
    wall_ += secondsSince(w0);
    return H;
}

double Coupling::bookedEnergy() const {
    double e = 0;
    for (const Participant* p : participants_) e += p->bookedEnergy();
    return e;
}

std::vector<fe::VtkPart> Coupling::vtkParts(const SimTK::State& s) {
    std::vector<fe::VtkPart> parts;
    for (Participant* p : participants_) p->vtkParts(s, parts);
    return parts;
}

}  // namespace catapult::cosim

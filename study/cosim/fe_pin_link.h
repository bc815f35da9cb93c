#pragma once
/// The FE breaking pin as a participant of the co-simulation: its grip
/// follows the nose gear's holdback fitting along the holdback line (the
/// fitting's elongation extrapolated over each macro step), and its mean bar
/// force over the step is the holdback force Simbody holds
/// (HoldbackForce::setHeldLoad). The holdback releases when its first
/// element fails; once no chain of live elements joins its ends it has
/// broken through and the bar lets go over its removal steps; from then on
/// it is out of the coupling.
#include <cstddef>
#include <vector>

#include "model/builder.h"
#include "study/cosim/participant.h"
#include "subsystems/fe/fe_pin.h"

namespace catapult::cosim {

class FePinLink final : public Participant {
public:
    /// The pin p on the holdback of the launch model m at the hook-up state
    /// s: preloaded at rest to the holdback force there (the holdback's
    /// length at hook-up is what makes it carry that load) and its force set
    /// as the held one; the run's events note its mesh, step and mass
    /// scaling. Throws RunError when the preload fails.
    FePinLink(const fe::FePinParams& p, const LaunchModel& m, SimTK::State& s, EventSink& events);

    const fe::FePin& pin() const { return pin_; }
    /// The bar's force at the first element failure, N (0: not failed).
    double fractureForce() const { return fracture_force_; }
    /// Wall time of the preload and of the pin's own stepping, s.
    double setupWallTime() const { return setup_wall_; }
    double wallTime() const { return wall_; }

    int macroStepLimit() const override;
    void prepare(const SimTK::State& s, double H, EventSink& events) override;
    std::size_t jobs() const override { return live_ ? 1 : 0; }
    bool heavy(std::size_t) const override { return true; }
    void run(std::size_t j) override;
    void hold(SimTK::State& s, double H, EventSink& events) override;
    /// 0: the holdback adapter books the pin's work as its own work_in (the
    /// bar's and the pin's energy and what they dissipated); the pin's own
    /// books close separately (pin_energy_residual in the summary).
    double bookedEnergy() const override { return 0.0; }
    void vtkParts(const SimTK::State& s, std::vector<fe::VtkPart>& parts) override;

private:
    // While it holds anything (not yet broken through and let go).
    bool holds() const { return !(pin_.separated() && pin_.status().force == 0.0); }

    const LaunchModel& m_;
    fe::FePin pin_;
    double d0_model_ = 0, d0_ = 0;  // the holdback's elongation at hook-up, and the pin's after its preload, m
    bool live_ = false;             // the step advances the pin
    double H_ = 0, target_ = 0, force_ = 0;  // the step: s, the fitting's aim (m), the mean bar force (N)
    double fracture_force_ = 0;
    bool release_noted_ = false, separation_noted_ = false;
    double setup_wall_ = 0, wall_ = 0;
    fe::VtkGrid grid_;  // made at the first frame
};

}  // namespace catapult::cosim

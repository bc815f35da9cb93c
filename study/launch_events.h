#pragma once
/// The launch's events: the times at which they happened and the run's list
/// of them, and the Simbody witness functions that locate the ones the rigid
/// model sees (release of the lumped element, end of the power stroke and
/// launch bar separation, lift-off on analytic tyres, tail strike). The FE
/// participants tell theirs through the same log (cosim::EventSink).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/builder.h"
#include "study/cosim/participant.h"

namespace catapult {

class EventLog final : public cosim::EventSink {
public:
    /// The gears' names, in the model's order (for "liftoff NAME").
    explicit EventLog(std::vector<std::string> gear_names);

    std::optional<double> release, stroke_end, separation, liftoff, tail_strike;
    std::vector<std::optional<double>> gear_liftoff;  ///< per gear
    double end_speed = 0, stroke_length = 0;          ///< at separation: m/s, m
    double event_energy_loss = 0;  ///< kinetic energy removed by impulsive events, J
    std::vector<std::string> order;  ///< "t what", in the order they were told

    void note(double t, const std::string& what) override;
    /// The first call of each sets the time and notes the event; later ones
    /// change nothing.
    void released(double t) override;
    void gearLiftedOff(std::size_t gear, double t) override;
    void liftedOff(double t) override;

private:
    std::vector<std::string> gear_names_;
};

/// Adds the witnesses to lm's system (from LaunchModel's extend callback):
/// release (the lumped element reaching its fracture strain; silent while
/// the FE pin's force is held), the power stroke's end at the shuttle
/// coordinate stroke_end_q (x0: the CG's travel counts from it), lift-off of
/// each gear unless the tyres are FE tyres (their participant sees it), and
/// the tail strike when the model has a tail bumper.
void addWitnesses(LaunchModel& lm, EventLog& log, double stroke_end_q, double x0, bool fe_tyres);

}  // namespace catapult

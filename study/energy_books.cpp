#include "study/energy_books.h"

namespace catapult {

Snapshot snapshot(const LaunchModel& m, const SimTK::State& s) {
    Snapshot r;
    for (const GearForce* g : m.gears) r.gears.push_back(g->report(s));
    r.holdback = m.holdback->report(s);
    r.catapult = m.catapult->report(s);
    r.airframe = m.airframe->report(s);
    if (m.tail_bumper) r.tail = m.tail_bumper->report(s);
    return r;
}

EnergyBooks energyBooks(const LaunchModel& m, const SimTK::State& s, const Snapshot& r, double event_loss,
                        double fe) {
    EnergyBooks e;
    e.ke = m.system.calcKineticEnergy(s);
    e.pe = m.gravityEnergy(s);
    e.w_motor = r.catapult.work_motor;
    e.w_thrust = r.airframe.work_thrust;
    e.w_aero = r.airframe.work_aero;
    e.dissipated = r.catapult.dissipated_brake + event_loss;
    for (const GearReport& g : r.gears) {
        e.stored += g.stored_energy;
        e.dissipated += g.dissipated_strut + g.dissipated_tyre;
    }
    // Work done on the holdback: its elastic energy plus what it dissipated.
    e.stored += r.holdback.work_in;
    e.stored += r.tail.contact.stored_energy;
    e.dissipated += r.tail.dissipated;
    e.fe = fe;
    return e;
}

EnergyAudit::EnergyAudit(const LaunchModel& m, std::function<double()> event_loss, std::function<double()> fe)
    : m_(m), event_loss_(std::move(event_loss)), fe_(std::move(fe)) {}

void EnergyAudit::start(const SimTK::State& s) { balance0_ = books(s, snapshot(m_, s)).balance(); }

EnergyBooks EnergyAudit::books(const SimTK::State& s, const Snapshot& r) const {
    return energyBooks(m_, s, r, event_loss_(), fe_());
}

}  // namespace catapult

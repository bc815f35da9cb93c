#pragma once
/// What a launch records: a row of the time series per output interval
/// (the columns of interfaces.md and more), the largest values over every
/// accepted step, and the checks that stop a run gone wrong (a state gone
/// NaN, a diverged fuselage, a tyre pressed down to its rim).
#include <limits>
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/builder.h"
#include "study/energy_books.h"
#include "study/launch.h"

namespace catapult {

/// Largest values over the run.
struct Peaks {
    double nlg_force = 0, mlg_force = 0, nlg_stroke = 0, mlg_stroke = 0, holdback_force = 0;
    double tail_clearance = std::numeric_limits<double>::infinity(), tail_force = 0;
    /// The largest tyre deflection of the nose gear and of either main gear
    /// over the section height (GearForce::sectionHeight).
    double nlg_deflection_ratio = 0, mlg_deflection_ratio = 0;
    std::vector<double> section;  ///< per gear, m
    void add(const Snapshot& r);
};

class Recorder {
public:
    /// x0: the CG's x at hook-up; shuttle_start: the shuttle coordinate at
    /// t = 0; rows: how many to reserve.
    Recorder(const LaunchModel& m, const EnergyAudit& audit, double x0, double shuttle_start, std::size_t rows);

    /// A row of the series at st (an output time), its peaks taken.
    void record(const SimTK::State& st);
    /// An accepted step (Acceleration stage): its peaks taken.
    void step(const SimTK::State& st);
    /// Throws RunError naming the component and the time when the state has
    /// gone NaN or the fuselage has diverged.
    void check(const SimTK::State& st) const;

    const TimeSeries& series() const { return series_; }
    TimeSeries takeSeries() { return std::move(series_); }
    const Peaks& peaks() const { return peaks_; }

private:
    // Throws RunError for a tyre pressed down to its rim: the analytic
    // tyre's law ends there, so the run cannot go on honestly.
    void checkTyres(const Snapshot& r, double t) const;

    const LaunchModel& m_;
    const EnergyAudit& audit_;
    double x0_, shuttle_start_;
    TimeSeries series_;
    Peaks peaks_;
};

}  // namespace catapult

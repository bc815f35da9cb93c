#pragma once
/// What a launch records: a row of the time series per output interval
/// (the columns of interfaces.md and more), the largest values over every
/// accepted step, and the checks that stop a run gone wrong (a state gone
/// NaN, a diverged fuselage, a tyre pressed down to its rim).
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include <Simbody.h>

#include "model/builder.h"
#include "study/energy_books.h"
#include "study/launch.h"

namespace catapult {

/// The largest mean of a signal over any window of `window` seconds of the
/// rows it is given (a moving average; rows at the output interval).
struct WindowPeak {
    explicit WindowPeak(double window) : window(window) {}
    double window;  ///< s
    double peak = 0;
    void add(double t, double value);

private:
    std::deque<std::pair<double, double>> rows_;
    double sum_ = 0, first_ = std::numeric_limits<double>::quiet_NaN();
};

/// Largest values over the run.
struct Peaks {
    double nlg_force = 0, mlg_force = 0, nlg_stroke = 0, mlg_stroke = 0, holdback_force = 0;
    double tail_clearance = std::numeric_limits<double>::infinity(), tail_force = 0;
    /// The largest tyre deflection of the nose gear and of either main gear
    /// over the section height (GearForce::sectionHeight).
    double nlg_deflection_ratio = 0, mlg_deflection_ratio = 0;
    std::vector<double> section;  ///< per gear, m
    /// The gears' deck normal forces averaged over 10 ms of the recorded
    /// rows: the load without the FE tyres' contact chatter (nodes entering
    /// and leaving the deck, the tyre's own modes at some hundred hertz,
    /// whose single-row spikes reach half the load), which a 10 ms
    /// mean takes out while it keeps the release peak and the gears' own
    /// modes (the strut and tyre at about 20 Hz lose under 10 %).
    WindowPeak nlg_force_10ms{0.010}, mlg_force_10ms{0.010};
    /// How long the catapult's motor ran at its power limit and at its
    /// voltage limit, over the recorded rows (each row's state held to the
    /// next), s.
    double power_limited_time = 0, voltage_limited_time = 0;
    double last_row_time = std::numeric_limits<double>::quiet_NaN();
    void add(const Snapshot& r);
    /// A recorded row (every output interval): the windowed peaks.
    void addRow(double t, const Snapshot& r);
    /// The peaks of both, those of the steps here and of the rows in
    /// `rows` (BackgroundRows): the windowed peaks are the rows'.
    void merge(const Peaks& rows);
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

    /// The rows recorded by another recorder of the same launch (on the
    /// row thread, BackgroundRows) become this one's, with their peaks;
    /// this one has recorded no rows.
    void absorbRows(Recorder& rows);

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

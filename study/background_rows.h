#pragma once
/// The time series' rows recorded on a second thread, beside the integrator.
///
/// A row is taken at every output interval from the step's interpolated
/// state, which has to be realized through Acceleration on its own: at the
/// default model's 1 ms rows and ~3.4 ms steps that is 5000 realizations
/// beside the integrator's 8900 (Recorder::check and ::record were 31 % of the
/// reduced run in perf; with a row a second the run took 37 % less time).
/// Here the driver's thread hands each row's time and y over and steps on,
/// and this thread realizes and records them: with a second core free the
/// default reduced launch ran in 0.221 s instead of 0.304 s (process 0.265 s
/// instead of 0.346 s, AMD EPYC, 2 cores). With the other core busy it gains
/// nothing (with jobs handed over a step at a time it cost 6 % more; in
/// batches, BackgroundRows::kBatch, as much as in line), hence an option
/// (LaunchOptions::background_rows) for the single launch, not for sweeps
/// that already fill the cores.
///
/// Simbody's System is not safe to realize on two threads at once (its
/// GeneralForceSubsystem keeps the state being evaluated in a member), so
/// the rows are realized by a LaunchModel of their own, built from the same
/// spec, options and witnesses as the driver's: the two systems have the
/// same topology, subsystems and state layout, so a State of either is a
/// State of both (Simbody checks the topology version, which they share),
/// and the rows are the same numbers as when the driver records them itself
/// (tests/test_background_rows.cpp compares them).
///
/// The thread's report state follows the driver's exactly: restart() where
/// the stepper restarts its own from the advanced state (start, events),
/// sync() where it copies the auto-update variables over (every step), and
/// row() at every report. A row's failure (Recorder::check, a tyre on its
/// rim: a RunError; anything else Simbody throws becomes one as in
/// runLaunch) stops the thread; the driver sees it at its next flush() or at
/// finish(), which rethrow it, and a failure of the driver's own after that
/// row's time must give way to it (finish() first): the run stops at the
/// first failure in time, as when the rows are recorded in line.
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <Simbody.h>

#include "model/builder.h"
#include "study/energy_books.h"
#include "study/recorder.h"

namespace catapult {

/// The discrete variables of a launch model that change at every step
/// (auto-update variables and the held loads), copied from the advanced
/// state to the report state: one definition for the stepper's sync hook and
/// for the row thread.
struct StepUpdates {
    ReleaseElementHistory holdback_history;
    HeldHoldbackLoad holdback_load;
    std::vector<HeldTyreLoad> tyre_loads;  ///< FE tyres only: gear by gear, wheel by wheel
    static StepUpdates take(const LaunchModel& m, const SimTK::State& advanced);
    void apply(const LaunchModel& m, SimTK::State& report) const;
};

class BackgroundRows {
public:
    /// model: built like the driver's (same spec, options and witnesses),
    /// used by this object only. x0, shuttle_start, rows: as for Recorder.
    BackgroundRows(std::unique_ptr<LaunchModel> model, double x0, double shuttle_start, std::size_t rows);
    /// Stops the thread without rethrowing (the run failed elsewhere).
    ~BackgroundRows();
    BackgroundRows(const BackgroundRows&) = delete;
    BackgroundRows& operator=(const BackgroundRows&) = delete;

    /// The energy books' start, at s (Acceleration stage), as EnergyAudit::start.
    void startBooks(const SimTK::State& s);
    /// The report state restarts from the advanced state s.
    void restart(const SimTK::State& s);
    /// The advanced state's step updates (taken with the driver's model),
    /// to the report state.
    void sync(StepUpdates updates);
    /// A row at the report state's time t with y (the report state's
    /// y); event_loss: the impulsive events' kinetic energy loss so far, J.
    void row(double t, const SimTK::Vector& y, double event_loss);
    /// Hands the jobs so far to the thread once there are kBatch of them
    /// (the driver calls it at every step); rethrows a row's failure.
    void flush() { flush(kBatch); }
    /// Waits for every row; rethrows a row's failure. The rows are then
    /// the recorder's.
    void finish();
    /// After finish(): the recorder with the rows and their peaks.
    Recorder& recorder() { return *recorder_; }
    /// For a run that stopped early (after finish() threw, or instead of
    /// it): the thread stopped, the rows recorded until then, the queued
    /// ones dropped.
    Recorder& rowsSoFar() {
        stop();
        return *recorder_;
    }

private:
    struct Job {
        enum class Kind { Restart, Sync, Row } kind = Kind::Row;
        std::unique_ptr<SimTK::State> state;  // Restart
        StepUpdates updates;                  // Sync
        double t = 0, event_loss = 0;         // Row
        std::vector<double> y;                // Row
    };
    // Jobs handed over at once: each hand-over may wake the thread, and
    // with the other core busy a wake-up per step (1461 in the default
    // launch) cost 6 % of the run in switches; 64 jobs are ~14 steps of
    // ~3.4 rows and a sync each.
    static constexpr std::size_t kBatch = 64;
    void flush(std::size_t at_least);
    void run();
    void apply(Job& job);
    void stop();

    std::unique_ptr<LaunchModel> model_;
    double event_loss_ = 0;  // the row being recorded's (the audit's)
    EnergyAudit audit_;
    std::unique_ptr<Recorder> recorder_;
    SimTK::State report_;

    std::vector<Job> pending_;  // the driver's, not yet handed over
    std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::vector<Job> queue_;    // handed over, under mutex_
    bool busy_ = false, done_ = false, failed_ = false;
    std::exception_ptr failure_;
    std::thread thread_;
};

}  // namespace catapult

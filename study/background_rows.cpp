#include "study/background_rows.h"

#include <utility>

#include <fmt/format.h>

#include "study/run_error.h"

namespace catapult {

using namespace SimTK;

StepUpdates StepUpdates::take(const LaunchModel& m, const State& adv) {
    StepUpdates u;
    u.holdback_history = m.holdback->history(adv);
    u.holdback_load = m.holdback->heldLoad(adv);
    if (m.options.fe_tyres)
        for (std::size_t g = 0; g < m.gears.size(); ++g)
            for (std::size_t i = 0; i < m.wheels[g].size(); ++i) u.tyre_loads.push_back(m.gears[g]->heldLoad(adv, int(i)));
    return u;
}

void StepUpdates::apply(const LaunchModel& m, State& rep) const {
    m.holdback->setHistory(rep, holdback_history);
    m.holdback->setHeldLoad(rep, holdback_load);
    std::size_t k = 0;
    if (m.options.fe_tyres)
        for (std::size_t g = 0; g < m.gears.size(); ++g)
            for (std::size_t i = 0; i < m.wheels[g].size(); ++i) m.gears[g]->setHeldLoad(rep, int(i), tyre_loads[k++]);
}

BackgroundRows::BackgroundRows(std::unique_ptr<LaunchModel> model, double x0, double shuttle_start,
                               std::size_t rows)
    : model_(std::move(model)),
      audit_(*model_, [this] { return event_loss_; }, [] { return 0.0; }),
      recorder_(std::make_unique<Recorder>(*model_, audit_, x0, shuttle_start, rows)) {
    thread_ = std::thread([this] { run(); });
}

BackgroundRows::~BackgroundRows() { stop(); }

void BackgroundRows::stop() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
        queue_.clear();  // nothing left after finish(); a failed run's rows are not wanted
    }
    wake_.notify_one();
    if (thread_.joinable()) thread_.join();
}

void BackgroundRows::startBooks(const State& s) {
    // Before any job: the thread only waits until then.
    audit_.start(s);
}

void BackgroundRows::restart(const State& s) {
    Job j;
    j.kind = Job::Kind::Restart;
    j.state = std::make_unique<State>(s);
    pending_.push_back(std::move(j));
}

void BackgroundRows::sync(StepUpdates updates) {
    Job j;
    j.kind = Job::Kind::Sync;
    j.updates = std::move(updates);
    pending_.push_back(std::move(j));
}

void BackgroundRows::row(double t, const Vector& y, double event_loss) {
    Job j;
    j.kind = Job::Kind::Row;
    j.t = t;
    j.event_loss = event_loss;
    if (y.hasContiguousData()) {
        const double* p = y.getContiguousScalarData();
        j.y.assign(p, p + y.size());
    } else {
        for (int i = 0; i < y.size(); ++i) j.y.push_back(y[i]);
    }
    pending_.push_back(std::move(j));
}

void BackgroundRows::flush(std::size_t at_least) {
    bool wake = false;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (failed_) std::rethrow_exception(failure_);
        if (pending_.empty() || pending_.size() < at_least) return;
        if (queue_.empty()) {
            queue_.swap(pending_);
        } else {
            for (Job& j : pending_) queue_.push_back(std::move(j));
            pending_.clear();
        }
        wake = !busy_;
    }
    if (wake) wake_.notify_one();
}

void BackgroundRows::finish() {
    flush(0);
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return failed_ || (queue_.empty() && !busy_); });
    if (failed_) std::rethrow_exception(failure_);
    lock.unlock();
    stop();
}

void BackgroundRows::run() {
    std::vector<Job> jobs;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            busy_ = false;
            idle_.notify_all();
            wake_.wait(lock, [this] { return done_ || !queue_.empty(); });
            if (queue_.empty()) return;  // done
            jobs.swap(queue_);
            busy_ = true;
        }
        std::exception_ptr failure;
        try {
            for (Job& j : jobs) apply(j);
        } catch (const RunError&) {
            failure = std::current_exception();
        } catch (const std::exception& e) {
            // As runLaunch says what else fails in Simbody (in line, the
            // time would be the step's end, not the row's).
            failure = std::make_exception_ptr(
                RunError(fmt::format("integrator: {} at t = {:.4f} s", e.what(), report_.getTime())));
        }
        if (failure) {
            std::lock_guard<std::mutex> lock(mutex_);
            failed_ = true;
            failure_ = failure;
            busy_ = false;
            idle_.notify_all();
            return;
        }
        jobs.clear();
    }
}

void BackgroundRows::apply(Job& j) {
    switch (j.kind) {
        case Job::Kind::Restart:
            report_ = *j.state;
            break;
        case Job::Kind::Sync:
            j.updates.apply(*model_, report_);
            break;
        case Job::Kind::Row: {
            report_.setTime(j.t);
            Vector& y = report_.updY();
            for (int i = 0; i < y.size(); ++i) y[i] = j.y[std::size_t(i)];
            event_loss_ = j.event_loss;
            recorder_->check(report_);
            recorder_->record(report_);
            break;
        }
    }
}

}  // namespace catapult

#include "study/cosim/worker_pool.h"

#include <algorithm>

namespace catapult::cosim {

WorkerPool::WorkerPool(int threads) : errors_(static_cast<std::size_t>(std::max(threads, 1))) {
    for (std::size_t t = 1; t < errors_.size(); ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    start_.notify_all();
    for (std::thread& w : workers_) w.join();
}

void WorkerPool::share(std::size_t t, std::size_t T) {
    try {
        for (std::size_t i = t; i < n_; i += T) (*job_)(i);
    } catch (...) {
        errors_[t] = std::current_exception();
    }
}

void WorkerPool::work(std::size_t t) {
    unsigned long seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            // Woken for a generation only when this thread has a share of it.
            start_.wait(lock, [&] { return stop_ || (generation_ != seen && t < woken_); });
            if (stop_) return;
            seen = generation_;
        }
        share(t, static_cast<std::size_t>(threads()));
        {
            std::lock_guard<std::mutex> lock(mutex_);
            ++finished_;
        }
        done_.notify_one();
    }
}

void WorkerPool::run(std::size_t n, const std::function<void(std::size_t)>& job) {
    const std::size_t T = static_cast<std::size_t>(threads());
    const std::size_t helpers = std::min(n, T) > 1 ? std::min(n, T) - 1 : 0;
    std::fill(errors_.begin(), errors_.end(), nullptr);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &job;
        n_ = n;
        woken_ = helpers + 1;  // threads 1 … helpers have a share
        finished_ = 0;
        ++generation_;
    }
    if (helpers > 0) start_.notify_all();
    share(0, T);
    {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [&] { return finished_ == helpers; });
        job_ = nullptr;
    }
    for (const std::exception_ptr& e : errors_)
        if (e) std::rethrow_exception(e);
}

}  // namespace catapult::cosim

#pragma once
/// The threads of the co-simulation, kept for the life of a launch instead
/// of started at every macro step (a coupling step is 0.1 ms: a default
/// launch exchanges 50 000 times).
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace catapult::cosim {

class WorkerPool {
public:
    /// `threads` in all (≥ 1), the calling thread counted: threads − 1 workers.
    explicit WorkerPool(int threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threads() const { return static_cast<int>(workers_.size()) + 1; }

    /// job(i) for every i in [0, n): thread t (the caller is 0) takes
    /// i = t, t + T, t + 2T, … of T threads, and stops at its first
    /// exception. Returns when every thread has finished; then rethrows the
    /// caller's exception if it had one, else the first worker's (in worker
    /// order). Workers with no share are not woken. Not reentrant.
    void run(std::size_t n, const std::function<void(std::size_t)>& job);

private:
    void work(std::size_t t);  // the loop of worker thread t (1-based)
    void share(std::size_t t, std::size_t T);  // thread t's share of the current job

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    const std::function<void(std::size_t)>* job_ = nullptr;
    std::size_t n_ = 0, woken_ = 0, finished_ = 0;
    unsigned long generation_ = 0;
    bool stop_ = false;
    std::vector<std::exception_ptr> errors_;  // per thread, the caller first
};

}  // namespace catapult::cosim

// src/core/util/parallel.h — independent jobs on every core (issue 25: "use both cores where the
// work splits"): the one home of the thread pool the core's loops share.
//
// Contract: parallel_for(n, job) calls job(i) exactly once for every i in [0, n), on up to
// `threads` threads (0: std::thread::hardware_concurrency(), at least 1; never more than n), the
// calling thread being one of them, and returns when every call has returned. Which thread runs
// which i, and in what order, is not defined: the jobs must not depend on each other (each writes
// only its own result slot). The first exception a job throws stops the jobs not yet started and
// is rethrown here once every thread has stopped. Cost: one thread start per extra thread, an
// atomic increment per job.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/util/progress.h"

namespace easytoy {

//! A progress callback for an operation whose work runs in parallel_for: only the thread that
//! made it calls `progress` (progress.h: "called on the thread that runs the operation"); on the
//! others it only answers whether that callback has said stop. Fractions seen on other threads
//! are not passed on (the calling thread runs jobs too, so it reports often enough).
class OwnerProgress {
public:
    explicit OwnerProgress(const Progress* progress) : progress_(progress) {}
    //! false once the callback has returned false (on any thread from then on)
    bool operator()(double f) const {
        if (!(progress_ && *progress_)) return true;
        if (std::this_thread::get_id() != owner_) return !cancelled_;
        if (!cancelled_ && !(*progress_)(std::clamp(f, 0.0, 1.0))) cancelled_ = true;
        return !cancelled_;
    }

private:
    const Progress* progress_;
    std::thread::id owner_ = std::this_thread::get_id();
    mutable std::atomic<bool> cancelled_{false};
};

template <class Job>
void parallel_for(std::size_t n, Job&& job, std::size_t threads = 0) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = std::min(threads, n);
    if (threads <= 1) {
        for (std::size_t i = 0; i < n; ++i) job(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex lock;
    std::exception_ptr error;
    auto work = [&] {
        for (std::size_t i; !stop && (i = next++) < n;) {
            try {
                job(i);
            } catch (...) {
                const std::lock_guard<std::mutex> guard(lock);
                if (!error) error = std::current_exception();
                stop = true;
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (std::size_t k = 1; k < threads; ++k) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace easytoy

// src/core/util/parallel.h — splitting a loop over the machine's cores (std::thread, no pool).
//
// The work is cut into contiguous ranges, a few per thread, each thread writing only its own
// elements; the calling thread takes ranges too, and returns once every range is done, without
// waiting for a helper that has not started (on a machine whose other core is busy, the loop then
// costs what one core costs, not that plus the wait for a core). Starting a thread costs some
// 20–60 µs, so a loop is split only where each range has at least `min_chunk` elements.
#pragma once
#include <cstddef>
#include <functional>
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/util/progress.h"

namespace easytoy {

//! Threads a parallel loop uses: the count given to set_parallel_threads, else the cores this
//! process may run on (its CPU affinity, so `taskset -c 0` gives 1) — or 1 while the 1-minute
//! load average is cores + ½ or more (this process counts ~1), when a helper thread would mostly
//! wait for a core. Always ≥ 1.
unsigned parallel_threads();
//! Sets that count (benchmarks compare one core with two); 0 goes back to the cores available.
void set_parallel_threads(unsigned threads);

//! Calls body(begin, end) on contiguous ranges covering [0, n), on at most parallel_threads()
//! threads and with no range shorter than min_chunk (so a small n runs on the calling thread
//! alone), and returns when all are done. If a range throws, the first exception is rethrown
//! after the others have finished. Ranges run concurrently: body must only write what its range
//! owns.
void parallel_ranges(std::size_t n, std::size_t min_chunk, const std::function<void(std::size_t, std::size_t)>& body);

// Jobs of their own (parallel_for): for loops whose items cost very different amounts (suggest_seams'
// candidates, flatten_patches' pieces, the preview's objects). parallel_for(n, job) calls job(i)
// exactly once for every i in [0, n), on up to `threads` threads (0: parallel_threads()), the
// calling thread being one of them, and returns when every call has returned. Which thread runs
// which i, and in what order, is not defined: the jobs must not depend on each other (each writes
// only its own result slot). The first exception a job throws stops the jobs not yet started and
// is rethrown once every thread has stopped. Cost: a thread start per extra thread, an atomic
// increment per job.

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
    if (threads == 0) threads = parallel_threads();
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

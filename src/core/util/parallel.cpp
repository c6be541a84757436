#include "core/util/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#include <stdlib.h>
#endif

namespace easytoy {

namespace {

std::atomic<unsigned> g_threads{0};

unsigned available_cores() {
#if defined(__linux__)
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(std::max(1, CPU_COUNT(&set)));
#endif
    return std::max(1u, std::thread::hardware_concurrency());
}

// Parts per thread: a helper that starts late (the core busy with another process) finds the
// calling thread has taken most of them, and the call waits only for the part it is on.
constexpr std::size_t kPartsPerThread = 4;

// What the calling thread and its helpers share. A helper may start after the call has returned
// (the work all done by then): it claims no part and touches nothing but this, which it co-owns.
struct Shared {
    const std::function<void(std::size_t, std::size_t)>* body = nullptr;
    std::size_t n = 0, parts = 0;
    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::condition_variable all_done;
    std::atomic<std::size_t> done{0};
    std::exception_ptr error;

    // Runs parts until none is left.
    void work() {
        for (;;) {
            const std::size_t k = next.fetch_add(1);
            if (k >= parts) return;
            std::exception_ptr e;
            try {
                (*body)(n * k / parts, n * (k + 1) / parts);
            } catch (...) {
                e = std::current_exception();
            }
            const std::lock_guard lock(mutex);
            if (e && !error) error = e;
            if (++done == parts) all_done.notify_all();
        }
    }
};

}  // namespace

// All the cores, or one when the load average says more than one other process keeps them busy
// (then a helper waits for a core and the loop takes longer than on one). Read at most every
// half second.
unsigned free_cores(unsigned cores) {
    if (cores <= 1) return cores;
    static std::atomic<long long> checked_ms{-1'000'000};
    static std::atomic<unsigned> last{cores};
    const long long now = std::chrono::duration_cast<std::chrono::milliseconds>(
                              std::chrono::steady_clock::now().time_since_epoch()).count();
    if (now - checked_ms.load(std::memory_order_relaxed) < 500) return last.load(std::memory_order_relaxed);
    checked_ms.store(now, std::memory_order_relaxed);
    double load = 0;
#if defined(__linux__)
    if (getloadavg(&load, 1) != 1) load = 0;
#endif
    // Measured on the 2-core VM (box drag, 100k vertices): two threads beat one at load 1.8-2.5
    // (2.4 against 3.7 ms), lost at 3.3-3.9 (7.7-8.1 against 5.7 ms); this process counts ~1.
    const unsigned free = load < static_cast<double>(cores) + 0.5 ? cores : 1;
    last.store(free, std::memory_order_relaxed);
    return free;
}

unsigned parallel_threads() {
    const unsigned set = g_threads.load(std::memory_order_relaxed);
    if (set > 0) return set;
    static const unsigned cores = available_cores();
    return free_cores(cores);
}

void set_parallel_threads(unsigned threads) { g_threads.store(threads, std::memory_order_relaxed); }

void parallel_ranges(std::size_t n, std::size_t min_chunk, const std::function<void(std::size_t, std::size_t)>& body) {
    if (n == 0) return;
    const std::size_t by_size = std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk));
    const std::size_t threads = std::min<std::size_t>(parallel_threads(), by_size);
    if (threads <= 1) {
        body(0, n);
        return;
    }
    auto shared = std::make_shared<Shared>();
    shared->body = &body;
    shared->n = n;
    shared->parts = std::min(by_size, threads * kPartsPerThread);
    for (std::size_t t = 1; t < threads; ++t) std::thread([shared] { shared->work(); }).detach();
    shared->work();
    // A helper busy on its last range finishes within about a range's time: spin that long
    // before sleeping (waking up again can cost a scheduler tick on a busy machine).
    const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(500);
    while (shared->done.load() != shared->parts && std::chrono::steady_clock::now() < spin_until) {
    }
    std::unique_lock lock(shared->mutex);
    shared->all_done.wait(lock, [&] { return shared->done.load() == shared->parts; });
    if (shared->error) std::rethrow_exception(shared->error);
}

}  // namespace easytoy

// The small helpers of core/util that the hot loops use: corner_angle (util/angle.h) against the C
// library's atan2, parallel_ranges (util/parallel.h) covering a range exactly once, and
// parallel_for running every job once, on the calling thread among others.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/util/angle.h"
#include "core/util/parallel.h"

using namespace easytoy;

namespace {
// Distance between two positive doubles in units in the last place of the larger.
double ulps(double a, double b) {
    const double m = std::max(a, b);
    return std::abs(a - b) / (std::nextafter(m, 1e300) - m);
}
}  // namespace

TEST(CornerAngle, KnownAngles) {
    EXPECT_DOUBLE_EQ(corner_angle(0, 1), 0.0);
    EXPECT_DOUBLE_EQ(corner_angle(1, 1), std::numbers::pi / 4);
    EXPECT_DOUBLE_EQ(corner_angle(1, 0), std::numbers::pi / 2);
    EXPECT_DOUBLE_EQ(corner_angle(1, -1), 3 * std::numbers::pi / 4);
    EXPECT_DOUBLE_EQ(corner_angle(0, -1), std::numbers::pi);
    EXPECT_DOUBLE_EQ(corner_angle(std::sqrt(3.0), 1), std::numbers::pi / 3);  // an equilateral corner
    EXPECT_EQ(corner_angle(0, 0), 0.0);
}

TEST(CornerAngle, WithinTwoUlpOfAtan2) {
    std::mt19937_64 rng(25);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> e(-30, 30);
    double worst = 0;
    for (int i = 0; i < 1'000'000; ++i) {
        // Ratios over many scales, and a slice near each reduction boundary (0.66, 1, 1/0.66).
        const double y = std::ldexp(std::abs(u(rng)) + 1e-300, e(rng));
        double x = std::ldexp(u(rng), e(rng));
        if (i % 4 == 1) x = (i % 8 == 1 ? 1 : -1) * y / (0.66 + 1e-6 * u(rng));
        if (i % 4 == 2) x = (i % 8 == 2 ? 1 : -1) * y * (1 + 1e-9 * u(rng));
        const double want = std::atan2(y, x), got = corner_angle(y, x);
        ASSERT_TRUE(std::isfinite(got)) << y << " " << x;
        if (want == 0) {
            EXPECT_EQ(got, 0.0);
            continue;
        }
        worst = std::max(worst, ulps(want, got));
    }
    EXPECT_LE(worst, 2.0);
}

TEST(ParallelRanges, CoversEachIndexOnceWhateverTheThreads) {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        set_parallel_threads(threads);
        EXPECT_EQ(parallel_threads(), threads);
        for (std::size_t n : {0u, 1u, 7u, 100u, 10'001u}) {
            std::vector<std::atomic<int>> hits(n);
            std::mutex mutex;
            std::set<std::thread::id> ids;
            std::size_t shortest = n;
            parallel_ranges(n, 10, [&](std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i) ++hits[i];
                const std::lock_guard lock(mutex);
                ids.insert(std::this_thread::get_id());
                shortest = std::min(shortest, end - begin);
            });
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << threads << " " << n << " " << i;
            // Never more threads than asked for, nor ranges shorter than min_chunk (10) unless
            // the whole loop is.
            EXPECT_LE(ids.size(), threads);
            if (n >= 10) {
                EXPECT_GE(shortest, 10u) << threads << " " << n;
            }
        }
    }
    set_parallel_threads(0);
    EXPECT_GE(parallel_threads(), 1u);
}

TEST(ParallelRanges, RethrowsWhatARangeThrewAfterAllFinish) {
    set_parallel_threads(2);
    std::atomic<std::size_t> covered{0};
    EXPECT_THROW(parallel_ranges(1000, 1,
                                 [&](std::size_t begin, std::size_t end) {
                                     covered += end - begin;
                                     if (begin > 0) throw std::runtime_error("not the first");
                                 }),
                 std::runtime_error);
    EXPECT_EQ(covered.load(), 1000u);
    set_parallel_threads(0);
}

TEST(ParallelFor, RunsEveryJobExactlyOnce) {
    for (std::size_t threads : {0u, 1u, 2u, 7u}) {
        std::vector<std::atomic<int>> runs(1000);
        parallel_for(runs.size(), [&](std::size_t i) { ++runs[i]; }, threads);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            ASSERT_EQ(runs[i], 1) << "job " << i << " with " << threads << " threads";
        }
    }
    parallel_for(0, [](std::size_t) { FAIL() << "no job to run"; });
}

TEST(ParallelFor, OneThreadRunsInOrderOnTheCaller) {
    std::vector<std::size_t> order;
    const auto caller = std::this_thread::get_id();
    parallel_for(5, [&](std::size_t i) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        order.push_back(i);
    }, 1);
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(ParallelFor, AJobsExceptionReachesTheCaller) {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallel_for(100, [&](std::size_t i) {
        ++ran;
        if (i == 3) throw std::runtime_error("job 3");
    }, 2), std::runtime_error);
    EXPECT_GE(ran, 4);
}

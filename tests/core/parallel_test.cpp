// tests/core/parallel_test.cpp — util/parallel.h: every job runs exactly once, on the calling
// thread among others, and a job's exception reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/util/parallel.h"

using namespace easytoy;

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

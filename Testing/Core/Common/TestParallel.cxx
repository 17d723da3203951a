// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Mesh.h"
#include "densecorr/Parallel.h"

#include <gtest/gtest.h>

#ifdef DENSECORR_TEST_OPENMP
#include <omp.h>
#endif

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace
{
TEST(Parallel, RunsEveryTaskOnceAndReportsEachEndOnTheCallingThread)
{
  constexpr int count = 37;
  std::vector<std::atomic<int>> runs(count);
  std::mutex mutex;
  std::set<std::thread::id> workers;
  std::vector<int> reported;
  const auto caller = std::this_thread::get_id();
  bool reportedElsewhere = false;
  densecorr::parallelFor(
    count,
    [&](int i)
    {
      ++runs[i];
      const std::lock_guard<std::mutex> lock(mutex);
      workers.insert(std::this_thread::get_id());
    },
    [&](int done)
    {
      reportedElsewhere |= std::this_thread::get_id() != caller;
      reported.push_back(done);
    },
    4);
  for (int i = 0; i < count; ++i)
  {
    EXPECT_EQ(runs[i], 1) << "task " << i;
  }
  ASSERT_EQ(reported.size(), static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    EXPECT_EQ(reported[i], i + 1);
  }
  EXPECT_FALSE(reportedElsewhere);
  EXPECT_LE(workers.size(), 4u);
  EXPECT_EQ(workers.count(caller), 0u) << "tasks run on the pool, not on the caller";
}

TEST(Parallel, TasksRunAtTheSameTime)
{
  // Two tasks that each wait for the other can only both end if they overlap.
  std::atomic<int> started{0};
  std::atomic<bool> bothStarted{false};
  densecorr::parallelFor(
    2,
    [&](int)
    {
      ++started;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (started < 2 && std::chrono::steady_clock::now() < deadline)
      {
        std::this_thread::yield();
      }
      bothStarted = started == 2;
    },
    {}, 2);
  EXPECT_TRUE(bothStarted);
}

TEST(Parallel, RethrowsTheLowestFailingTask)
{
  std::atomic<int> runs{0};
  try
  {
    densecorr::parallelFor(
      10,
      [&](int i)
      {
        ++runs;
        if (i == 3 || i == 7)
        {
          throw std::runtime_error("task " + std::to_string(i));
        }
      },
      {}, 3);
    ADD_FAILURE() << "no exception";
  }
  catch (const std::runtime_error& error)
  {
    EXPECT_STREQ(error.what(), "task 3");
  }
  EXPECT_LE(runs, 10);
}

/// Calls parallelCheckpoint() until it throws (or 10 s pass): a long task
/// that only a stop of its loop (or a cancel from its poll) ends.
void runUntilStopped()
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline)
  {
    densecorr::parallelCheckpoint();
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

TEST(Parallel, AfterATaskThrowsNoOtherStartsAndTheRunningOnesAreStopped)
{
  // Task 0 throws once task 1 runs, and task 1 runs until its loop stops,
  // so neither thread takes another task: none of 2 .. 99 may start.
  std::vector<std::atomic<int>> runs(100);
  std::atomic<bool> oneStopped{false};
  try
  {
    densecorr::parallelFor(
      100,
      [&](int i)
      {
        ++runs[i];
        if (i == 0)
        {
          const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
          while (runs[1] == 0 && std::chrono::steady_clock::now() < deadline)
          {
            std::this_thread::yield();
          }
          throw densecorr::Error("task 0 failed");
        }
        if (i == 1)
        {
          try
          {
            runUntilStopped();
          }
          catch (const densecorr::Cancelled&)
          {
            oneStopped = true;
            throw;
          }
        }
      },
      {}, 2);
    ADD_FAILURE() << "no exception";
  }
  catch (const densecorr::Error& error)
  {
    // Task 1's Cancelled only echoes task 0's error, which comes out unchanged.
    EXPECT_STREQ(error.what(), "task 0 failed");
  }
  catch (const std::exception& error)
  {
    ADD_FAILURE() << "another exception: " << error.what();
  }
  EXPECT_EQ(runs[0], 1);
  EXPECT_EQ(runs[1], 1);
  EXPECT_TRUE(oneStopped);
  for (int i = 2; i < 100; ++i)
  {
    EXPECT_EQ(runs[i], 0) << "task " << i << " started after task 0 threw";
  }
}

TEST(Parallel, ACancelFromFinishedStopsTheLoopAndComesOutAsCancelled)
{
  // Task 0 ends at once and `finished` cancels; every other task runs until
  // stopped, so at most the one that task 0's thread took next also starts.
  std::atomic<int> runs{0};
  bool cancelled = false;
  try
  {
    densecorr::parallelFor(
      50,
      [&](int i)
      {
        ++runs;
        if (i > 0)
        {
          runUntilStopped();
        }
      },
      [&](int) { throw densecorr::Cancelled(); }, 2);
  }
  catch (const densecorr::Cancelled&)
  {
    cancelled = true;
  }
  EXPECT_TRUE(cancelled);
  EXPECT_LE(runs, 3);
}

TEST(Parallel, PollRunsWhileTasksRunAndMayCancel)
{
  for (const int threads : {1, 2})
  {
    std::atomic<int> runs{0};
    int polls = 0;
    bool cancelled = false;
    try
    {
      densecorr::parallelFor(
        10,
        [&](int)
        {
          ++runs;
          runUntilStopped();
        },
        {}, threads,
        [&]
        {
          if (++polls == 2)
          {
            throw densecorr::Cancelled();
          }
        });
    }
    catch (const densecorr::Cancelled&)
    {
      cancelled = true;
    }
    EXPECT_TRUE(cancelled) << threads << " threads";
    EXPECT_EQ(polls, 2) << threads << " threads";
    EXPECT_EQ(runs, threads) << threads << " threads";
  }
}

TEST(Parallel, CheckpointOutsideALoopDoesNothing)
{
  EXPECT_NO_THROW(densecorr::parallelCheckpoint());
}

#ifdef DENSECORR_TEST_OPENMP
TEST(Parallel, TasksOpenSingleThreadedOpenMPRegions)
{
  // CHOLMOD asks for fixed teams (a num_threads clause); inside tasks that
  // run side by side they must still get one thread, and the caller keeps
  // its own teams.
  const auto teamSize = []
  {
    int size = 0;
#pragma omp parallel num_threads(4)
    {
#pragma omp atomic
      ++size;
    }
    return size;
  };
  std::vector<int> sizes(4, 0);
  densecorr::parallelFor(
    4, [&](int i) { sizes[i] = teamSize(); }, {}, 2);
  EXPECT_EQ(sizes, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_EQ(teamSize(), 4);
}
#endif

TEST(Parallel, OneThreadRunsInOrderOnTheCaller)
{
  std::vector<int> order;
  const auto caller = std::this_thread::get_id();
  bool elsewhere = false;
  densecorr::parallelFor(
    5,
    [&](int i)
    {
      order.push_back(i);
      elsewhere |= std::this_thread::get_id() != caller;
    },
    {}, 1);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_FALSE(elsewhere);
}
} // namespace

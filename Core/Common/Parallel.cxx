// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Parallel.h"

#include "densecorr/Mesh.h"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace densecorr
{

namespace
{
/// A function of a library loaded by now. OpenBLAS and OpenMP may have been
/// loaded privately (a Python module opens its libraries locally), where
/// only a handle to the library itself finds them.
void* findSymbol(const char* symbol)
{
  if (void* address = dlsym(RTLD_DEFAULT, symbol))
  {
    return address;
  }
  for (const char* library : {"libblas.so.3", "libopenblas.so.0", "libgomp.so.1"})
  {
    if (void* handle = dlopen(library, RTLD_NOW | RTLD_NOLOAD))
    {
      void* address = dlsym(handle, symbol);
      dlclose(handle);
      if (address)
      {
        return address;
      }
    }
  }
  return nullptr;
}

/// One library setting, found at run time so that any BLAS or OpenMP may be
/// installed: where the library (or the function) is missing this does
/// nothing. Set to `value` while this lives, then restored.
class ScopedSetting
{
public:
  ScopedSetting(const char* getter, const char* setter, int value)
    : set_(reinterpret_cast<void (*)(int)>(findSymbol(setter)))
  {
    const auto get = reinterpret_cast<int (*)()>(findSymbol(getter));
    if (get && set_)
    {
      saved_ = get();
      set_(value);
    }
    else
    {
      set_ = nullptr;
    }
  }
  ~ScopedSetting()
  {
    if (set_)
    {
      set_(saved_);
    }
  }
  ScopedSetting(const ScopedSetting&) = delete;
  ScopedSetting& operator=(const ScopedSetting&) = delete;

private:
  void (*set_)(int);
  int saved_ = 0;
};

/// OpenBLAS's thread count is global; this runs it single-threaded.
ScopedSetting singleThreadedBLAS()
{
  return {"openblas_get_num_threads", "openblas_set_num_threads", 1};
}

/// Makes every OpenMP region of the calling thread inactive (one thread).
/// CHOLMOD asks its OpenMP loops for a fixed team of threads, which only a
/// zero limit on active levels overrides; that limit is an ICV of each
/// thread. Those teams, started in each of our threads, oversubscribed the
/// cores (a third fewer futex calls on the 100k-vertex map without them).
ScopedSetting singleThreadedOpenMP()
{
  return {"omp_get_max_active_levels", "omp_set_max_active_levels", 0};
}

/// setThreadsPerProcess()'s count; 0: the hardware's.
std::atomic<int> threadsPerProcess{0};

int threadCount(int requested, int count)
{
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int fallback = threadsPerProcess.load() > 0 ? threadsPerProcess.load() : hardware;
  return std::max(1, std::min(requested > 0 ? requested : fallback, count));
}

using Clock = std::chrono::steady_clock;
const auto pollInterval =
  std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(pollSeconds));

/// One running parallelFor, as its tasks' threads see it.
struct Loop
{
  /// Set once a task, `finished` or `poll` threw: no task starts any more.
  std::atomic<bool> stopping{false};
  /// The loop whose task started this one, if any: its stop stops this too.
  const Loop* outer = nullptr;
  /// Only while the loop runs on the calling thread: its poll, and when that last ran.
  const std::function<void()>* poll = nullptr;
  Clock::time_point lastPoll = Clock::now();

  bool stopped() const
  {
    for (const Loop* loop = this; loop; loop = loop->outer)
    {
      if (loop->stopping.load(std::memory_order_relaxed))
      {
        return true;
      }
    }
    return false;
  }
};

/// The loop whose task the calling thread runs now.
thread_local Loop* currentLoop = nullptr;

/// Makes `loop` the current one of this thread while this lives.
class ScopedLoop
{
public:
  explicit ScopedLoop(Loop* loop)
    : saved_(currentLoop)
  {
    currentLoop = loop;
  }
  ~ScopedLoop() { currentLoop = saved_; }
  ScopedLoop(const ScopedLoop&) = delete;
  ScopedLoop& operator=(const ScopedLoop&) = delete;

private:
  Loop* saved_;
};

/// What parallelCheckpoint throws in a stopping loop: a Cancelled that is
/// only the echo of another exception, which is the one to rethrow.
class LoopStopping : public Cancelled
{
};
} // namespace

void parallelCheckpoint()
{
  Loop* loop = currentLoop;
  if (!loop)
  {
    return;
  }
  if (loop->stopped())
  {
    throw LoopStopping();
  }
  if (loop->poll && *loop->poll)
  {
    const auto now = Clock::now();
    if (now - loop->lastPoll >= pollInterval)
    {
      loop->lastPoll = now;
      (*loop->poll)();
    }
  }
}

namespace
{
/// The loop on one thread: exceptions go straight out, since nothing else
/// runs and so nothing is left to stop.
void runSerially(Loop& loop, int count, const std::function<void(int)>& task,
  const std::function<void(int)>& finished, const std::function<void()>& poll)
{
  loop.poll = &poll;
  const ScopedLoop scope(&loop);
  for (int i = 0; i < count; ++i)
  {
    if (loop.outer && loop.outer->stopped())
    {
      throw LoopStopping();
    }
    task(i);
    if (finished)
    {
      finished(i + 1);
    }
  }
}

struct Failure
{
  std::exception_ptr error;
  /// Thrown by parallelCheckpoint because the loop was stopping.
  bool echo = false;
};

/// What the worker threads of one loop share with the calling thread.
struct WorkQueue
{
  explicit WorkQueue(int count)
    : count(count)
    , failures(std::max(count, 0))
  {
  }
  const int count;
  std::vector<Failure> failures;
  std::atomic<int> next{0};
  std::mutex mutex;
  std::condition_variable ended;
  int done = 0;
  int exited = 0;
};

/// The body of one worker thread: takes tasks until none is left or the
/// loop stops, keeping each task's exception for the calling thread.
void runWorker(Loop& loop, WorkQueue& queue, const std::function<void(int)>& task)
{
  const ScopedSetting openMP = singleThreadedOpenMP();
  const ScopedLoop scope(&loop);
  while (!loop.stopped())
  {
    const int i = queue.next++;
    if (i >= queue.count)
    {
      break;
    }
    try
    {
      task(i);
    }
    catch (const LoopStopping&)
    {
      queue.failures[i] = {std::current_exception(), true};
      loop.stopping = true;
    }
    catch (...)
    {
      queue.failures[i] = {std::current_exception(), false};
      loop.stopping = true;
    }
    const std::lock_guard<std::mutex> lock(queue.mutex);
    ++queue.done;
    queue.ended.notify_one();
  }
  const std::lock_guard<std::mutex> lock(queue.mutex);
  ++queue.exited;
  queue.ended.notify_one();
}

/// Joined however its scope ends, even if `finished` or `poll` throws; the
/// running tasks are then told to stop first.
struct JoiningPool
{
  Loop& loop;
  std::vector<std::thread> threads;
  ~JoiningPool()
  {
    loop.stopping = true;
    for (auto& thread : threads)
    {
      thread.join();
    }
  }
};

/// The calling thread's part while the workers run: `finished` for each
/// ended task, in order, and `poll` at its interval, until all workers exit.
void superviseWorkers(const Loop& loop, WorkQueue& queue, int workers,
  const std::function<void(int)>& finished, const std::function<void()>& poll)
{
  auto lastPoll = Clock::now();
  for (int reported = 0;;)
  {
    int now = 0;
    bool allExited = false;
    {
      std::unique_lock<std::mutex> lock(queue.mutex);
      queue.ended.wait_until(lock, lastPoll + pollInterval,
        [&] { return queue.done > reported || queue.exited == workers; });
      now = queue.done;
      allExited = queue.exited == workers;
    }
    while (reported < now)
    {
      ++reported;
      if (finished && !loop.stopped())
      {
        finished(reported);
      }
    }
    if (allExited)
    {
      break;
    }
    if (poll && Clock::now() - lastPoll >= pollInterval)
    {
      poll();
      lastPoll = Clock::now();
    }
    else if (!poll)
    {
      lastPoll = Clock::now();
    }
  }
}

/// A task's own exception wins over the echoes that it caused in the others.
void rethrowFirstFailure(const std::vector<Failure>& failures)
{
  for (const bool echoes : {false, true})
  {
    for (const auto& failure : failures)
    {
      if (failure.error && failure.echo == echoes)
      {
        std::rethrow_exception(failure.error);
      }
    }
  }
}
} // namespace

void parallelFor(int count, const std::function<void(int)>& task,
  const std::function<void(int)>& finished, int threads, const std::function<void()>& poll)
{
  const int workers = threadCount(threads, count);
  Loop loop;
  loop.outer = currentLoop;
  if (workers == 1)
  {
    runSerially(loop, count, task, finished, poll);
    return;
  }

  WorkQueue queue(count);
  const ScopedSetting blas = singleThreadedBLAS();
  {
    JoiningPool pool{loop, {}};
    for (int w = 0; w < workers; ++w)
    {
      pool.threads.emplace_back([&loop, &queue, &task] { runWorker(loop, queue, task); });
    }
    superviseWorkers(loop, queue, workers, finished, poll);
  }
  rethrowFirstFailure(queue.failures);
}

void parallelForParts(int count,
  const std::function<void(int, const std::function<void(double)>&)>& task,
  const std::function<void(double)>& progress)
{
  std::vector<std::atomic<double>> fractions(std::max(count, 0));
  for (auto& fraction : fractions)
  {
    fraction = 0.0;
  }
  int ended = 0;
  const auto report = [&]
  {
    if (!progress)
    {
      return;
    }
    double sum = 0.0;
    for (const auto& fraction : fractions)
    {
      sum += fraction.load(std::memory_order_relaxed);
    }
    progress(count > 0 ? std::max(sum, static_cast<double>(ended)) / count : 1.0);
  };
  parallelFor(
    count,
    [&](int p)
    {
      task(p,
        [&fractions, p](double fraction)
        {
          fractions[p].store(fraction, std::memory_order_relaxed);
          parallelCheckpoint();
        });
    },
    [&](int done)
    {
      ended = done;
      report();
    },
    0, report);
}

void setThreadsPerProcess(int threads)
{
  threadsPerProcess = std::max(0, threads);
  const int count =
    threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const char* setter : {"openblas_set_num_threads", "omp_set_num_threads"})
  {
    if (const auto set = reinterpret_cast<void (*)(int)>(findSymbol(setter)))
    {
      set(count);
    }
  }
}

} // namespace densecorr

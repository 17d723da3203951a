// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Parallel.h"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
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

int threadCount(int requested, int count)
{
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(requested > 0 ? requested : hardware, count));
}
} // namespace

void parallelFor(int count, const std::function<void(int)>& task,
  const std::function<void(int)>& finished, int threads)
{
  std::vector<std::exception_ptr> errors(std::max(count, 0));
  const int workers = threadCount(threads, count);
  if (workers == 1)
  {
    for (int i = 0; i < count; ++i)
    {
      task(i);
      if (finished)
      {
        finished(i + 1);
      }
    }
    return;
  }

  const ScopedSetting blas = singleThreadedBLAS();
  std::atomic<int> next{0};
  std::mutex mutex;
  std::condition_variable ended;
  int done = 0;
  auto work = [&]
  {
    const ScopedSetting openMP = singleThreadedOpenMP();
    for (int i = next++; i < count; i = next++)
    {
      try
      {
        task(i);
      }
      catch (...)
      {
        errors[i] = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      ended.notify_one();
    }
  };
  {
    // Joined however this block ends, even if `finished` throws.
    struct Pool
    {
      std::vector<std::thread> threads;
      ~Pool()
      {
        for (auto& thread : threads)
        {
          thread.join();
        }
      }
    } pool;
    for (int w = 0; w < workers; ++w)
    {
      pool.threads.emplace_back(work);
    }
    for (int reported = 0; reported < count;)
    {
      int now = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ended.wait(lock, [&] { return done > reported; });
        now = done;
      }
      while (reported < now)
      {
        ++reported;
        if (finished)
        {
          finished(reported);
        }
      }
    }
  }
  for (const auto& error : errors)
  {
    if (error)
    {
      std::rethrow_exception(error);
    }
  }
}

} // namespace densecorr

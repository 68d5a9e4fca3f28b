// SPDX-License-Identifier: BSD-3-Clause
#ifndef csgProgress_h
#define csgProgress_h

#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace csg
{
/** The worker threads a NumberOfThreads option asks for (0: all hardware threads). */
inline int WorkerThreads(int requested)
{
  return requested > 0 ? requested : tbb::this_task_arena::max_concurrency();
}

/**
 * Runs `work` in an arena of `threads` while progress(fraction()) is reported from the
 * caller's thread only, so that VTK observers never run on workers: the caller wakes every
 * 20 ms, or at once when the work ends (a small job costs no more through an observer than
 * without one), after progress(0) before the work starts. When progress returns false,
 * `abort` is set for the work to see, and the result is false once the work has returned
 * (at once for progress(0)). Without progress the work runs on the caller.
 */
template <class Fraction, class Work>
bool RunWithProgress(int threads, const std::function<bool(double)>& progress,
  std::atomic<bool>& abort, Fraction&& fraction, Work&& work)
{
  tbb::task_arena arena(threads);
  auto run = [&] { arena.execute(work); };
  if (!progress)
  {
    run();
    return !abort;
  }
  if (!progress(0.0))
  {
    abort = true;
    return false;
  }
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread worker([&] {
    run();
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    finished.notify_one();
  });
  for (std::unique_lock<std::mutex> lock(mutex);
       !finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; });)
  {
    lock.unlock();
    if (!progress(fraction()))
    {
      abort = true;
    }
    lock.lock();
  }
  worker.join();
  if (abort)
  {
    return false;
  }
  progress(1.0);
  return true;
}
}

#endif

// A minimal parallel loop over an index range, on std::thread.
#pragma once

#include "Progress.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace toporoot
{

/// The number of threads the calling thread asked for (0: not asked). Per
/// thread, not global: two filters running at once in two threads (ParaView,
/// Python threads) each keep their own.
inline int& requestedWorkers()
{
  thread_local int requested = 0;
  return requested;
}

/// Limits the threads that core algorithms called from this thread use to
/// `n` (0, the default: the hardware's). Results do not depend on it
/// (tested bit for bit).
inline void setWorkerCount(int n)
{
  requestedWorkers() = n > 0 ? n : 0;
}

/// Number of threads core algorithms called from this thread use: as set,
/// else the hardware concurrency (at least 1).
inline int workerCount()
{
  if (requestedWorkers() > 0)
    return requestedWorkers();
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

/// Calls body(begin, end) on contiguous chunks of [0, count) in parallel.
/// `body` must only write state owned by its chunk. An exception thrown in
/// any chunk reaches the caller (the first one, once every chunk has ended);
/// the workers take the caller's worker count.
template <typename Body>
void parallelFor(int64_t count, Body&& body)
{
  const int workers = workerCount();
  const int threads = static_cast<int>(std::min<int64_t>(workers, std::max<int64_t>(count, 1)));
  if (threads <= 1)
  {
    body(int64_t(0), count);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads));
  std::vector<std::exception_ptr> failures(static_cast<size_t>(threads));
  const int64_t chunk = (count + threads - 1) / threads;
  for (int t = 0; t < threads; ++t)
  {
    const int64_t b = t * chunk, e = std::min(count, b + chunk);
    if (b >= e)
      continue;
    auto work = [&body, &failures, workers, t, b, e] {
      setWorkerCount(workers);
      try
      {
        body(b, e);
      }
      catch (...)
      {
        failures[static_cast<size_t>(t)] = std::current_exception();
      }
    };
    try
    {
      pool.emplace_back(work);
    }
    catch (const std::system_error&)
    {
      work(); // no thread to be had (a process limit): the chunk runs here
    }
  }
  for (auto& th : pool)
    th.join();
  for (const std::exception_ptr& f : failures)
    if (f)
      std::rethrow_exception(f);
}

/// Calls body(i, workerProgress) for every i in [0, count), items taken one
/// at a time by the workers (for items of very different sizes: give the
/// largest first). What an item reports on `workerProgress` (its own share,
/// 0 to 1) is gathered, and the calling thread reports the whole on
/// `progress` (never going back) and forwards an abort to the workers: a VTK
/// progress sink is only ever called from the thread that owns it. `body`
/// must only write state owned by its item; the first exception, in time,
/// reaches the caller once every worker has stopped.
template <typename Body>
void parallelForEach(int64_t count, const ProgressRange& progress, Body&& body)
{
  // One thread (asked for, or the only one to be had): the items in order,
  // on the caller, each on its share of `progress`.
  auto serially = [&] {
    for (int64_t i = 0; i < count; ++i)
    {
      body(i, progress.sub(static_cast<double>(i) / count, static_cast<double>(i + 1) / count));
      progress.update(static_cast<double>(i + 1) / count);
    }
  };
  const int workers = workerCount();
  const int threads = static_cast<int>(std::min<int64_t>(workers, count));
  if (threads <= 1)
  {
    serially();
    return;
  }
  // What a worker's item has done so far, and whether to stop (an abort, or
  // a failure elsewhere).
  class ItemSink : public ProgressSink
  {
  public:
    explicit ItemSink(const std::atomic<bool>& stop)
      : Stop(stop)
    {
    }
    std::atomic<double> share{ 0.0 };
    void update(double fraction) override { this->share.store(fraction, std::memory_order_relaxed); }
    bool abortRequested() override { return this->Stop.load(std::memory_order_relaxed); }

  private:
    const std::atomic<bool>& Stop;
  };
  std::atomic<bool> stop{ false };
  std::vector<std::unique_ptr<ItemSink>> sinks;
  for (int t = 0; t < threads; ++t)
    sinks.push_back(std::make_unique<ItemSink>(stop));
  std::atomic<int64_t> next{ 0 };
  std::atomic<int64_t> done{ 0 };
  std::mutex mutex;
  std::condition_variable finished;
  int running = threads;
  std::exception_ptr failure; // the first, in time: later ones are the workers stopped by it
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads));
  for (int t = 0; t < threads; ++t)
  {
    auto work = [&, t] {
      setWorkerCount(1); // the items are the parallelism
      ItemSink& sink = *sinks[static_cast<size_t>(t)];
      try
      {
        for (int64_t i = next++; i < count && !stop.load(); i = next++)
        {
          sink.share = 0.0;
          body(i, ProgressRange(&sink, 0.0, 1.0));
          sink.share = 0.0; // before the count: a report may undercount, never count twice
          ++done;
        }
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure)
          failure = std::current_exception();
        stop = true;
      }
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      finished.notify_one();
    };
    try
    {
      pool.emplace_back(work);
    }
    catch (const std::system_error&)
    {
      // No more threads to be had (a process limit): those started take
      // every item; with none, the caller does.
      std::lock_guard<std::mutex> lock(mutex);
      running -= threads - t;
      break;
    }
  }
  if (pool.empty())
  {
    serially(); // no worker ran: no item was taken
    return;
  }
  std::exception_ptr aborted;
  double reported = 0.0;
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (running > 0)
    {
      finished.wait_for(lock, std::chrono::milliseconds(20));
      if (aborted)
        continue;
      double whole = static_cast<double>(done.load());
      for (const auto& sink : sinks)
        whole += sink->share.load(std::memory_order_relaxed);
      reported = std::max(reported, std::min(1.0, whole / count));
      lock.unlock();
      try
      {
        progress.update(reported);
      }
      catch (...)
      {
        aborted = std::current_exception();
        stop = true;
      }
      lock.lock();
    }
  }
  for (auto& th : pool)
    th.join();
  if (aborted)
    std::rethrow_exception(aborted);
  if (failure)
    std::rethrow_exception(failure);
}

} // namespace toporoot

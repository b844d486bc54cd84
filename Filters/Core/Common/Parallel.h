// A minimal parallel loop over an index range, on std::thread.
#pragma once

#include <algorithm>
#include <cstdint>
#include <exception>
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
  std::vector<std::exception_ptr> failures(static_cast<size_t>(threads));
  const int64_t chunk = (count + threads - 1) / threads;
  for (int t = 0; t < threads; ++t)
  {
    const int64_t b = t * chunk, e = std::min(count, b + chunk);
    if (b < e)
      pool.emplace_back([&body, &failures, workers, t, b, e] {
        setWorkerCount(workers);
        try
        {
          body(b, e);
        }
        catch (...)
        {
          failures[static_cast<size_t>(t)] = std::current_exception();
        }
      });
  }
  for (auto& th : pool)
    th.join();
  for (const std::exception_ptr& f : failures)
    if (f)
      std::rethrow_exception(f);
}

} // namespace toporoot

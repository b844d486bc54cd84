// A minimal parallel loop over an index range, on std::thread.
#pragma once

#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

namespace toporoot
{

/// The number of threads asked for by setWorkerCount (0: not asked).
inline int& requestedWorkers()
{
  static int requested = 0;
  return requested;
}

/// Limits the threads core algorithms use to `n` (0, the default: the
/// hardware's). Results do not depend on it (tested bit for bit).
inline void setWorkerCount(int n)
{
  requestedWorkers() = n > 0 ? n : 0;
}

/// Number of threads core algorithms use: as set, else the hardware
/// concurrency (at least 1).
inline int workerCount()
{
  if (requestedWorkers() > 0)
    return requestedWorkers();
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

/// Calls body(begin, end) on contiguous chunks of [0, count) in parallel.
/// `body` must only write state owned by its chunk.
template <typename Body>
void parallelFor(int64_t count, Body&& body)
{
  const int threads = static_cast<int>(std::min<int64_t>(workerCount(), std::max<int64_t>(count, 1)));
  if (threads <= 1)
  {
    body(int64_t(0), count);
    return;
  }
  std::vector<std::thread> pool;
  const int64_t chunk = (count + threads - 1) / threads;
  for (int t = 0; t < threads; ++t)
  {
    const int64_t b = t * chunk, e = std::min(count, b + chunk);
    if (b < e)
      pool.emplace_back([&body, b, e] { body(b, e); });
  }
  for (auto& th : pool)
    th.join();
}

} // namespace toporoot

// The process's peak resident memory, for the per-step figures of an analysis.
#pragma once

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

namespace toporoot
{

/// Peak resident set size of this process so far, in MiB; -1 where the
/// system does not say.
inline double peakMemoryMB()
{
#if defined(__unix__) || defined(__APPLE__)
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0)
#if defined(__APPLE__)
    return usage.ru_maxrss / (1024.0 * 1024.0); // bytes
#else
    return usage.ru_maxrss / 1024.0; // kilobytes
#endif
#endif
  return -1;
}

} // namespace toporoot

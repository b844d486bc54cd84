#include "vtkTopoRootThreads.h"

#include "Parallel.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <thread>

int vtkTopoRootThreads::Apply()
{
  // Never more than the hardware's threads, as VTK's own backends clamp.
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  int count = 0; // the hardware's
  // TOPOROOT_THREADS: exactly that many, even beyond the cores (tests of
  // thread independence must run 2 workers on a 1-core machine too).
  if (const char* exact = std::getenv("TOPOROOT_THREADS"))
  {
    char* stop = nullptr;
    const long n = std::strtol(exact, &stop, 10);
    if (stop != exact && *stop == '\0' && n > 0 && n <= 1024)
    {
      toporoot::setWorkerCount(static_cast<int>(n));
      return toporoot::workerCount();
    }
  }
  const char* cap = std::getenv("VTK_SMP_MAX_THREADS");
  char* end = nullptr;
  const long asked = cap ? std::strtol(cap, &end, 10) : 0;
  if (cap && end != cap && *end == '\0' && asked > 0)
    count = static_cast<int>(std::min<long>(asked, hardware));
  else if (std::strcmp(vtkSMPTools::GetBackend(), "Sequential") != 0)
    count = std::min(vtkSMPTools::GetEstimatedNumberOfThreads(), static_cast<int>(hardware));
  toporoot::setWorkerCount(count);
  return toporoot::workerCount();
}

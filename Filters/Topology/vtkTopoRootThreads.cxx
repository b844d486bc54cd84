#include "vtkTopoRootThreads.h"

#include "Parallel.h"

#include "vtkSMPTools.h"

#include <cstdlib>
#include <cstring>

int vtkTopoRootThreads::Apply()
{
  int count = 0; // the hardware's
  const char* cap = std::getenv("VTK_SMP_MAX_THREADS");
  if (cap && std::atoi(cap) > 0)
    count = std::atoi(cap);
  else if (std::strcmp(vtkSMPTools::GetBackend(), "Sequential") != 0)
    count = vtkSMPTools::GetEstimatedNumberOfThreads();
  toporoot::setWorkerCount(count);
  return toporoot::workerCount();
}

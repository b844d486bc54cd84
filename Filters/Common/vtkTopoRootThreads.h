/**
 * @class   vtkTopoRootThreads
 * @brief   Applies VTK's thread settings to the core's parallel parts.
 *
 * The core's parallel loops (distance transform, phantom rasteriser, Betti
 * numbers' background labelling) run on std::thread, as many as
 * toporoot::setWorkerCount allows for the calling thread (a per-thread
 * setting: filters running at once in two threads keep their own). Filters
 * call Apply() before they compute,
 * so that the settings a VTK or ParaView user already knows hold here too:
 * - VTK_SMP_MAX_THREADS (read by vtkSMPTools and ParaView; a positive whole
 *   number, else ignored) caps the threads, at most the hardware's;
 * - with a threaded vtkSMPTools backend (TBB, STDThread, OpenMP) the core
 *   uses vtkSMPTools::GetEstimatedNumberOfThreads(), which follows
 *   vtkSMPTools::Initialize(n);
 * - with the Sequential backend (Debian's VTK) and no variable set, the
 *   hardware's threads: following a backend that never runs in parallel
 *   would make every filter single-threaded;
 * - TOPOROOT_THREADS (a whole number 1 to 1024) sets exactly that many,
 *   even beyond the cores, and takes precedence (for tests).
 * Results do not depend on the count (tested bit for bit).
 */
#ifndef vtkTopoRootThreads_h
#define vtkTopoRootThreads_h

#include "TopoRootFiltersCommonModule.h" // for export macro

class TOPOROOTFILTERSCOMMON_EXPORT vtkTopoRootThreads
{
public:
  /// Sets the core's worker count as above and returns it.
  static int Apply();
};

#endif

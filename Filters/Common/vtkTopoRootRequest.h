/**
 * @class   vtkTopoRootRequest
 * @brief   Runs a TopoRoot filter's RequestData: threads, exceptions, errors.
 *
 * Every TopoRoot filter's RequestData is the same three parts: validate the
 * input (each failure one vtkErrorMacro sentence and 0), call the core, build
 * the outputs. What is common to all of them lives here, once, the way TTK's
 * ttkAlgorithm owns it for TTK's filters (our filters keep their VTK
 * superclasses, vtkImageAlgorithm and the like, so this is a helper they call
 * rather than a base class):
 * - the thread settings are applied first (vtkTopoRootThreads);
 * - an exception never reaches VTK's executive (in ParaView it would end the
 *   session): a core exception becomes one error sentence naming the problem
 *   (out of memory names the step and its input's size), and 0;
 * - an abort (toporoot::Aborted, from vtkTopoRootProgress) is not an error:
 *   the output stays as far as it got, usually empty, as VTK filters leave it;
 * - on success the progress reaches 1.
 *
 *   int vtkMyFilter::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out)
 *   {
 *     return vtkTopoRootRequest::Run(this, [&] { ...; return 1; });
 *   }
 */
#ifndef vtkTopoRootRequest_h
#define vtkTopoRootRequest_h

#include "Progress.h"
#include "TopoRootFiltersCommonModule.h" // for export macro

#include <exception>

class vtkAlgorithm;
class vtkInformation;

class TOPOROOTFILTERSCOMMON_EXPORT vtkTopoRootRequest
{
public:
  /// Runs `body` (returning 1 for success, 0 after reporting an error) for
  /// `filter` as described above; returns what VTK's RequestData returns.
  template <class Body>
  static int Run(vtkAlgorithm* filter, Body&& body)
  {
    Begin();
    try
    {
      const int status = body();
      if (status)
        Finish(filter);
      return status;
    }
    catch (const toporoot::Aborted&)
    {
      return 1;
    }
    catch (const std::exception& e)
    {
      Fail(filter, e);
      return 0;
    }
  }

  /// Whether the data of an output port's information `info` is released
  /// once its consumers ran (the producer's ReleaseDataFlag, or
  /// vtkDataObject's global one): a consumer may then fill it in place, as
  /// vtkImageInPlaceFilter does, and its producer need keep no cache of it.
  static bool IsReleasedAfterUse(vtkInformation* info);

private:
  static void Begin();
  static void Finish(vtkAlgorithm* filter);
  static void Fail(vtkAlgorithm* filter, const std::exception& e);
};

#endif

/**
 * @class   vtkTopoRootProgress
 * @brief   Forwards progress of a core computation to a vtkAlgorithm.
 *
 * Core algorithms report through toporoot::ProgressSink; this sink calls
 * UpdateProgress on the algorithm (so ParaView's progress bar moves and
 * ProgressEvent observers fire) and asks CheckAbort whether to stop.
 */
#ifndef vtkTopoRootProgress_h
#define vtkTopoRootProgress_h

#include "Progress.h"
#include "TopoRootFiltersCommonModule.h" // for export macro

#include <exception>
#include <string>

class vtkAlgorithm;

class TOPOROOTFILTERSCOMMON_EXPORT vtkTopoRootProgress : public toporoot::ProgressSink
{
public:
  /// Progress of the computation is mapped onto [begin, end] of the algorithm's.
  explicit vtkTopoRootProgress(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);
  void update(double fraction) override;
  bool abortRequested() override;

  /// A core exception's message as the sentence a filter reports: capital
  /// first letter, final period ("the mask is empty" -> "The mask is empty.").
  /// Out of memory names the step (`step`'s class) and the size of its input.
  static std::string Sentence(const std::exception& e, vtkAlgorithm* step = nullptr);

  /// The text of a VTK error or warning message, without the header VTK puts
  /// before it ("ERROR: In file.cxx, line 12\nvtkClass (0x1234): ") and the
  /// trailing newlines.
  static std::string MessageText(const std::string& vtkMessage);

private:
  vtkAlgorithm* Algorithm;
  double Begin;
  double End;
};

#endif

/**
 * @class   vtkHollowStemFill
 * @brief   Fills the hollow interior of thick roots and stems (thesis 3.4.1).
 *
 * At the shape threshold S the stem of a scanned root crown is often only a
 * shell; at a lower threshold N its hollow inside is closed off. This filter
 * erodes {I >= N} towards {I >= S} keeping its topology, then raises the
 * voxels of the resulting cavities, and the voxels closing them off, to S. The
 * output image I' has the input's arrays; the processed array holds the new
 * values (rounded up to the array's type so that I' >= S holds there). When
 * the input is released after this filter (its producer's ReleaseDataFlag, or
 * vtkDataObject's global one), the processed array is filled in place, as
 * vtkImageInPlaceFilter does, instead of copied: a large scan is then held
 * once.
 *
 * N is chosen from the histogram (as for vtkTopologicalSimplification) unless
 * AutomaticNeighbourhoodThreshold is off. Field data: VoidsFilled,
 * VoxelsChanged, ShapeThreshold, NeighbourhoodThreshold, Connectivity.
 */
#ifndef vtkHollowStemFill_h
#define vtkHollowStemFill_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class TOPOROOTFILTERSROOT_EXPORT vtkHollowStemFill : public vtkImageAlgorithm
{
public:
  static vtkHollowStemFill* New();
  vtkTypeMacro(vtkHollowStemFill, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// S: the threshold that best captures the root shape. Default 0.5.
  vtkSetMacro(ShapeThreshold, double);
  vtkGetMacro(ShapeThreshold, double);
  ///@}

  ///@{
  /// N <= S, low enough to close off the hollows.
  vtkSetMacro(NeighbourhoodThreshold, double);
  vtkGetMacro(NeighbourhoodThreshold, double);
  vtkSetMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkGetMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkBooleanMacro(AutomaticNeighbourhoodThreshold, bool);
  ///@}

  ///@{
  /// 26 (default) or 6.
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  ///@}

protected:
  vtkHollowStemFill();
  ~vtkHollowStemFill() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double ShapeThreshold = 0.5;
  double NeighbourhoodThreshold = 0.0;
  bool AutomaticNeighbourhoodThreshold = true;
  int Connectivity = 26;

private:
  vtkHollowStemFill(const vtkHollowStemFill&) = delete;
  void operator=(const vtkHollowStemFill&) = delete;
};

#endif

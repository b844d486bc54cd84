/**
 * @class   vtkTopoRootImageInput
 * @brief   Checks a vtkImageData scalar array and views it as a core voxel grid.
 *
 * Every TopoRoot image filter starts the same way: the input must be a 3D
 * image with one single-component numeric array on its points (or cells),
 * free of NaN. This class performs those checks, reports the first problem
 * as one readable sentence, and converts the array into what core wants: a
 * binary mask for a threshold, or float intensities.
 */
#ifndef vtkTopoRootImageInput_h
#define vtkTopoRootImageInput_h

#include "Grid.h"
#include "ScalarField.h"
#include "TopoRootFiltersCommonModule.h" // for export macro

#include <cstdint>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;

class TOPOROOTFILTERSCOMMON_EXPORT vtkTopoRootImageInput
{
public:
  /// `association` is vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS.
  /// When `scalars` is null (no array selected, or the selected one is
  /// missing) the image's active point scalars are used, or its only point array.
  /// `connectivity` (a filter's Connectivity property) must be 6 or 26.
  vtkTopoRootImageInput(vtkImageData* image, vtkDataArray* scalars, int association,
    int connectivity = 26);

  /// False when the input cannot be processed; GetError() says why.
  bool IsValid() const { return this->Error.empty(); }
  const std::string& GetError() const { return this->Error; }

  toporoot::GridDims GetDims() const { return this->Dims; }
  toporoot::Connectivity GetConnectivity() const { return this->Connectivity; }
  /// Smallest and largest value of the array (valid inputs only).
  double GetMinimum() const { return this->Minimum; }
  double GetMaximum() const { return this->Maximum; }
  vtkDataArray* GetScalars() const { return this->Scalars; }

  /// 1 where the value is >= threshold, 0 elsewhere.
  std::vector<uint8_t> ThresholdMask(double threshold) const;
  /// 1 where the value is not 0 (negative values too), 0 elsewhere.
  std::vector<uint8_t> NonzeroMask() const;
  /// True when the values are 0 and at most one other, positive, value (a
  /// binary mask as a segmentation writes it).
  bool IsBinary() const;
  /// The values in their own type, without a copy, for the common array
  /// types (8-, 16- and 32-bit integers, float, double, contiguous); other
  /// arrays (64-bit integers, bit or implicit arrays) are converted into
  /// `storage`, which must outlive the view.
  toporoot::ScalarField Field(std::vector<float>& storage) const;
  /// The values as float (exact for integer types up to 24 bits). A full
  /// copy at 4 bytes per voxel: the masks and Field() above need none.
  std::vector<float> Intensities() const;

  /// Error sentence for a threshold that leaves the shape empty or full, or "".
  std::string CheckThreshold(const char* name, double threshold) const;

private:
  void ScanValues();

  vtkDataArray* Scalars = nullptr;
  toporoot::GridDims Dims;
  toporoot::Connectivity Connectivity = toporoot::Connectivity::TwentySix;
  double Minimum = 0.0;
  double Maximum = 0.0;
  std::string Error;
};

#endif

/**
 * @class   vtkBettiNumbers
 * @brief   Betti numbers (components, handles, cavities) of a 3D voxel shape.
 *
 * The shape is the set of voxels whose input scalar is >= Threshold (the
 * default 0.5 takes a 0/1 mask as it is). Its topology is that of the cubical
 * complex of the voxels, with the image border treated as background:
 * - Connectivity 26: the shape is the union of closed voxel cubes
 *   (26-connected shape, 6-connected background);
 * - Connectivity 6: 6-connected shape, 26-connected background.
 *
 * The output is a one-row vtkTable with columns Beta0, Beta1, Beta2 and
 * EulerCharacteristic (plus ShapeVoxels). The same numbers are stored in the
 * table's field data (BettiNumbers as a 3-tuple, EulerCharacteristic) with
 * Threshold, Connectivity and TopoRootVersion.
 *
 * beta0 and beta2 come from connected components of shape and background,
 * chi from cell counts (thesis Eq. 2.2), and beta1 = beta0 + beta2 - chi.
 */
#ifndef vtkBettiNumbers_h
#define vtkBettiNumbers_h

#include "TopoRootFiltersTopologyModule.h" // for export macro
#include "vtkTableAlgorithm.h"

class TOPOROOTFILTERSTOPOLOGY_EXPORT vtkBettiNumbers : public vtkTableAlgorithm
{
public:
  static vtkBettiNumbers* New();
  vtkTypeMacro(vtkBettiNumbers, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Voxels with scalar >= Threshold form the shape. Default 0.5.
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// 26 (default) or 6: connectivity of the shape; the background takes the other.
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  ///@}

protected:
  vtkBettiNumbers();
  ~vtkBettiNumbers() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double Threshold = 0.5;
  int Connectivity = 26;

private:
  vtkBettiNumbers(const vtkBettiNumbers&) = delete;
  void operator=(const vtkBettiNumbers&) = delete;
};

#endif

/**
 * @class   vtkRootSkeleton
 * @brief   Curve skeleton with thickness of a binary root segmentation.
 *
 * The input is a 3D image whose selected array is a binary mask (0 and one
 * other value; typically Label from vtkTopologicalSimplification). The mask is
 * thinned, in order of increasing distance to the background and deleting
 * only simple points that are not curve ends, to one-voxel-thin curves with
 * exactly its topology (for shapes without cavities). The curves become a
 * graph: ends, junctions (adjacent junction voxels collapsed into one point)
 * and branches. End branches that reach less than PruneRatio x R beyond the
 * ball of radius R at their junction (or less than MinimumLength, or less than
 * NoiseVoxels voxels) are pruned,
 * which never changes the topology; branch points are then smoothed
 * SmoothingIterations times with ends and junctions fixed.
 *
 * Output: vtkPolyData with one polyline per branch (junction points shared),
 * a vertex for each isolated point; point data Radius (float, world units:
 * distance to the nearest background voxel centre) and PointType (0 branch,
 * 1 end, 2 junction); cell data BranchId (-1 for vertices) and Length. Field
 * data: Junctions, Ends, Branches, Components, Cycles, TotalLength,
 * PrunedBranches, SkeletonVoxels and the parameters.
 */
#ifndef vtkRootSkeleton_h
#define vtkRootSkeleton_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TOPOROOTFILTERSROOT_EXPORT vtkRootSkeleton : public vtkPolyDataAlgorithm
{
public:
  static vtkRootSkeleton* New();
  vtkTypeMacro(vtkRootSkeleton, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// End branches protruding less than PruneRatio x junction radius beyond the
  /// junction's ball are pruned. Default 0.75.
  vtkSetClampMacro(PruneRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(PruneRatio, double);
  ///@}

  ///@{
  /// End branches protruding less than this (world units) are pruned too. Default 0.
  vtkSetClampMacro(MinimumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumLength, double);
  ///@}

  ///@{
  /// End branches protruding less than this many voxels are segmentation
  /// noise and pruned. Default 3.
  vtkSetClampMacro(NoiseVoxels, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NoiseVoxels, double);
  /// End branches protruding less than this many times their own mean
  /// radius are bumps of the surface and pruned. Default 5.
  vtkSetClampMacro(MinimumAspectRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumAspectRatio, double);
  /// The smallest detail the scan resolves (world units); 0, the default,
  /// means the voxel size. For a scan resampled finer than it was taken, or
  /// voxels smaller than the scanner resolves: NoiseVoxels then counts in
  /// units of it, and the aspect rule takes radii of at least it.
  vtkSetClampMacro(Resolution, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Resolution, double);
  ///@}

  ///@{
  /// Passes of smoothing of branch points. Default 2.
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /// 26 (default) or 6: connectivity of the shape and of the skeleton.
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  ///@}

protected:
  vtkRootSkeleton();
  ~vtkRootSkeleton() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double PruneRatio = 0.75;
  double MinimumLength = 0.0;
  double NoiseVoxels = 3.0;
  double MinimumAspectRatio = 5.0;
  double Resolution = 0.0;
  int SmoothingIterations = 2;
  int Connectivity = 26;

private:
  vtkRootSkeleton(const vtkRootSkeleton&) = delete;
  void operator=(const vtkRootSkeleton&) = delete;
};

#endif

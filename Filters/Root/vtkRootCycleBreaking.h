/**
 * @class   vtkRootCycleBreaking
 * @brief   Turns a root skeleton into a tree by a minimum spanning tree (thesis 3.4.2).
 *
 * The input is a skeleton (polylines with a point array Radius: the output of
 * vtkRootSkeleton, or another tool's skeleton as single edges). The longest
 * component is kept; its stem path is found (unless Taproot); the graph of
 * junctions and branches, with one arc per branch end at a junction, gets the
 * weights w = w_angle + Lambda w_dis of the thesis (Eq. 3.2, 3.3: w_angle =
 * min over the other branches b' at the junction of 1 + b.b', both tangents
 * pointing into the junction, 0 for a straight continuation, 2 for a branch
 * doubling back; w_dis = distance of the junction to the stem path over the
 * largest such distance, 0..1). The arcs outside the minimum spanning tree are
 * detached: the branch end gets its own copy of the junction point, so no
 * branch is broken in the middle. Arcs along the stem path are never detached.
 *
 * Output: the tree as polydata. Points: the input's (same ids, point data
 * copied), then one copy per detached end (point data Detached = 1). One
 * polyline per branch; cell data BranchId and Length. Field data:
 * ComponentsBefore (of the input's point graph), ComponentsDropped,
 * LengthKept, LengthDropped, CyclesBefore, KeptJunctions and KeptBranches (of
 * the kept component's junction-branch graph), Arcs, ArcsDetached,
 * StemPathPoints, the parameters and the version. (Names of their own, not
 * the skeleton's Components, Junctions and Branches, which the output also
 * carries in its field data from upstream.)
 * The result is checked to be a tree (one component, no cycle).
 */
#ifndef vtkRootCycleBreaking_h
#define vtkRootCycleBreaking_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TOPOROOTFILTERSROOT_EXPORT vtkRootCycleBreaking : public vtkPolyDataAlgorithm
{
public:
  static vtkRootCycleBreaking* New();
  vtkTypeMacro(vtkRootCycleBreaking, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Weight of the distance-to-stem term. Default 1: detaching at the
  /// junction farthest from the stem weighs like a right-angle kink.
  vtkSetClampMacro(Lambda, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Lambda, double);
  ///@}

  ///@{
  /// Stem thickness thresholds, fractions of the thickest point's radius: a
  /// stem runs through points at least StemLowerFraction thick and reaches
  /// StemUpperFraction somewhere. Defaults 0.2 and 0.9.
  vtkSetClampMacro(StemLowerFraction, double, 0.0, 1.0);
  vtkGetMacro(StemLowerFraction, double);
  vtkSetClampMacro(StemUpperFraction, double, 0.0, 1.0);
  vtkGetMacro(StemUpperFraction, double);
  /// The stem region (within this many local radii of the stem path,
  /// default 1.6), where arcs are kept first and crossings are not sought.
  vtkSetClampMacro(StemRegionFactor, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(StemRegionFactor, double);
  /// A stem in every thick part (several tillers). Default off.
  vtkSetMacro(MultipleTillers, bool);
  vtkGetMacro(MultipleTillers, bool);
  vtkBooleanMacro(MultipleTillers, bool);
  ///@}

  ///@{
  /// Taproot systems: no stem, no distance term. Default off.
  vtkSetMacro(Taproot, bool);
  vtkGetMacro(Taproot, bool);
  vtkBooleanMacro(Taproot, bool);
  ///@}

  ///@{
  /// A detached branch hanging from a junction by its other end is removed
  /// when shorter than this many times its mean radius (a piece of a small
  /// loop, not a root). Default 5, as the skeleton's bumps; 0 keeps them.
  vtkSetClampMacro(MinimumAspectRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumAspectRatio, double);
  /// Radii below this count as this in that rule: the smallest detail the
  /// scan resolves (world units); 0, the default, takes them as measured.
  vtkSetClampMacro(Resolution, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Resolution, double);
  ///@}

  ///@{
  /// Where the stem ends: Profile (0, the default: where its radius profile
  /// drops, the path having run on into thinner roots) or Threshold (1: the
  /// whole longest path through points at least StemLowerFraction of the
  /// thickest, the thesis' [14] as the original tool does).
  enum StemEnds
  {
    Profile = 0,
    Threshold = 1,
  };
  vtkSetClampMacro(StemEnd, int, Profile, Threshold);
  vtkGetMacro(StemEnd, int);
  ///@}

protected:
  vtkRootCycleBreaking() = default;
  ~vtkRootCycleBreaking() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double Lambda = 1.0;
  double StemLowerFraction = 0.2;
  double StemUpperFraction = 0.9;
  int StemEnd = Profile;
  double StemRegionFactor = 1.6;
  bool MultipleTillers = false;
  bool Taproot = false;
  double MinimumAspectRatio = 5.0;
  double Resolution = 0.0;

private:
  vtkRootCycleBreaking(const vtkRootCycleBreaking&) = delete;
  void operator=(const vtkRootCycleBreaking&) = delete;
};

#endif

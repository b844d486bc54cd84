/**
 * @class   vtkRootHierarchy
 * @brief   Stem, nodal roots and laterals of each order on a cycle-free root skeleton (thesis 3.4.3).
 *
 * The input is a tree (vtkRootCycleBreaking's output). The stem path is the
 * longest geodesic through the thick part of the skeleton (points at least
 * StemLowerFraction x the largest radius thick, in the part that reaches
 * StemUpperFraction); the stem region is every point within StemRegionFactor
 * x the local radius of the stem path and connected to it through such
 * points. Both are level 0. At each junction one child continues the
 * parent's root (Continuation: by default the child that best continues its
 * direction and thickness; or the thesis' rule, the child of greatest depth,
 * ties by the longest), and from the stem outwards levels are assigned:
 * branches on the stem region 1 (nodal roots), the continuing child the
 * parent's level, the others one more. A root is a chain of associated branches, from its base on its parent
 * to its tip. Taproot: no stem; the longest path from the top (the end point
 * nearest the thickest point) is the primary root, level 1. MultipleTillers:
 * a stem in every thick part.
 *
 * Output: the input's points (same ids, point data copied) with point data
 * Level (0 stem, 1 nodal, 2 first-order lateral, ...; -1 on no root),
 * RootId and LevelColour (RGB: the thesis' colours, stem dark blue, nodal
 * light blue, then green, orange, red, dark red from level 5); one polyline per root, stems first (cell data Level, RootId,
 * ParentRootId, LevelColour, StemRegion = 0), then the parts of the stem region off the
 * stem path (StemRegion = 1, Level 0, RootId of their stem). Field data:
 * GrowthDirection (unit, from the stem's free end towards the root mass unless
 * given), GrowthFromSkeleton, Stems, Levels, RootsPerLevel, the parameters.
 */
#ifndef vtkRootHierarchy_h
#define vtkRootHierarchy_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TOPOROOTFILTERSROOT_EXPORT vtkRootHierarchy : public vtkPolyDataAlgorithm
{
public:
  static vtkRootHierarchy* New();
  vtkTypeMacro(vtkRootHierarchy, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Stem thickness thresholds, fractions of the thickest point's radius. Defaults 0.2 and 0.9.
  vtkSetClampMacro(StemLowerFraction, double, 0.0, 1.0);
  vtkGetMacro(StemLowerFraction, double);
  vtkSetClampMacro(StemUpperFraction, double, 0.0, 1.0);
  vtkGetMacro(StemUpperFraction, double);
  ///@}

  ///@{
  /// Stem region: within this many local radii of the stem path. Default 1.6 (thesis).
  vtkSetClampMacro(StemRegionFactor, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(StemRegionFactor, double);
  ///@}

  ///@{
  /// A stem in every thick part (several tillers, e.g. sorghum). Default off.
  vtkSetMacro(MultipleTillers, bool);
  vtkGetMacro(MultipleTillers, bool);
  vtkBooleanMacro(MultipleTillers, bool);
  ///@}

  ///@{
  /// Taproot systems: the primary root instead of a stem. Default off.
  vtkSetMacro(Taproot, bool);
  vtkGetMacro(Taproot, bool);
  vtkBooleanMacro(Taproot, bool);
  ///@}

  ///@{
  /// Which child continues a root at a junction: Geometry (0, the default:
  /// least turning plus radius change) or Reach (1: the thesis' Fig. 3.6,
  /// the child of greatest depth, ties by the farthest reach).
  enum ContinuationRules
  {
    Geometry = 0,
    Reach = 1,
  };
  vtkSetClampMacro(Continuation, int, Geometry, Reach);
  vtkGetMacro(Continuation, int);
  ///@}

  ///@{
  /// Direction of growth (any length); (0, 0, 0), the default, takes it from
  /// the stem path, from its free end towards the root mass.
  vtkSetVector3Macro(GrowthDirection, double);
  vtkGetVector3Macro(GrowthDirection, double);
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
  vtkRootHierarchy() = default;
  ~vtkRootHierarchy() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double StemLowerFraction = 0.2;
  double StemUpperFraction = 0.9;
  int StemEnd = Profile;
  double StemRegionFactor = 1.6;
  bool MultipleTillers = false;
  int Continuation = Geometry;
  bool Taproot = false;
  double GrowthDirection[3] = { 0, 0, 0 };

private:
  vtkRootHierarchy(const vtkRootHierarchy&) = delete;
  void operator=(const vtkRootHierarchy&) = delete;
};

#endif

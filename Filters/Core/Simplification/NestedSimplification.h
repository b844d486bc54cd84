// Topological simplification of a nested sequence of shapes T1 ⊆ ... ⊆ Tn
// (thesis ch. 4): every shape as simple as possible with the least geometric
// change, the results still nested.
//
// Nesting-aware candidates (4.4.3): the per-shape kernels grow forward, K_i
// from K_{i-1} inside T_i (K_0 = the kernel K), and the per-shape
// neighbourhoods shrink backward, N_i from N_{i+1} towards T_i (N_{n+1} = the
// neighbourhood N), each keeping its topology; T_i minus K_i gives shape i's
// cuts and N_i minus T_i its fills, as nodes of the single-shape graph (with
// bridge refinement). The labelling is then searched conflict-free
// (NestedSearch.h) with the single-shape solver as the black box.
//
// Growth and shrinking order, and costs: for level sets of an image, voxels of
// higher intensity join the kernel first and those of lower intensity leave
// the neighbourhood first (4.6.1); for masks, by signed distance to T_i
// (inside positive: deepest first into the kernel, farthest first out of the
// neighbourhood; 4.6.2). The cost of a voxel is set by `cost`: unit
// (4.6.2's default), |grad I| (4.6.1's) or |I - level| (the single-shape
// default), where I is the signed distance for masks.
#pragma once

#include "BettiNumbers.h"
#include "ConstrainedLabelling.h"
#include "GeometricCost.h"
#include "Grid.h"
#include "ScalarField.h"
#include "NestedSearch.h"
#include "Progress.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace toporoot
{

constexpr int kMaxNestedShapes = 65535;

/// A nested sequence on one grid, as a nesting index (DESIGN.md: per voxel
/// the first shape that holds it, 1..n, 0 for none), and for level sets the
/// image and the level of each shape.
struct NestedShapes
{
  GridDims dims;
  double spacing[3] = { 1, 1, 1 };
  std::vector<uint16_t> nestingIndex;
  int shapeCount = 0;
  ScalarField intensity; // level sets only
  std::vector<double> levels;       // level sets only: shape i = {I >= levels[i - 1]}, decreasing

  bool isLevelSets() const { return !this->intensity.empty(); }
  /// Shape i (1-based) as a mask.
  std::vector<uint8_t> shape(int i) const;
};

/// Level sets: `levels` in any order, sorted so that shape 1 is the highest
/// level (the innermost). Throws std::invalid_argument on no or repeated
/// levels, NaN values or levels, more than kMaxNestedShapes levels, and when
/// shape 1 (the highest level) is empty.
NestedShapes nestedShapesFromLevels(
  ScalarField intensity, const GridDims& dims, const double spacing[3], std::vector<double> levels);

/// Binary masks (nonzero = in) that must be nested, innermost first; throws
/// std::invalid_argument naming the first voxel and pair that is not, or when
/// the first mask is empty.
NestedShapes nestedShapesFromMasks(
  const std::vector<const uint8_t*>& masks, const GridDims& dims, const double spacing[3]);

/// A nesting-index image; `shapeCount` 0 takes the largest index. Throws
/// std::invalid_argument when shape 1 is empty or an index exceeds shapeCount.
NestedShapes nestedShapesFromIndex(
  std::vector<uint16_t> index, const GridDims& dims, const double spacing[3], int shapeCount = 0);

struct NestedSimplificationParameters
{
  Connectivity connectivity = Connectivity::TwentySix;
  GeometricCostType cost = GeometricCostType::Unit;
  int bridgeRounds = 2;     // of each shape's unconstrained solve
  LabellingOptions solver;  // the single-shape solver (its time limit is per solve)
  NestedSearchOptions search;
};

/// Unit for masks (4.6.2), gradient magnitude for level sets (4.6.1).
GeometricCostType defaultNestedCost(const NestedShapes& shapes);

struct NestedShapeReport
{
  double level = 0; // level sets only
  BettiNumbers before, after; // after: recomputed from the output voxels
  BettiNumbers independent;   // of the labelling that ignores nesting, L(∅, ∅)
  double geometricCost = 0;   // of the voxels changed in this shape
  int64_t voxelsCut = 0, voxelsFilled = 0;
  int64_t kernelVoxels = 0, cutNodes = 0, fillNodes = 0, bridgeNodes = 0;
  int64_t cutsRemoved = 0, fillsAdded = 0;
};

/// One shape's nesting-aware candidates.
struct NestedShapeCandidates
{
  std::vector<uint8_t> kernel;                              // K_i
  std::vector<std::pair<int64_t, int32_t>> candidateVoxels; // (voxel, candidate), by voxel
  std::unique_ptr<ConstrainedLabelling> labelling;          // L_i(F0, F1) on its graph
  NestedShapeReport report;                                 // before, node counts
};

struct NestedCandidates
{
  std::vector<NestedShapeCandidates> shapes;
  NestedLabellingProblem problem; // points into `shapes`
  int64_t candidates = 0, overlaps = 0;
};

/// The candidates and the labelling problem of simplifyNestedShapes (below),
/// before the search; each shape's unconstrained labelling comes from the
/// single-shape solve with parameters.bridgeRounds bridge rounds.
NestedCandidates computeNestedCandidates(const NestedShapes& shapes,
  const NestedSimplificationParameters& parameters, const uint8_t* kernelMask,
  const uint8_t* neighbourhoodMask, const ProgressRange& progress);

struct NestedSimplificationResult
{
  std::vector<uint16_t> nestingIndex; // of the simplified sequence
  std::vector<NestedShapeReport> shapes;
  NestedSearchResult search;          // labels per shape and candidate
  int64_t candidates = 0, overlaps = 0;
  /// Voxels of some T_i outside T_{i+1} in the labelling that ignores
  /// nesting (summed over i): what independent per-shape labelling breaks.
  int64_t independentViolationVoxels = 0;
  double geometricCost = 0;
  struct
  {
    double candidates = 0, search = 0, output = 0;
  } seconds;
};

/// `kernelMask` (inside shape 1) and `neighbourhoodMask` (holding shape n)
/// may be null: the kernel is then one voxel of shape 1 (the brightest for
/// level sets, the deepest for masks) and the neighbourhood the whole grid.
/// Throws std::invalid_argument on bad input, Aborted on request, and
/// std::logic_error when a check of the result fails (nesting, or a shape's
/// topology against what its graph predicted): a bug.
NestedSimplificationResult simplifyNestedShapes(const NestedShapes& shapes,
  const NestedSimplificationParameters& parameters, const uint8_t* kernelMask,
  const uint8_t* neighbourhoodMask, ProgressSink* progress);

} // namespace toporoot

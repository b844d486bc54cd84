// Topological simplification of a thresholded image by global optimisation
// over candidate cuts and fills (thesis ch. 2, 3.4.1).
#pragma once

#include "BettiNumbers.h"
#include "GeometricCost.h"
#include "Grid.h"
#include "ScalarField.h"
#include "LabellingSolver.h"
#include "Progress.h"
#include "SimplificationCandidates.h"
#include "TopologyGraph.h"
#include "VoxelArray.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

enum class CandidateMethod
{
  Thresholds,   // kernel seed {I >= K}, neighbourhood {I >= N}
  Masks,        // kernel seed and neighbourhood given as masks
  Morphological // cuts = shape - opening, fills = closing - shape
};

/// Codes of the candidate map (second output of the VTK filter).
enum class CandidateCode : uint8_t
{
  Background = 0,
  Kernel = 1,
  CutKept = 2,
  CutRemoved = 3,
  FillAdded = 4,
  FillRejected = 5
};

/// In the simplified shape.
inline bool isShape(CandidateCode c)
{
  return c == CandidateCode::Kernel || c == CandidateCode::CutKept || c == CandidateCode::FillAdded;
}
/// +1 filled, -1 cut, 0 unchanged.
inline int8_t editOf(CandidateCode c)
{
  return c == CandidateCode::FillAdded ? 1 : c == CandidateCode::CutRemoved ? -1 : 0;
}

struct SimplificationParameters
{
  CandidateMethod method = CandidateMethod::Thresholds;
  double shapeThreshold = 0.5;         // S
  double neighbourhoodThreshold = 0.5; // N (Thresholds method)
  double kernelThreshold = 0.5;        // K (Thresholds method)
  double morphologicalRadius = 1.0;    // world units (Morphological method)
  Connectivity connectivity = Connectivity::TwentySix;
  GeometricCostType cost = GeometricCostType::IntensityDistance;
  LabellingOptions solver;
  /// Rounds of bridge refinement: after a solve, a rejected fill that touches
  /// two components of the result gives up its cheapest path between them as
  /// a node of its own (a Bridge), and the problem is solved again. Whole
  /// fills often touch a component twice, so adding them would join two
  /// components but open a handle; the bridge joins them alone. 0 disables.
  int bridgeRounds = 2;
  /// Produce SimplificationResult::candidateMap (a full-grid byte array more
  /// at the end of the simplification).
  bool candidateMap = true;
  /// Produce SimplificationResult::edit. A caller that holds the unmodified
  /// shape can make it later, when less else is held (vtkRootAnalysis does).
  bool edit = true;
};

struct SimplificationTimings
{
  double candidates = 0, graph = 0, solve = 0, betti = 0;
};

struct SimplificationResult
{
  // Per voxel (buffers the VTK filter adopts without a copy):
  VoxelArray<uint8_t> label;        // 1 = shape
  VoxelArray<int8_t> edit;          // +1 filled, -1 cut, 0 unchanged (empty unless asked for)
  VoxelArray<uint8_t> candidateMap; // CandidateCode (empty unless asked for)
  SparseVoxelMap<int32_t> nodeOfVoxel; // graph node
  BettiNumbers before;               // of {I >= S}
  BettiNumbers after;                // of `label`, recomputed from the voxels
  double geometricCost = 0;          // of the changed voxels
  int64_t voxelsCut = 0, voxelsFilled = 0;
  int64_t cutsRemoved = 0, fillsAdded = 0;
  int64_t kernelNodes = 0, cutNodes = 0, fillNodes = 0, neighbourhoodNodes = 0, edges = 0;
  int64_t bridgeNodes = 0, bridgeVoxels = 0; // fill nodes include the bridges
  CandidateStatistics candidates;
  LabellingStatistics solver;
  SimplificationTimings seconds;
};

/// The labelling of a candidate graph, then bridge refinement rounds: carve
/// bridges from the rejected fills (classes and graph are updated), rebuild
/// the graph, solve again, and keep the better of the new solution and the
/// previous one carried over. Uses p.solver, p.bridgeRounds and
/// p.connectivity; adds to r.seconds.solve, r.seconds.graph, r.bridgeVoxels.
LabellingResult solveWithBridges(TopologyGraph& graph, uint8_t* classes,
  const GridDims& dims, const SimplificationParameters& p, const GeometricCost& cost,
  SimplificationResult& r, const ProgressRange& progress);

/// `intensity` is the grayscale image. For CandidateMethod::Masks,
/// `kernelMask` and `neighbourhoodMask` (nonzero = in) must be given; they
/// are ignored otherwise. Throws std::invalid_argument on bad parameters
/// (thresholds out of order, no shape voxel in the kernel), Aborted on request, and std::logic_error if the
/// topology of the result disagrees with what the graph predicted (a bug).
SimplificationResult simplifyTopology(ScalarField intensity, const GridDims& dims,
  const double spacing[3], const SimplificationParameters& parameters,
  const uint8_t* kernelMask, const uint8_t* neighbourhoodMask, ProgressSink* progress);

} // namespace toporoot

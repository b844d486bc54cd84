#include "TopologicalSimplification.h"

#include "TopologyGraph.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace toporoot
{
namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}
} // namespace

SimplificationResult simplifyTopology(const float* intensity, const GridDims& dims,
  const double spacing[3], const SimplificationParameters& p, const uint8_t* kernelMask,
  const uint8_t* neighbourhoodMask, ProgressSink* sink)
{
  const ProgressRange progress(sink, 0.0, 1.0);
  const size_t n = static_cast<size_t>(dims.voxelCount());
  if (p.method == CandidateMethod::Thresholds &&
    !(p.neighbourhoodThreshold <= p.shapeThreshold && p.shapeThreshold <= p.kernelThreshold))
  {
    throw std::invalid_argument("the thresholds must satisfy N <= S <= K (got N = " +
      std::to_string(p.neighbourhoodThreshold) + ", S = " + std::to_string(p.shapeThreshold) +
      ", K = " + std::to_string(p.kernelThreshold) + ")");
  }
  if (p.method == CandidateMethod::Masks && (!kernelMask || !neighbourhoodMask))
    throw std::invalid_argument("the mask method needs a kernel mask and a neighbourhood mask");

  SimplificationResult r;
  Clock::time_point t = Clock::now();
  std::vector<uint8_t> shape(n);
  for (size_t i = 0; i < n; ++i)
    shape[i] = intensity[i] >= p.shapeThreshold;
  r.before = computeBettiNumbers(shape.data(), dims, p.connectivity);

  std::vector<uint8_t> classes;
  const ProgressRange candidatePhase = progress.sub(0.0, 0.45);
  if (p.method == CandidateMethod::Morphological)
  {
    classes = morphologicalCandidates(
      shape, dims, spacing, p.morphologicalRadius, candidatePhase, &r.candidates);
  }
  else
  {
    std::vector<uint8_t> seed(n), neighbourhood(n);
    for (size_t i = 0; i < n; ++i)
    {
      if (p.method == CandidateMethod::Masks)
      {
        seed[i] = kernelMask[i] != 0;
        neighbourhood[i] = neighbourhoodMask[i] != 0;
      }
      else
      {
        seed[i] = intensity[i] >= p.kernelThreshold;
        neighbourhood[i] = intensity[i] >= p.neighbourhoodThreshold;
      }
    }
    classes = inflationDeflationCandidates(intensity, dims, shape, std::move(seed),
      std::move(neighbourhood), p.connectivity, candidatePhase, &r.candidates);
  }
  r.seconds.candidates = since(t);

  t = Clock::now();
  // Morphological candidates use unit costs, as in the thesis (2.7.2).
  const GeometricCostType costType =
    p.method == CandidateMethod::Morphological ? GeometricCostType::Unit : p.cost;
  const GeometricCost cost(costType, intensity, dims, spacing, p.shapeThreshold);
  TopologyGraph graph =
    buildTopologyGraph(classes, dims, p.connectivity, cost, progress.sub(0.45, 0.7));
  r.kernelNodes = graph.count(VoxelClass::Kernel);
  r.cutNodes = graph.count(VoxelClass::Cut);
  r.fillNodes = graph.count(VoxelClass::Fill);
  r.neighbourhoodNodes = graph.count(VoxelClass::Neighbourhood);
  r.edges = graph.edgeCount();
  r.seconds.graph = since(t);

  // The graph must see the unmodified shape as it is (Proposition 1).
  const LabellingResult original = evaluateLabelling(graph, originalLabels(graph));
  if (original.b0 != r.before.b0 || original.b1 != r.before.b1 || original.b2 != r.before.b2)
    throw std::logic_error("the candidate graph misjudges the input topology (graph " +
      std::to_string(original.b0) + "/" + std::to_string(original.b1) + "/" +
      std::to_string(original.b2) + ", voxels " + r.before.toString() + ")");

  t = Clock::now();
  const LabellingResult solution = solveLabelling(graph, p.solver, progress.sub(0.7, 0.95));
  r.solver = solution.statistics;
  r.seconds.solve = since(t);

  t = Clock::now();
  r.label.resize(n);
  r.edit.assign(n, 0);
  r.candidateMap.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    const int32_t s = graph.nodeOfVoxel[i];
    const uint8_t l = solution.labels[s];
    r.label[i] = l;
    CandidateCode code = CandidateCode::Background;
    switch (static_cast<VoxelClass>(classes[i]))
    {
      case VoxelClass::Kernel:
        code = CandidateCode::Kernel;
        break;
      case VoxelClass::Cut:
        code = l ? CandidateCode::CutKept : CandidateCode::CutRemoved;
        break;
      case VoxelClass::Fill:
        code = l ? CandidateCode::FillAdded : CandidateCode::FillRejected;
        break;
      case VoxelClass::Neighbourhood:
        break;
    }
    r.candidateMap[i] = static_cast<uint8_t>(code);
    if (l != shape[i])
    {
      r.edit[i] = l ? 1 : -1;
      (l ? r.voxelsFilled : r.voxelsCut)++;
      r.geometricCost += cost.at(static_cast<int64_t>(i));
    }
  }
  for (int32_t s = 0; s < graph.nodeCount(); ++s)
  {
    if (graph.type[s] == VoxelClass::Cut && !solution.labels[s])
      ++r.cutsRemoved;
    if (graph.type[s] == VoxelClass::Fill && solution.labels[s])
      ++r.fillsAdded;
  }
  r.nodeOfVoxel = std::move(graph.nodeOfVoxel);
  r.after = computeBettiNumbers(r.label.data(), dims, p.connectivity);
  r.seconds.betti = since(t);
  if (r.after.b0 != solution.b0 || r.after.b1 != solution.b1 || r.after.b2 != solution.b2)
    throw std::logic_error("the simplified shape has topology " + r.after.toString() +
      " but the labelling predicted b0=" + std::to_string(solution.b0) +
      " b1=" + std::to_string(solution.b1) + " b2=" + std::to_string(solution.b2));
  progress.update(1.0);
  return r;
}

} // namespace toporoot

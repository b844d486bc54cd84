#include "TopologicalSimplification.h"

#include "BridgeCandidates.h"
#include "TopologyGraph.h"

#include <algorithm>
#include <chrono>
#include <sstream>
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

bool isMiddle(uint8_t voxelClass)
{
  return voxelClass != static_cast<uint8_t>(VoxelClass::Kernel) &&
    voxelClass != static_cast<uint8_t>(VoxelClass::Neighbourhood);
}

std::string text(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

} // namespace

LabellingResult solveWithBridges(TopologyGraph& graph, uint8_t* classes,
  const GridDims& dims, const SimplificationParameters& p, const GeometricCost& cost,
  SimplificationResult& r, const ProgressRange& progress)
{
  const size_t n = static_cast<size_t>(dims.voxelCount());
  Clock::time_point t = Clock::now();
  LabellingResult solution = solveLabelling(graph, p.solver, progress.sub(0.0, 0.5));
  r.seconds.solve = since(t);
  const bool fillsMayChange = p.solver.mode != SolverMode::CutOnly;
  const double share = 0.5 / std::max(1, p.bridgeRounds); // of this phase, per round
  for (int round = 0; fillsMayChange && round < p.bridgeRounds; ++round)
  {
    const double from = 0.5 + share * round;
    t = Clock::now();
    std::vector<uint8_t> considered;
    const int64_t carved =
      carveBridges(graph, solution.labels, classes, dims, p.connectivity, cost, considered);
    if (carved == 0)
      break;
    r.bridgeVoxels += carved;
    // The label of every middle voxel (bit 0) and whether its fill was
    // carved (bit 1); kernel and neighbourhood nodes never change label.
    std::vector<int64_t> middleVoxels;
    std::vector<uint8_t> middleLabels;
    for (size_t i = 0; i < n; ++i)
    {
      if (!isMiddle(classes[i]))
        continue;
      const int32_t s = graph.nodeOfVoxel[static_cast<int64_t>(i)];
      middleVoxels.push_back(static_cast<int64_t>(i));
      middleLabels.push_back(static_cast<uint8_t>(solution.labels[s] | (considered[s] << 1)));
    }
    graph = TopologyGraph();
    graph = buildTopologyGraph(classes, dims, p.connectivity, cost, progress.sub(from, from + 0.5 * share));
    r.seconds.graph += since(t);
    t = Clock::now();
    // The previous solution, carried over (bridges are parts of fills it left
    // at 0, so it is a proper labelling of the new graph with the same energy).
    // Only the pieces around the carved fills need solving again.
    std::vector<uint8_t> carried = originalLabels(graph);
    std::vector<uint8_t> changed(static_cast<size_t>(graph.nodeCount()), 0);
    for (size_t k = 0; k < middleVoxels.size(); ++k)
    {
      const int32_t s = graph.nodeOfVoxel[middleVoxels[k]];
      carried[s] = middleLabels[k] & 1;
      changed[s] |= middleLabels[k] >> 1;
    }
    LabellingResult refined = solveLabelling(graph, p.solver,
      progress.sub(from + 0.5 * share, from + share), &carried, &changed);
    if (isProper(graph, carried))
    {
      LabellingResult previous = evaluateLabelling(graph, carried);
      if (!(refined.energy < previous.energy))
      {
        previous.statistics = refined.statistics;
        refined = std::move(previous);
      }
    }
    solution = std::move(refined);
    r.seconds.solve += since(t);
  }
  return solution;
}

SimplificationResult simplifyTopology(ScalarField intensity, const GridDims& dims,
  const double spacing[3], const SimplificationParameters& p, const uint8_t* kernelMask,
  const uint8_t* neighbourhoodMask, ProgressSink* sink)
{
  const ProgressRange progress(sink, 0.0, 1.0);
  const size_t n = static_cast<size_t>(dims.voxelCount());
  if (p.method == CandidateMethod::Thresholds &&
    !(p.neighbourhoodThreshold <= p.shapeThreshold && p.shapeThreshold <= p.kernelThreshold))
  {
    throw std::invalid_argument("the thresholds must satisfy N <= S <= K (got N = " +
      text(p.neighbourhoodThreshold) + ", S = " + text(p.shapeThreshold) + ", K = " +
      text(p.kernelThreshold) + ")");
  }
  if (p.method == CandidateMethod::Masks && (!kernelMask || !neighbourhoodMask))
    throw std::invalid_argument("the mask method needs a kernel mask and a neighbourhood mask");

  SimplificationResult r;
  Clock::time_point t = Clock::now();
  std::vector<uint8_t> shape(n);
  intensity.visit([&](const auto* values) {
    for (size_t i = 0; i < n; ++i)
      shape[i] = static_cast<float>(values[i]) >= p.shapeThreshold;
  });
  r.before = computeBettiNumbers(shape.data(), dims, p.connectivity);

  // The classes' buffer becomes the label at the end (it can be handed over).
  VoxelArray<uint8_t> classes;
  const ProgressRange candidatePhase = progress.sub(0.0, 0.45);
  if (p.method == CandidateMethod::Morphological)
  {
    const std::vector<uint8_t> morphological = morphologicalCandidates(
      shape, dims, spacing, p.morphologicalRadius, candidatePhase, &r.candidates);
    classes = VoxelArray<uint8_t>::uninitialised(n);
    std::copy(morphological.begin(), morphological.end(), classes.data());
  }
  else
  {
    // The fronts read the shape in bits: its bytes go before the kernel and
    // neighbourhood masks come.
    const VoxelBits shapeBits = VoxelBits::of(shape);
    std::vector<uint8_t>().swap(shape);
    // A given mask (Masks method) or {I >= threshold}.
    auto fillMask = [&](uint8_t* mask, const uint8_t* given, double threshold) {
      if (p.method == CandidateMethod::Masks)
      {
        for (size_t i = 0; i < n; ++i)
          mask[i] = given[i] != 0;
      }
      else
      {
        intensity.visit([&](const auto* values) {
          for (size_t i = 0; i < n; ++i)
            mask[i] = static_cast<float>(values[i]) >= threshold;
        });
      }
    };
    std::vector<uint8_t> seed(n);
    fillMask(seed.data(), kernelMask, p.kernelThreshold);
    int64_t protectedVoxels = 0;
    for (size_t i = 0; i < n; ++i)
      protectedVoxels += seed[i] && shapeBits.test(static_cast<int64_t>(i));
    if (protectedVoxels == 0)
      throw std::invalid_argument(p.method == CandidateMethod::Masks
          ? "no shape voxel is in the kernel mask: with nothing protected the optimum would be "
            "the empty shape"
          : "no shape voxel is in the kernel (K = " + text(p.kernelThreshold) +
            "): with nothing protected the optimum would be the empty shape; lower the kernel "
            "threshold");
    auto neighbourhood = [&]() {
      VoxelArray<uint8_t> mask = VoxelArray<uint8_t>::uninitialised(n);
      fillMask(mask.data(), neighbourhoodMask, p.neighbourhoodThreshold);
      return mask;
    };
    classes = inflationDeflationCandidates(intensity, dims, shapeBits, std::move(seed),
      neighbourhood, p.connectivity, candidatePhase, &r.candidates);
  }
  r.seconds.candidates = since(t);
  // The shape is the kernel and cut voxels from here on (bridges only ever
  // change fills): its own copy goes before the graph's buffers come.
  std::vector<uint8_t>().swap(shape);

  t = Clock::now();
  // Morphological candidates use unit costs, as in the thesis (2.7.2).
  const GeometricCostType costType =
    p.method == CandidateMethod::Morphological ? GeometricCostType::Unit : p.cost;
  const GeometricCost cost(costType, intensity, dims, spacing, p.shapeThreshold);
  TopologyGraph graph =
    buildTopologyGraph(classes.data(), dims, p.connectivity, cost, progress.sub(0.45, 0.6));
  r.seconds.graph = since(t);

  // The graph must see the unmodified shape as it is (Proposition 1).
  const LabellingResult original = evaluateLabelling(graph, originalLabels(graph));
  if (original.b0 != r.before.b0 || original.b1 != r.before.b1 || original.b2 != r.before.b2)
    throw std::logic_error("the candidate graph misjudges the input topology (graph " +
      std::to_string(original.b0) + "/" + std::to_string(original.b1) + "/" +
      std::to_string(original.b2) + ", voxels " + r.before.toString() + ")");

  const LabellingResult solution =
    solveWithBridges(graph, classes.data(), dims, p, cost, r, progress.sub(0.6, 0.95));
  progress.update(0.95);
  r.kernelNodes = graph.count(VoxelClass::Kernel);
  r.cutNodes = graph.count(VoxelClass::Cut);
  r.bridgeNodes = graph.count(VoxelClass::Bridge);
  r.fillNodes = graph.count(VoxelClass::Fill) + r.bridgeNodes;
  r.neighbourhoodNodes = graph.count(VoxelClass::Neighbourhood);
  r.edges = graph.edgeCount();
  r.solver = solution.statistics;

  t = Clock::now();
  // One pass: each voxel's class gives way to its label in the same byte
  // (the classes' buffer becomes the label array), and its candidate code goes
  // to the candidate map when one is asked for. The edit array comes after,
  // once the nodes have gone.
  if (p.candidateMap)
    r.candidateMap = VoxelArray<uint8_t>::uninitialised(n);
  for (size_t i = 0; i < n; ++i)
  {
    const VoxelClass c = static_cast<VoxelClass>(classes[i]);
    CandidateCode code = CandidateCode::Background;
    switch (c)
    {
      case VoxelClass::Kernel:
        code = CandidateCode::Kernel;
        break;
      case VoxelClass::Cut:
      case VoxelClass::Fill:
      case VoxelClass::Bridge:
      {
        const bool l = solution.labels[graph.nodeOfVoxel[static_cast<int64_t>(i)]] != 0;
        code = c == VoxelClass::Cut ? (l ? CandidateCode::CutKept : CandidateCode::CutRemoved)
                                    : (l ? CandidateCode::FillAdded : CandidateCode::FillRejected);
        if (l != (c == VoxelClass::Cut))
        {
          (l ? r.voxelsFilled : r.voxelsCut)++;
          r.geometricCost += cost.at(static_cast<int64_t>(i));
        }
        break;
      }
      case VoxelClass::Neighbourhood:
        break;
    }
    if (p.candidateMap)
      r.candidateMap[i] = static_cast<uint8_t>(code);
    classes[i] = isShape(code);
  }
  for (int32_t s = 0; s < graph.nodeCount(); ++s)
  {
    if (graph.type[s] == VoxelClass::Cut && !solution.labels[s])
      ++r.cutsRemoved;
    if (isFillLike(graph.type[s]) && solution.labels[s])
      ++r.fillsAdded;
  }
  r.nodeOfVoxel = std::move(graph.nodeOfVoxel);
  r.label = std::move(classes);
  r.after = computeBettiNumbers(r.label.data(), dims, p.connectivity);
  r.seconds.betti = since(t);
  if (r.after.b0 != solution.b0 || r.after.b1 != solution.b1 || r.after.b2 != solution.b2)
    throw std::logic_error("the simplified shape has topology " + r.after.toString() +
      " but the labelling predicted b0=" + std::to_string(solution.b0) +
      " b1=" + std::to_string(solution.b1) + " b2=" + std::to_string(solution.b2));
  if (p.edit)
  {
    // Every method's unmodified shape is {I >= S} (kernel and cuts).
    r.edit = VoxelArray<int8_t>::uninitialised(n);
    intensity.visit([&](const auto* values) {
      for (size_t i = 0; i < n; ++i)
        r.edit[i] = static_cast<int8_t>(r.label[i] - (static_cast<float>(values[i]) >= p.shapeThreshold));
    });
  }
  progress.update(1.0);
  return r;
}

} // namespace toporoot

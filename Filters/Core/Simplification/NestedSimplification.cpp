#include "NestedSimplification.h"

#include "ConstrainedLabelling.h"
#include "DistanceTransform.h"
#include "SimplificationCandidates.h"
#include "TopologicalSimplification.h"
#include "TopologyGraph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace toporoot
{
namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string voxelText(const GridDims& d, int64_t index)
{
  const std::array<int64_t, 3> c = d.coordinates(index);
  std::ostringstream s;
  s << "(" << c[0] << ", " << c[1] << ", " << c[2] << ")";
  return s.str();
}

void checkShapeCount(int64_t n)
{
  if (n < 1)
    throw std::invalid_argument("a nested sequence needs at least one shape");
  if (n > kMaxNestedShapes)
    throw std::invalid_argument("a nested sequence holds at most " +
      std::to_string(kMaxNestedShapes) + " shapes (got " + std::to_string(n) + ")");
}

NestedShapes emptySequence(const GridDims& dims, const double spacing[3])
{
  if (dims.voxelCount() <= 0)
    throw std::invalid_argument("the grid has no voxels");
  NestedShapes s;
  s.dims = dims;
  for (int a = 0; a < 3; ++a)
    s.spacing[a] = spacing[a];
  return s;
}

// The order voxels join the kernel (decreasing) and leave the neighbourhood
// (increasing), for shape i: the image for level sets, the signed distance to
// T_i (inside positive) for masks. Also the image the costs are read from.
// The forward and backward passes each compute it again rather than keep it:
// n float images would cost 4 bytes per voxel and shape.
class ShapeKey
{
public:
  ShapeKey(const NestedShapes& s, const std::vector<uint8_t>& shape)
  {
    if (s.isLevelSets())
    {
      this->Field = s.intensity;
      return;
    }
    // Beyond the grid is background, but only across axes that have more
    // than one voxel: a 2D image (one voxel thick) must not make every voxel
    // one step from the background.
    const std::vector<float> inside =
      squaredDistanceTransform(shape.data(), s.dims, s.spacing, false, false);
    const std::vector<float> outside =
      squaredDistanceTransform(shape.data(), s.dims, s.spacing, true, false);
    const GridDims& d = s.dims;
    const int64_t extent[3] = { d.nx, d.ny, d.nz };
    this->Own.resize(shape.size());
    for (size_t v = 0; v < shape.size(); ++v)
    {
      if (!shape[v])
      {
        this->Own[v] = -std::sqrt(outside[v]);
        continue;
      }
      double depth = std::sqrt(static_cast<double>(inside[v]));
      const std::array<int64_t, 3> c = d.coordinates(static_cast<int64_t>(v));
      for (int a = 0; a < 3; ++a)
        if (extent[a] > 1)
          depth = std::min(depth, s.spacing[a] * static_cast<double>(std::min(c[a] + 1, extent[a] - c[a])));
      this->Own[v] = static_cast<float>(depth);
    }
    this->Field = this->Own.data();
  }
  ScalarField field() const { return this->Field; }

private:
  std::vector<float> Own;
  ScalarField Field;
};

// T_i^L = (T_i minus the candidates at 0) plus the candidates at 1 (4.3):
// cuts that are not candidates (a fill-only solver) stay.
std::vector<uint8_t> resultMask(
  const NestedShapes& shapes, int i, const NestedShapeCandidates& p, const std::vector<uint8_t>& labels)
{
  std::vector<uint8_t> mask = shapes.shape(i);
  for (const auto& [v, c] : p.candidateVoxels)
    mask[v] = labels[c];
  return mask;
}

// Voxels of `inner` outside `outer`.
int64_t violations(const std::vector<uint8_t>& inner, const std::vector<uint8_t>& outer)
{
  int64_t n = 0;
  for (size_t v = 0; v < inner.size(); ++v)
    n += inner[v] && !outer[v];
  return n;
}
} // namespace

std::vector<uint8_t> NestedShapes::shape(int i) const
{
  std::vector<uint8_t> mask(this->nestingIndex.size());
  for (size_t v = 0; v < mask.size(); ++v)
    mask[v] = this->nestingIndex[v] != 0 && this->nestingIndex[v] <= i;
  return mask;
}

NestedShapes nestedShapesFromLevels(
  ScalarField intensity, const GridDims& dims, const double spacing[3], std::vector<double> levels)
{
  NestedShapes s = emptySequence(dims, spacing);
  checkShapeCount(static_cast<int64_t>(levels.size()));
  for (double l : levels)
    if (!std::isfinite(l))
      throw std::invalid_argument("every level must be a finite number");
  std::sort(levels.begin(), levels.end(), [](double a, double b) { return a > b; });
  for (size_t i = 1; i < levels.size(); ++i)
    if (levels[i] == levels[i - 1])
      throw std::invalid_argument("the level " + std::to_string(levels[i]) +
        " is given twice: two shapes would be the same");
  const size_t n = static_cast<size_t>(dims.voxelCount());
  s.nestingIndex.assign(n, 0);
  int64_t innermost = 0;
  for (size_t v = 0; v < n; ++v)
  {
    const float value = intensity[v];
    if (std::isnan(value))
      throw std::invalid_argument("the image holds NaN at voxel " +
        voxelText(dims, static_cast<int64_t>(v)) + "; level sets need numbers");
    // The first (highest) level the value reaches.
    const auto it = std::find_if(
      levels.begin(), levels.end(), [&](double l) { return static_cast<double>(value) >= l; });
    s.nestingIndex[v] = static_cast<uint16_t>(it == levels.end() ? 0 : it - levels.begin() + 1);
    innermost += s.nestingIndex[v] == 1;
  }
  if (innermost == 0)
    throw std::invalid_argument("no voxel reaches the highest level " +
      std::to_string(levels.front()) + ": the innermost shape is empty");
  s.shapeCount = static_cast<int>(levels.size());
  s.intensity = intensity;
  s.levels = std::move(levels);
  return s;
}

NestedShapes nestedShapesFromMasks(
  const std::vector<const uint8_t*>& masks, const GridDims& dims, const double spacing[3])
{
  NestedShapes s = emptySequence(dims, spacing);
  checkShapeCount(static_cast<int64_t>(masks.size()));
  const size_t n = static_cast<size_t>(dims.voxelCount());
  s.nestingIndex.assign(n, 0);
  for (size_t i = masks.size(); i-- > 0;)
    for (size_t v = 0; v < n; ++v)
    {
      if (!masks[i][v])
        continue;
      if (i + 1 < masks.size() && !masks[i + 1][v])
        throw std::invalid_argument("the masks are not nested: voxel " +
          voxelText(dims, static_cast<int64_t>(v)) + " is in mask " + std::to_string(i + 1) +
          " but not in mask " + std::to_string(i + 2));
      s.nestingIndex[v] = static_cast<uint16_t>(i + 1);
    }
  if (std::find(s.nestingIndex.begin(), s.nestingIndex.end(), uint16_t(1)) == s.nestingIndex.end())
    throw std::invalid_argument("the first (innermost) mask is empty");
  s.shapeCount = static_cast<int>(masks.size());
  return s;
}

NestedShapes nestedShapesFromIndex(
  std::vector<uint16_t> index, const GridDims& dims, const double spacing[3], int shapeCount)
{
  NestedShapes s = emptySequence(dims, spacing);
  if (index.size() != static_cast<size_t>(dims.voxelCount()))
    throw std::invalid_argument("the nesting index must cover the grid");
  const uint16_t largest = index.empty() ? 0 : *std::max_element(index.begin(), index.end());
  if (shapeCount == 0)
    shapeCount = largest;
  checkShapeCount(shapeCount);
  if (largest > shapeCount)
    throw std::invalid_argument("the nesting index holds " + std::to_string(largest) +
      " but the sequence has " + std::to_string(shapeCount) + " shapes");
  if (std::find(index.begin(), index.end(), uint16_t(1)) == index.end())
    throw std::invalid_argument(
      "no voxel has nesting index 1: the innermost shape is empty");
  s.nestingIndex = std::move(index);
  s.shapeCount = shapeCount;
  return s;
}

GeometricCostType defaultNestedCost(const NestedShapes& shapes)
{
  return shapes.isLevelSets() ? GeometricCostType::IntensityDistance : GeometricCostType::Unit;
}

NestedCandidates computeNestedCandidates(const NestedShapes& shapes,
  const NestedSimplificationParameters& p, const uint8_t* kernelMask,
  const uint8_t* neighbourhoodMask, const ProgressRange& progress)
{
  const GridDims& dims = shapes.dims;
  const size_t voxels = static_cast<size_t>(dims.voxelCount());
  const int n = shapes.shapeCount;
  checkShapeCount(n);
  if (shapes.nestingIndex.size() != voxels)
    throw std::invalid_argument("the nesting index must cover the grid");
  if (p.bridgeRounds < 0)
    throw std::invalid_argument("the bridge rounds must not be negative");

  NestedCandidates r;
  // The kernel K (inside shape 1) and the neighbourhood N (around shape n).
  std::vector<uint8_t> kernel(voxels, 0), neighbourhood(voxels, 1);
  {
    const std::vector<uint8_t> first = shapes.shape(1);
    if (kernelMask)
    {
      int64_t count = 0;
      for (size_t v = 0; v < voxels; ++v)
      {
        kernel[v] = kernelMask[v] != 0;
        count += kernel[v];
        if (kernel[v] && !first[v])
          throw std::invalid_argument("the kernel must lie inside the innermost shape, but voxel " +
            voxelText(dims, static_cast<int64_t>(v)) + " does not");
      }
      if (count == 0)
        throw std::invalid_argument("the kernel mask is empty");
    }
    else
    {
      const ShapeKey key(shapes, first);
      int64_t best = -1;
      for (size_t v = 0; v < voxels; ++v)
        if (first[v] && (best < 0 || key.field()[v] > key.field()[best]))
          best = static_cast<int64_t>(v);
      if (best < 0)
        throw std::invalid_argument("the innermost shape is empty");
      kernel[static_cast<size_t>(best)] = 1;
    }
    if (neighbourhoodMask)
      for (size_t v = 0; v < voxels; ++v)
      {
        neighbourhood[v] = neighbourhoodMask[v] != 0;
        if (!neighbourhood[v] && shapes.nestingIndex[v] != 0)
          throw std::invalid_argument("the neighbourhood must hold the outermost shape, but voxel " +
            voxelText(dims, static_cast<int64_t>(v)) + " is outside it");
      }
  }

  // Forward: K_i grows from K_{i-1} inside T_i.
  std::vector<NestedShapeCandidates>& problems = r.shapes;
  problems.resize(static_cast<size_t>(n));
  const ProgressRange forward = progress.sub(0.0, 0.3), backward = progress.sub(0.3, 1.0);
  for (int i = 0; i < n; ++i)
  {
    const std::vector<uint8_t> shape = shapes.shape(i + 1);
    const ShapeKey key(shapes, shape);
    const std::vector<uint8_t>& seed = i == 0 ? kernel : problems[i - 1].kernel;
    problems[i].kernel = inflateKernel(key.field(), dims, shape, seed, p.connectivity,
      forward.sub(double(i) / n, double(i + 1) / n));
  }

  // Backward: N_i shrinks from N_{i+1} towards T_i; then shape i's graph and
  // unconstrained solution.
  SimplificationParameters single;
  single.connectivity = p.connectivity;
  single.solver = p.solver;
  single.bridgeRounds = p.bridgeRounds;
  for (int i = n - 1; i >= 0; --i)
  {
    const ProgressRange phase = backward.sub(double(n - 1 - i) / n, double(n - i) / n);
    NestedShapeCandidates& problem = problems[i];
    NestedShapeReport& report = problem.report;
    const std::vector<uint8_t> shape = shapes.shape(i + 1);
    const ShapeKey key(shapes, shape);
    neighbourhood = deflateNeighbourhood(
      key.field(), dims, shape, std::move(neighbourhood), p.connectivity, phase.sub(0.0, 0.4));
    std::vector<uint8_t> classes = classifyCandidates(shape, problem.kernel, neighbourhood, dims);
    // N_i as the next (inner) shape sees it: T_i and its fills.
    for (size_t v = 0; v < voxels; ++v)
      neighbourhood[v] = classes[v] != static_cast<uint8_t>(VoxelClass::Neighbourhood);

    report.before = computeBettiNumbers(shape.data(), dims, p.connectivity);
    if (shapes.isLevelSets())
      report.level = shapes.levels[i];
    const GeometricCost cost(p.cost, key.field(), dims, shapes.spacing,
      shapes.isLevelSets() ? shapes.levels[i] : 0.0);
    TopologyGraph graph =
      buildTopologyGraph(classes.data(), dims, p.connectivity, cost, phase.sub(0.4, 0.6));
    const LabellingResult original = evaluateLabelling(graph, originalLabels(graph));
    if (original.b0 != report.before.b0 || original.b1 != report.before.b1 ||
      original.b2 != report.before.b2)
      throw std::logic_error("the candidate graph of shape " + std::to_string(i + 1) +
        " misjudges its topology");
    SimplificationResult scratch;
    const LabellingResult solution =
      solveWithBridges(graph, classes.data(), dims, single, cost, scratch, phase.sub(0.6, 1.0));
    const SparseVoxelMap<int32_t> nodeOfVoxel = std::move(graph.nodeOfVoxel);
    report.cutNodes = graph.count(VoxelClass::Cut);
    report.bridgeNodes = graph.count(VoxelClass::Bridge);
    report.fillNodes = graph.count(VoxelClass::Fill) + report.bridgeNodes;
    problem.labelling = std::make_unique<ConstrainedLabelling>(
      std::move(graph), p.solver, phase.sub(1.0, 1.0), &solution.labels);
    for (size_t v = 0; v < voxels; ++v)
      report.kernelVoxels += problem.kernel[v] != 0;
    nodeOfVoxel.forEachVoxel([&](int64_t v, int32_t node) {
      const int32_t c = problem.labelling->candidateOfNode(node);
      if (c >= 0)
        problem.candidateVoxels.push_back({ v, c });
    });
    r.candidates += problem.labelling->candidateCount();
  }

  // Candidates of consecutive shapes that share a voxel.
  NestedLabellingProblem& search = r.problem;
  for (const NestedShapeCandidates& problem : problems)
    search.shapes.push_back(problem.labelling.get());
  for (int i = 0; i + 1 < n; ++i)
  {
    std::vector<std::pair<int32_t, int32_t>> pairs;
    const auto& a = problems[i].candidateVoxels;
    const auto& b = problems[i + 1].candidateVoxels;
    for (size_t j = 0, k = 0; j < a.size() && k < b.size();)
    {
      if (a[j].first < b[k].first)
        ++j;
      else if (b[k].first < a[j].first)
        ++k;
      else
        pairs.push_back({ a[j++].second, b[k++].second });
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    r.overlaps += static_cast<int64_t>(pairs.size());
    search.overlaps.push_back(std::move(pairs));
  }
  progress.update(1.0);
  return r;
}

NestedSimplificationResult simplifyNestedShapes(const NestedShapes& shapes,
  const NestedSimplificationParameters& p, const uint8_t* kernelMask,
  const uint8_t* neighbourhoodMask, ProgressSink* sink)
{
  const ProgressRange progress(sink, 0.0, 1.0);
  const GridDims& dims = shapes.dims;
  const size_t voxels = static_cast<size_t>(dims.voxelCount());
  const int n = shapes.shapeCount;
  NestedSimplificationResult r;
  Clock::time_point t = Clock::now();
  NestedCandidates candidates =
    computeNestedCandidates(shapes, p, kernelMask, neighbourhoodMask, progress.sub(0.0, 0.5));
  std::vector<NestedShapeCandidates>& problems = candidates.shapes;
  r.candidates = candidates.candidates;
  r.overlaps = candidates.overlaps;
  r.seconds.candidates = since(t);

  t = Clock::now();
  NestedSearchOptions searchOptions = p.search;
  searchOptions.shapeSolver = p.solver;
  r.search = searchNestedLabelling(candidates.problem, searchOptions, progress.sub(0.5, 0.9));
  r.seconds.search = since(t);

  // The output, checked: nested voxel by voxel, and every shape's topology
  // recomputed from its voxels equal to what its graph predicted.
  t = Clock::now();
  r.nestingIndex.assign(voxels, 0);
  std::vector<uint8_t> outer, outerIndependent;
  for (int i = n - 1; i >= 0; --i)
  {
    progress.sub(0.9, 1.0).update(double(n - 1 - i) / n);
    NestedShapeCandidates& problem = problems[i];
    NestedShapeReport& report = problem.report;
    const ConstrainedLabelling& labelling = *problem.labelling;
    const std::vector<uint8_t>& labels = r.search.labels[i];
    std::vector<uint8_t> mask = resultMask(shapes, i + 1, problem, labels);
    if (!outer.empty() && violations(mask, outer) != 0)
      throw std::logic_error("the simplified shape " + std::to_string(i + 1) +
        " is not inside shape " + std::to_string(i + 2));
    const LabellingResult predicted = evaluateLabelling(labelling.graph(), labelling.nodeLabels(labels));
    if (predicted.energy.topology != r.search.shapeEnergy[i].topology ||
      std::abs(predicted.energy.geometry - r.search.shapeEnergy[i].geometry) >
        1e-6 * (1.0 + std::abs(predicted.energy.geometry)))
      throw std::logic_error("the nested search misjudged the energy of shape " + std::to_string(i + 1));
    report.after = computeBettiNumbers(mask.data(), dims, p.connectivity);
    if (report.after.b0 != predicted.b0 || report.after.b1 != predicted.b1 ||
      report.after.b2 != predicted.b2)
      throw std::logic_error("the simplified shape " + std::to_string(i + 1) + " has topology " +
        report.after.toString() + " but its labelling predicted b0=" + std::to_string(predicted.b0) +
        " b1=" + std::to_string(predicted.b1) + " b2=" + std::to_string(predicted.b2));
    report.geometricCost = predicted.energy.geometry;
    r.geometricCost += report.geometricCost;
    for (int32_t c = 0; c < labelling.candidateCount(); ++c)
    {
      const VoxelClass type = labelling.graph().type[labelling.candidates()[c]];
      report.cutsRemoved += type == VoxelClass::Cut && !labels[c];
      report.fillsAdded += isFillLike(type) && labels[c];
    }
    for (const auto& [v, c] : problem.candidateVoxels)
    {
      const bool inShape = shapes.nestingIndex[v] != 0 && shapes.nestingIndex[v] <= i + 1;
      report.voxelsCut += inShape && !labels[c];
      report.voxelsFilled += !inShape && labels[c];
    }
    for (size_t v = 0; v < voxels; ++v)
      if (mask[v])
        r.nestingIndex[v] = static_cast<uint16_t>(i + 1);
    outer = std::move(mask);

    // The labelling that ignores nesting, for comparison.
    std::vector<uint8_t> independent = resultMask(shapes, i + 1, problem, labelling.unconstrainedLabels());
    report.independent = computeBettiNumbers(independent.data(), dims, p.connectivity);
    if (!outerIndependent.empty())
      r.independentViolationVoxels += violations(independent, outerIndependent);
    outerIndependent = std::move(independent);
  }
  r.shapes.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    r.shapes[i] = problems[i].report;
  r.seconds.output = since(t);
  progress.update(1.0);
  return r;
}

} // namespace toporoot

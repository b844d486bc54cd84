// Topological simplification: the graph against the voxels (Proposition 1),
// the solver against exhaustive search, and the synthetic cases of the thesis.
#include "AnalyticShapes.h"
#include "BettiNumbers.h"
#include "Histogram.h"
#include "HollowStemFill.h"
#include "LabellingSolver.h"
#include "TopologicalSimplification.h"
#include "TopologyGraph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace toporoot;

namespace
{
const double kUnitSpacing[3] = { 1, 1, 1 };
const Connectivity kBoth[] = { Connectivity::TwentySix, Connectivity::Six };

struct Instance
{
  GridDims dims;
  std::vector<float> intensity;
  std::vector<uint8_t> classes;
  TopologyGraph graph;
};

// Smooth-ish random grayscale volume: noise averaged over a 3x3x3 box, so that
// thresholds give blobs with handles, cavities and islands.
std::vector<float> smoothNoise(const GridDims& d, std::mt19937& rng)
{
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<float> raw(d.voxelCount());
  for (auto& v : raw)
    v = u(rng);
  std::vector<float> out(raw.size());
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        float s = 0;
        int c = 0;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              if (d.contains(x + dx, y + dy, z + dz))
              {
                s += raw[d.index(x + dx, y + dy, z + dz)];
                ++c;
              }
        out[d.index(x, y, z)] = s / c;
      }
  return out;
}

// Turns a random part of every fill component into Bridge voxels, so that the
// tests also cover graphs with five ranks.
void addRandomBridges(std::vector<uint8_t>& classes, const GridDims& d, std::mt19937& rng)
{
  for (size_t i = 0; i < classes.size(); ++i)
    if (classes[i] == static_cast<uint8_t>(VoxelClass::Fill) && rng() % 3 == 0)
      classes[i] = static_cast<uint8_t>(VoxelClass::Bridge);
  (void)d;
}

Instance makeInstance(std::mt19937& rng, GridDims dims, Connectivity c, double n, double s,
  double k, bool bridges = false)
{
  Instance inst;
  inst.dims = dims;
  inst.intensity = smoothNoise(dims, rng);
  std::vector<uint8_t> shape(dims.voxelCount()), seed(shape.size()), nbhd(shape.size());
  for (size_t i = 0; i < shape.size(); ++i)
  {
    shape[i] = inst.intensity[i] >= s;
    seed[i] = inst.intensity[i] >= k;
    nbhd[i] = inst.intensity[i] >= n;
  }
  inst.classes = inflationDeflationCandidates(inst.intensity.data(), dims, shape, seed, nbhd, c,
    ProgressRange(nullptr, 0, 1));
  if (bridges)
    addRandomBridges(inst.classes, dims, rng);
  const GeometricCost cost(
    GeometricCostType::IntensityDistance, inst.intensity.data(), dims, kUnitSpacing, s);
  inst.graph = buildTopologyGraph(inst.classes.data(), dims, c, cost, ProgressRange(nullptr, 0, 1));
  return inst;
}

int64_t freeCount(const TopologyGraph& g)
{
  return g.count(VoxelClass::Cut) + g.count(VoxelClass::Fill) + g.count(VoxelClass::Bridge);
}

std::vector<uint8_t> voxelsOf(const TopologyGraph& g, const std::vector<uint8_t>& labels)
{
  std::vector<uint8_t> v(static_cast<size_t>(g.nodeOfVoxel.size()));
  g.nodeOfVoxel.forEachVoxel([&](int64_t i, int32_t node) { v[static_cast<size_t>(i)] = labels[node]; });
  return v;
}
} // namespace

// Proposition 1: for random proper labellings, b0 and b2 read off the graph,
// and the sum of node Euler characteristics, equal those of the voxel result.
TEST(Simplification, GraphTopologyMatchesVoxelsForProperLabellings)
{
  std::mt19937 rng(11);
  int checked = 0;
  for (Connectivity c : kBoth)
  {
    for (int trial = 0; trial < 60; ++trial)
    {
      const GridDims dims{ 7 + int(rng() % 6), 7 + int(rng() % 6), 6 + int(rng() % 5) };
      Instance inst = makeInstance(rng, dims, c, 0.45, 0.5, 0.56, trial % 2 == 1);
      const TopologyGraph& g = inst.graph;
      for (int l = 0; l < 20; ++l)
      {
        std::vector<uint8_t> labels = originalLabels(g);
        for (int32_t s = 0; s < g.nodeCount(); ++s)
          if (g.type[s] == VoxelClass::Cut || isFillLike(g.type[s]))
            labels[s] = rng() & 1;
        // Repair to a proper labelling: a node at 0 takes its lower-class
        // neighbours to 0, down the ranks (bridges before fills).
        for (VoxelClass level : { VoxelClass::Cut, VoxelClass::Bridge })
          for (int32_t s = 0; s < g.nodeCount(); ++s)
            if (g.type[s] == level && !labels[s])
              for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
                if (g.type[g.adjacency[e]] < level)
                  labels[g.adjacency[e]] = 0;
        ASSERT_TRUE(isProper(g, labels));
        const LabellingResult predicted = evaluateLabelling(g, labels);
        const std::vector<uint8_t> voxels = voxelsOf(g, labels);
        const BettiNumbers truth = computeBettiNumbers(voxels.data(), dims, c);
        ASSERT_EQ(predicted.b0, truth.b0) << "trial " << trial;
        ASSERT_EQ(predicted.b2, truth.b2) << "trial " << trial;
        ASSERT_EQ(predicted.euler, truth.euler) << "trial " << trial;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 2 * 60 * 20);
}

// The decomposed solver returns the exhaustive optimum on every graph with at
// most 20 free nodes, in every mode that claims exactness.
TEST(Simplification, SolverIsExactOnSmallGraphs)
{
  std::mt19937 rng(5);
  int compared = 0, nontrivial = 0;
  for (Connectivity c : kBoth)
  {
    for (int trial = 0; trial < 400 && compared < 2 * 120; ++trial)
    {
      const GridDims dims{ 8 + int(rng() % 6), 8 + int(rng() % 6), 6 + int(rng() % 5) };
      const double s = 0.5, n = s - 0.02 - 0.04 * (rng() % 100) / 100.0,
                   k = s + 0.02 + 0.04 * (rng() % 100) / 100.0;
      Instance inst = makeInstance(rng, dims, c, n, s, k, trial % 3 == 2);
      const int64_t free = freeCount(inst.graph);
      if (free > 20 || free < 2)
        continue;
      for (SolverMode mode : { SolverMode::Global, SolverMode::CutOnly, SolverMode::FillOnly })
      {
        LabellingOptions options;
        options.mode = mode;
        const LabellingResult solved = solveLabelling(inst.graph, options, ProgressRange(nullptr, 0, 1));
        const LabellingResult best = bruteForceLabelling(inst.graph, mode);
        ASSERT_EQ(solved.energy.topology, best.energy.topology)
          << "mode " << solverModeName(mode) << " trial " << trial << " free " << free;
        ASSERT_NEAR(solved.energy.geometry, best.energy.geometry, 1e-6 * (1 + best.energy.geometry))
          << "mode " << solverModeName(mode) << " trial " << trial;
        EXPECT_EQ(solved.statistics.heuristicPieces, 0);
      }
      const LabellingResult original = evaluateLabelling(inst.graph, originalLabels(inst.graph));
      nontrivial += original.energy.topology > 0 ? 1 : 0;
      ++compared;
    }
  }
  EXPECT_GE(compared, 200);
  EXPECT_GE(nontrivial, compared / 2);
}

// Solving pieces apart equals solving the whole graph at once, also when the
// heuristic has to work (exact limit 0 makes every piece heuristic: it may be
// worse than the optimum, never better, and never worse than doing nothing).
TEST(Simplification, HeuristicIsBoundedByOptimumAndStart)
{
  std::mt19937 rng(17);
  int checked = 0;
  for (int trial = 0; trial < 200 && checked < 60; ++trial)
  {
    const GridDims dims{ 9, 9, 8 };
    Instance inst = makeInstance(rng, dims, Connectivity::TwentySix, 0.46, 0.5, 0.54);
    if (freeCount(inst.graph) > 18 || freeCount(inst.graph) < 3)
      continue;
    LabellingOptions options;
    options.exactLimit = 0;
    const LabellingResult heuristic = solveLabelling(inst.graph, options, ProgressRange(nullptr, 0, 1));
    const LabellingResult best = bruteForceLabelling(inst.graph, SolverMode::Global);
    const LabellingResult start = evaluateLabelling(inst.graph, originalLabels(inst.graph));
    EXPECT_FALSE(heuristic.energy < best.energy);
    EXPECT_FALSE(start.energy < heuristic.energy);
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST(Simplification, ResultTopologyIsRecomputedAndConsistent)
{
  std::mt19937 rng(23);
  for (Connectivity c : kBoth)
  {
    for (int trial = 0; trial < 10; ++trial)
    {
      const GridDims dims{ 24, 22, 20 };
      const std::vector<float> image = smoothNoise(dims, rng);
      SimplificationParameters p;
      p.connectivity = c;
      p.shapeThreshold = 0.5;
      p.neighbourhoodThreshold = 0.47;
      p.kernelThreshold = 0.53;
      const SimplificationResult r =
        simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
      const BettiNumbers recomputed = computeBettiNumbers(r.label.data(), dims, c);
      EXPECT_EQ(recomputed, r.after);
      EXPECT_LE(r.after.total(), r.before.total());
      // Edits are exactly the difference to {I >= S}.
      for (size_t i = 0; i < image.size(); ++i)
        ASSERT_EQ(r.edit[i], int(r.label[i]) - int(image[i] >= 0.5));
      // The candidate map says the same; without it (the analysis' way: the
      // label from the classes, the edit from the label and the image) the
      // result is the same voxel for voxel.
      for (size_t i = 0; i < image.size(); ++i)
      {
        const auto code = static_cast<CandidateCode>(r.candidateMap[i]);
        ASSERT_EQ(isShape(code), r.label[i] != 0);
        ASSERT_EQ(editOf(code), r.edit[i]);
      }
      p.candidateMap = false;
      const SimplificationResult without =
        simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
      EXPECT_TRUE(without.candidateMap.empty());
      EXPECT_TRUE(std::equal(without.label.data(), without.label.data() + image.size(), r.label.data()));
      EXPECT_TRUE(std::equal(without.edit.data(), without.edit.data() + image.size(), r.edit.data()));
      EXPECT_EQ(without.geometricCost, r.geometricCost);
      EXPECT_EQ(without.voxelsCut, r.voxelsCut);
      EXPECT_EQ(without.voxelsFilled, r.voxelsFilled);
    }
  }
}

namespace
{
// The hip of Fig. 2.7: a solid block with two handles. A thin, long loop is
// cheap to cut (cutting it costs one thin cross-section, filling it a large
// membrane); a narrow hole through the thick block is cheap to fill (cutting
// it costs a slit through the block). The kernel seed is one bright voxel, so
// that the kernel grows into the whole block without taking either handle.
std::vector<float> hipImage(const GridDims& d)
{
  std::vector<float> img(d.voxelCount(), 0.f);
  auto set = [&](int64_t x, int64_t y, int64_t z, float v) { img[d.index(x, y, z)] = v; };
  // Body: a slab 30 x 14 x 6 at 0.8, with its kernel seed.
  for (int64_t z = 2; z < 8; ++z)
    for (int64_t y = 2; y < 16; ++y)
      for (int64_t x = 2; x < 32; ++x)
        set(x, y, z, 0.8f);
  set(17, 9, 4, 1.f);
  // Handle 1: a thin loop standing on the slab (1 voxel thick, 10 high),
  // slightly dim so cutting it is cheap.
  for (int64_t z = 8; z < 18; ++z)
    for (int64_t x : { 5, 13 })
      set(x, 8, z, 0.6f);
  for (int64_t x = 5; x <= 13; ++x)
    set(x, 8, 17, 0.6f);
  // Handle 2: a narrow hole (1 voxel) straight through the slab, whose
  // content is slightly below the threshold: cheap to fill.
  for (int64_t z = 2; z < 8; ++z)
    set(25, 9, z, 0.4f);
  return img;
}
} // namespace

TEST(Simplification, HipGlobalBeatsCutOnlyAndFillOnly)
{
  const GridDims dims{ 36, 20, 22 };
  const std::vector<float> image = hipImage(dims);
  SimplificationParameters p;
  p.shapeThreshold = 0.5;
  p.neighbourhoodThreshold = 0.0; // everything may be filled
  p.kernelThreshold = 0.95;       // only the seed voxel
  p.cost = GeometricCostType::IntensityDistance;
  std::map<SolverMode, SimplificationResult> results;
  for (SolverMode mode : { SolverMode::Global, SolverMode::CutOnly, SolverMode::FillOnly })
  {
    p.solver.mode = mode;
    results.emplace(mode, simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr));
  }
  const auto& global = results.at(SolverMode::Global);
  const auto& cut = results.at(SolverMode::CutOnly);
  const auto& fill = results.at(SolverMode::FillOnly);
  EXPECT_EQ(global.before.b1, 2);
  EXPECT_EQ(global.after.total(), 1);
  EXPECT_EQ(cut.after.total(), 1);
  EXPECT_EQ(fill.after.total(), 1);
  EXPECT_LT(global.geometricCost, cut.geometricCost);
  EXPECT_LT(global.geometricCost, fill.geometricCost);
  // The global solution cuts the loop and fills the hole.
  EXPECT_GT(global.voxelsCut, 0);
  EXPECT_GT(global.voxelsFilled, 0);
}

namespace
{
// Fig. 2.2: islands A (bottom) and C (top) with kernels, a small island B in
// between, and dim gaps A-B and B-C. Removing B is the cheapest single move
// that reduces the components, after which A and C cannot be joined: greedy
// ends with two components. Keeping B and filling both gaps gives one.
std::vector<float> chainImage(const GridDims& d)
{
  std::vector<float> img(d.voxelCount(), 0.f);
  auto box = [&](int64_t z0, int64_t z1, int64_t r, float v) {
    for (int64_t z = z0; z <= z1; ++z)
      for (int64_t y = 5 - r; y <= 5 + r; ++y)
        for (int64_t x = 5 - r; x <= 5 + r; ++x)
          img[d.index(x, y, z)] = v;
  };
  box(1, 6, 3, 1.0f);   // A
  box(7, 7, 1, 0.45f);  // gap A-B: fill of 9 voxels, cost 0.05 each
  box(8, 8, 0, 0.52f);  // B: one voxel, cost 0.02: the cheapest fix
  box(9, 9, 1, 0.45f);  // gap B-C
  box(10, 15, 3, 1.0f); // C
  return img;
}
} // namespace

TEST(Simplification, ChainGreedyIsSuboptimal)
{
  const GridDims dims{ 11, 11, 17 };
  const std::vector<float> image = chainImage(dims);
  SimplificationParameters p;
  p.shapeThreshold = 0.5;
  p.neighbourhoodThreshold = 0.4;
  p.kernelThreshold = 0.9;
  p.solver.mode = SolverMode::Greedy;
  const SimplificationResult greedy =
    simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
  p.solver.mode = SolverMode::Global;
  const SimplificationResult global =
    simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
  EXPECT_EQ(global.before.b0, 3);
  EXPECT_EQ(global.after.b0, 1);
  EXPECT_EQ(greedy.after.b0, 2);
  EXPECT_LT(global.after.total(), greedy.after.total());
}

// Where every piece is solved exactly, the global optimum is at least as good
// as each baseline's labelling of the same graph (they are feasible for it).
// Bridges off: bridge rounds carve different candidates after different
// solutions, and then the baselines no longer solve the same problem.
TEST(Simplification, GlobalNeverLosesToBaselines)
{
  std::mt19937 rng(31);
  int compared = 0;
  for (int trial = 0; trial < 24; ++trial)
  {
    const GridDims dims{ 20, 18, 16 };
    const std::vector<float> image = smoothNoise(dims, rng);
    SimplificationParameters p;
    p.shapeThreshold = 0.5;
    p.neighbourhoodThreshold = 0.47;
    p.kernelThreshold = 0.53;
    p.bridgeRounds = 0;
    p.solver.exactLimit = 24; // every piece exact on these sizes
    std::map<SolverMode, SimplificationResult> r;
    for (SolverMode m : { SolverMode::Global, SolverMode::CutOnly, SolverMode::FillOnly, SolverMode::Greedy })
    {
      p.solver.mode = m;
      r.emplace(m, simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr));
    }
    const SimplificationResult& g = r.at(SolverMode::Global);
    if (g.solver.heuristicPieces)
      continue;
    ++compared;
    for (SolverMode m : { SolverMode::CutOnly, SolverMode::FillOnly, SolverMode::Greedy })
    {
      const SimplificationResult& b = r.at(m);
      EXPECT_LE(g.after.total(), b.after.total()) << solverModeName(m);
      if (g.after.total() == b.after.total())
        EXPECT_LE(g.geometricCost, b.geometricCost + 1e-6) << solverModeName(m);
    }
  }
  EXPECT_GE(compared, 12); // of 24 (the others have a piece of more than 24 free nodes)
}

// Large pieces (local search): global is never worse than greedy, whose
// descent is the local search's first phase, nor than the unmodified shape.
// With bridges on, cut-only (which never carves bridges) still loses.
TEST(Simplification, GlobalNeverLosesToGreedyOnLargePieces)
{
  std::mt19937 rng(41);
  int heuristic = 0;
  for (int trial = 0; trial < 4; ++trial)
  {
    const GridDims dims{ 44, 40, 36 };
    const std::vector<float> image = smoothNoise(dims, rng);
    SimplificationParameters p;
    p.shapeThreshold = 0.5;
    p.neighbourhoodThreshold = 0.46;
    p.kernelThreshold = 0.54;
    p.bridgeRounds = 0;
    p.solver.timeLimitSeconds = 1e6;
    p.solver.mode = SolverMode::Global;
    const SimplificationResult g = simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
    p.solver.mode = SolverMode::Greedy;
    const SimplificationResult greedy = simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
    heuristic += g.solver.heuristicPieces > 0;
    EXPECT_LE(g.after.total(), greedy.after.total()) << "trial " << trial;
    if (g.after.total() == greedy.after.total())
      EXPECT_LE(g.geometricCost, greedy.geometricCost + 1e-6) << "trial " << trial;
    EXPECT_LE(g.after.total(), g.before.total());
    p.bridgeRounds = 2;
    p.solver.mode = SolverMode::Global;
    const SimplificationResult bridged = simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
    p.solver.mode = SolverMode::CutOnly;
    const SimplificationResult cut = simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
    EXPECT_LE(bridged.after.total(), g.after.total()) << "trial " << trial;
    EXPECT_LE(bridged.after.total(), cut.after.total()) << "trial " << trial;
  }
  EXPECT_GE(heuristic, 3); // the trials do reach the local search
}

// Two kernel blocks with, between them, a ring of fill voxels around a pillar
// of background. Adding the whole ring joins the blocks but opens a handle
// around the pillar (no gain); the bridge refinement adds one side only.
TEST(Simplification, BridgesJoinWithoutHandles)
{
  const GridDims dims{ 17, 17, 15 };
  std::vector<float> image(dims.voxelCount(), 0.1f);
  for (int64_t z = 0; z < dims.nz; ++z)
    for (int64_t y = 0; y < dims.ny; ++y)
      for (int64_t x = 0; x < dims.nx; ++x)
      {
        const double r = std::hypot(x - 8.0, y - 8.0);
        float& v = image[dims.index(x, y, z)];
        if ((z >= 1 && z <= 5) || (z >= 9 && z <= 13))
          v = (x >= 2 && x <= 14 && y >= 2 && y <= 14) ? 1.f : 0.1f;
        else if (z >= 6 && z <= 8 && r >= 2.5 && r <= 5.5)
          v = 0.45f;
      }
  SimplificationParameters p;
  p.shapeThreshold = 0.5;
  p.neighbourhoodThreshold = 0.4;
  p.kernelThreshold = 0.9;
  p.bridgeRounds = 0;
  const SimplificationResult plain =
    simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
  p.bridgeRounds = 2;
  const SimplificationResult bridged =
    simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
  EXPECT_EQ(plain.before.b0, 2);
  EXPECT_EQ(plain.after.b0 + plain.after.b1, 2); // joining would cost a handle
  EXPECT_EQ(bridged.after, (BettiNumbers{ 1, 0, 0, 1 }));
  EXPECT_GT(bridged.bridgeVoxels, 0);
  EXPECT_LT(bridged.voxelsFilled, plain.voxelsFilled + 30);
}

TEST(Simplification, MorphologicalCandidates)
{
  // A ring with a thin spur (removed by opening) next to a block with a
  // one-voxel notch through it (closed by closing).
  shapes::BinaryVolume v({ 30, 20, 12 });
  v.paint(shapes::torus(9.5, 9.5, 5.5, 6, 2.6));
  v.box(20, 3, 2, 27, 16, 9);
  v.box(23, 9, 2, 23, 9, 9, 0); // a thin tunnel: b1 + 1
  std::vector<float> image(v.voxels.begin(), v.voxels.end());
  SimplificationParameters p;
  p.method = CandidateMethod::Morphological;
  p.morphologicalRadius = 1.5;
  p.shapeThreshold = 0.5;
  const SimplificationResult r =
    simplifyTopology(image.data(), v.dims, kUnitSpacing, p, nullptr, nullptr, nullptr);
  EXPECT_EQ(r.before.b0, 2);
  EXPECT_EQ(r.before.b1, 2);
  EXPECT_LT(r.after.total(), r.before.total());
  EXPECT_EQ(r.after, computeBettiNumbers(r.label.data(), v.dims, p.connectivity));
}

TEST(Simplification, RejectsThresholdsOutOfOrder)
{
  const GridDims dims{ 6, 6, 6 };
  std::vector<float> image(dims.voxelCount(), 0.f);
  SimplificationParameters p;
  p.shapeThreshold = 0.5;
  p.neighbourhoodThreshold = 0.6;
  p.kernelThreshold = 0.7;
  EXPECT_THROW(simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr),
    std::invalid_argument);
  p.neighbourhoodThreshold = 0.4;
  p.kernelThreshold = 0.45;
  EXPECT_THROW(simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr),
    std::invalid_argument);
  p.method = CandidateMethod::Masks;
  EXPECT_THROW(simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr),
    std::invalid_argument);
}

TEST(HollowStemFill, TubeWithDarkCoreBecomesSolid)
{
  // A tube along z: wall at 100, core at 40, closed at both ends by caps at
  // 60 (above N = 50, below S = 80): the core is a void at N, open at S.
  const GridDims d{ 21, 21, 30 };
  std::vector<float> image(d.voxelCount(), 0.f);
  for (int64_t z = 2; z < 28; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        const double r = std::hypot(x - 10.0, y - 10.0);
        if (r <= 7.5)
          image[d.index(x, y, z)] = r > 4.5 ? 100.f : (z < 4 || z > 25 ? 60.f : 40.f);
      }
  const HollowFillResult r = findHollowFill(image.data(), d, 50, 80, Connectivity::TwentySix,
    ProgressRange(nullptr, 0, 1));
  EXPECT_EQ(r.voids, 1);
  std::vector<float> filled = image;
  for (int64_t i : r.voxels)
    filled[i] = 80.f;
  std::vector<uint8_t> shape(d.voxelCount());
  int64_t coreFilled = 0, core = 0;
  for (int64_t i = 0; i < d.voxelCount(); ++i)
  {
    shape[i] = filled[i] >= 80.f;
    if (image[i] == 40.f)
    {
      ++core;
      coreFilled += shape[i];
    }
  }
  EXPECT_EQ(coreFilled, core);
  EXPECT_EQ(computeBettiNumbers(shape.data(), d, Connectivity::TwentySix), (BettiNumbers{ 1, 0, 0, 1 }));
  // Only voxels below S were touched.
  for (int64_t i : r.voxels)
    EXPECT_LT(image[i], 80.f);
}

TEST(HollowStemFill, SolidShapeIsUnchanged)
{
  const GridDims d{ 16, 16, 16 };
  std::vector<float> image(d.voxelCount(), 0.f);
  for (int64_t z = 3; z < 13; ++z)
    for (int64_t y = 3; y < 13; ++y)
      for (int64_t x = 3; x < 13; ++x)
        image[d.index(x, y, z)] = (x + y + z) % 3 ? 100.f : 60.f;
  const HollowFillResult r = findHollowFill(image.data(), d, 50, 80, Connectivity::TwentySix,
    ProgressRange(nullptr, 0, 1));
  EXPECT_EQ(r.voids, 0);
  EXPECT_TRUE(r.voxels.empty());
}

TEST(HollowStemFill, CountsSeveralVoids)
{
  const GridDims d{ 40, 14, 14 };
  std::vector<float> image(d.voxelCount(), 0.f);
  for (int b = 0; b < 3; ++b)
    for (int64_t z = 2; z < 12; ++z)
      for (int64_t y = 2; y < 12; ++y)
        for (int64_t x = 2 + 12 * b; x < 12 + 12 * b; ++x)
        {
          const bool inside = x > 3 + 12 * b && x < 10 + 12 * b && y > 3 && y < 10 && z > 3 && z < 10;
          image[d.index(x, y, z)] = inside ? 10.f : 100.f;
        }
  const HollowFillResult r = findHollowFill(image.data(), d, 50, 80, Connectivity::TwentySix,
    ProgressRange(nullptr, 0, 1));
  EXPECT_EQ(r.voids, 3);
  EXPECT_EQ(r.voxels.size(), 3u * 6 * 6 * 6);
  EXPECT_THROW(findHollowFill(image.data(), d, 90, 80, Connectivity::TwentySix,
                 ProgressRange(nullptr, 0, 1)),
    std::invalid_argument);
}

// Automatic thresholds on non-integer data (a [0, 1] map): the same
// segmentations as on the 8-bit image spanning 0..255 it was scaled from, and
// the same again after any affine rescaling. Before, "mode + 3" was read in
// value units, which made N = S on [0, 1] data: no fills at all.
TEST(Histogram, AutomaticThresholdsAreScaleInvariant)
{
  std::mt19937 rng(4);
  const GridDims dims{ 40, 36, 30 };
  const std::vector<float> noise = smoothNoise(dims, rng);
  const auto [lo, hi] = std::minmax_element(noise.begin(), noise.end());
  std::vector<float> bytes(noise.size()), unit(noise.size()), affine(noise.size());
  for (size_t i = 0; i < noise.size(); ++i)
  {
    // Most voxels are dark background (the mode), the rest spread over 0..255.
    const float v = std::round(255.f * (noise[i] - *lo) / (*hi - *lo));
    bytes[i] = v < 100.f ? 12.f : v;
    if (noise[i] == *lo)
      bytes[i] = 0.f;
    unit[i] = bytes[i] / 255.f;
    affine[i] = 1000.f * unit[i] - 7.25f;
  }
  const Histogram integral(bytes.data(), dims.voxelCount()), fraction(unit.data(), dims.voxelCount()),
    shifted(affine.data(), dims.voxelCount());
  EXPECT_EQ(integral.level(), 1.0);
  EXPECT_NEAR(fraction.level(), 1.0 / 255.0, 1e-7);
  for (double s : { 120.0, 150.0, 180.0 })
  {
    const double ni = autoNeighbourhoodThreshold(integral, s), ki = autoKernelThreshold(integral, s);
    const double nf = autoNeighbourhoodThreshold(fraction, s / 255), kf = autoKernelThreshold(fraction, s / 255);
    const double sa = 1000 * (s / 255) - 7.25;
    const double na = autoNeighbourhoodThreshold(shifted, sa), ka = autoKernelThreshold(shifted, sa);
    ASSERT_LT(ni, s);
    EXPECT_LT(nf, s / 255) << "S = " << s;
    int64_t differentN = 0, differentK = 0;
    for (size_t i = 0; i < bytes.size(); ++i)
    {
      differentN += ((bytes[i] >= ni) != (unit[i] >= nf)) + ((bytes[i] >= ni) != (affine[i] >= na));
      differentK += ((bytes[i] >= ki) != (unit[i] >= kf)) + ((bytes[i] >= ki) != (affine[i] >= ka));
    }
    EXPECT_EQ(differentN, 0) << "S = " << s << ": N " << ni << " vs " << nf * 255;
    EXPECT_EQ(differentK, 0) << "S = " << s << ": K " << ki << " vs " << kf * 255;
  }
}

// The empty-kernel guard lives in core: with nothing protected the optimum
// would be the empty shape, which is no answer.
TEST(Simplification, RejectsAnEmptyKernel)
{
  const GridDims dims{ 12, 12, 12 };
  std::vector<float> image(dims.voxelCount(), 0.f);
  for (int64_t z = 3; z < 9; ++z)
    for (int64_t y = 3; y < 9; ++y)
      for (int64_t x = 3; x < 9; ++x)
        image[dims.index(x, y, z)] = 0.6f;
  SimplificationParameters p;
  p.shapeThreshold = 0.5;
  p.neighbourhoodThreshold = 0.4;
  p.kernelThreshold = 0.9; // above every value
  EXPECT_THROW(simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr),
    std::invalid_argument);
  p.method = CandidateMethod::Masks;
  const std::vector<uint8_t> nothing(image.size(), 0), everything(image.size(), 1);
  EXPECT_THROW(simplifyTopology(image.data(), dims, kUnitSpacing, p, nothing.data(), everything.data(), nullptr),
    std::invalid_argument);
  p.kernelThreshold = 0.55; // the box is its own kernel: fine
  p.method = CandidateMethod::Thresholds;
  EXPECT_EQ(simplifyTopology(image.data(), dims, kUnitSpacing, p, nullptr, nullptr, nullptr).after,
    (BettiNumbers{ 1, 0, 0, 1 }));
}

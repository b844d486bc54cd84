// Nested shape simplification (thesis ch. 4) against independent oracles:
// the constrained single-shape solve against brute force over proper
// labellings; the optimal search against exhaustive search over conflict-free
// labellings; outputs whose every shape's Betti numbers are recomputed here
// from the nesting index; and shapes in the spirit of Fig. 4.1, where
// independent per-shape simplification breaks nesting.
#include "AnalyticShapes.h"
#include "BettiNumbers.h"
#include "NestedSimplification.h"
#include "SimplificationCandidates.h"
#include "TopologicalSimplification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace toporoot;

namespace
{
const double kUnitSpacing[3] = { 1, 1, 1 };

// Bumpy noise: random Gaussian blobs plus uniform noise, values ~0..1; its
// level sets have islands, handles and cavities.
std::vector<float> noisyImage(const GridDims& d, unsigned seed, int blobs, double noise)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Blob
  {
    double x, y, z, r, a;
  };
  std::vector<Blob> list;
  for (int b = 0; b < blobs; ++b)
    list.push_back({ u(rng) * d.nx, u(rng) * d.ny, u(rng) * d.nz, 1.0 + 2.0 * u(rng), 0.5 + 0.5 * u(rng) });
  std::vector<float> image(static_cast<size_t>(d.voxelCount()));
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        double v = noise * u(rng);
        for (const Blob& b : list)
        {
          const double r2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) + (z - b.z) * (z - b.z);
          v += b.a * std::exp(-r2 / (2 * b.r * b.r));
        }
        image[d.index(x, y, z)] = static_cast<float>(v);
      }
  return image;
}

// Shape i of a nesting index (1-based), as a mask.
std::vector<uint8_t> shapeOf(const std::vector<uint16_t>& index, int i)
{
  std::vector<uint8_t> m(index.size());
  for (size_t v = 0; v < m.size(); ++v)
    m[v] = index[v] != 0 && index[v] <= i;
  return m;
}

// Every proper labelling of every shape that meets no conflict, by brute
// force: the least total energy (topology, then geometry).
Energy exhaustiveOptimum(const NestedLabellingProblem& problem)
{
  std::vector<int> shapeOf, candidateOf;
  for (size_t i = 0; i < problem.shapes.size(); ++i)
    for (int32_t c = 0; c < problem.shapes[i]->candidateCount(); ++c)
    {
      shapeOf.push_back(static_cast<int>(i));
      candidateOf.push_back(c);
    }
  const size_t m = shapeOf.size();
  Energy best{ INT64_MAX, 0 };
  for (uint64_t bits = 0; bits < (uint64_t(1) << m); ++bits)
  {
    std::vector<std::vector<uint8_t>> labels(problem.shapes.size());
    for (size_t i = 0; i < problem.shapes.size(); ++i)
      labels[i].assign(static_cast<size_t>(problem.shapes[i]->candidateCount()), 0);
    for (size_t k = 0; k < m; ++k)
      labels[shapeOf[k]][candidateOf[k]] = (bits >> k) & 1;
    bool ok = true;
    for (size_t i = 0; ok && i + 1 < problem.shapes.size(); ++i)
      for (const auto& [x, y] : problem.overlaps[i])
        ok = ok && !(labels[i][x] && !labels[i + 1][y]);
    Energy total;
    for (size_t i = 0; ok && i < problem.shapes.size(); ++i)
    {
      const TopologyGraph& g = problem.shapes[i]->graph();
      const std::vector<uint8_t> nodes = problem.shapes[i]->nodeLabels(labels[i]);
      ok = isProper(g, nodes);
      if (ok)
      {
        const Energy e = evaluateLabelling(g, nodes).energy;
        total.topology += e.topology;
        total.geometry += e.geometry;
      }
    }
    if (ok && total < best)
      best = total;
  }
  return best;
}

bool sameEnergy(const Energy& a, const Energy& b)
{
  return a.topology == b.topology && std::abs(a.geometry - b.geometry) <= 1e-9 * (1 + std::abs(a.geometry));
}

// Checks a search result independently: conflict-free, proper on every
// shape, and the energies it reports are those of its labels.
void expectValid(const NestedLabellingProblem& problem, const NestedSearchResult& r)
{
  ASSERT_EQ(r.labels.size(), problem.shapes.size());
  Energy total;
  for (size_t i = 0; i < problem.shapes.size(); ++i)
  {
    const TopologyGraph& g = problem.shapes[i]->graph();
    const std::vector<uint8_t> nodes = problem.shapes[i]->nodeLabels(r.labels[i]);
    ASSERT_TRUE(isProper(g, nodes)) << "shape " << i;
    const Energy e = evaluateLabelling(g, nodes).energy;
    EXPECT_TRUE(sameEnergy(e, r.shapeEnergy[i])) << "shape " << i;
    total.topology += e.topology;
    total.geometry += e.geometry;
    if (i + 1 < problem.shapes.size())
      for (const auto& [x, y] : problem.overlaps[i])
        EXPECT_FALSE(r.labels[i][x] && !r.labels[i + 1][y]) << "conflict between shapes " << i << ", " << i + 1;
  }
  EXPECT_TRUE(sameEnergy(total, r.energy));
}

// The single-shape problem of {image >= level}: kernel the brightest voxel,
// neighbourhood the whole grid, costs |I - level|.
ConstrainedLabelling levelSetProblem(
  const std::vector<float>& image, const GridDims& d, float level, const LabellingOptions& options)
{
  std::vector<uint8_t> shape(image.size()), seedMask(image.size()), all(image.size(), 1);
  int64_t brightest = 0;
  for (size_t v = 0; v < image.size(); ++v)
  {
    shape[v] = image[v] >= level;
    if (image[v] > image[brightest])
      brightest = static_cast<int64_t>(v);
  }
  seedMask[brightest] = 1;
  const std::vector<uint8_t> classes = inflationDeflationCandidates(
    image.data(), d, shape, seedMask, all, Connectivity::TwentySix, ProgressRange(nullptr, 0, 1));
  const GeometricCost cost(GeometricCostType::IntensityDistance, image.data(), d, kUnitSpacing, level);
  return ConstrainedLabelling(
    buildTopologyGraph(classes.data(), d, Connectivity::TwentySix, cost, ProgressRange(nullptr, 0, 1)), options,
    ProgressRange(nullptr, 0, 1));
}

NestedSimplificationParameters exactParameters()
{
  NestedSimplificationParameters p;
  p.bridgeRounds = 0; // L(∅, ∅) then comes from the exact solver alone
  p.cost = GeometricCostType::GradientMagnitude;
  return p;
}
} // namespace

// L_i(F0, F1) against brute force over every proper labelling that meets the
// constraints, on real candidate graphs with random constraints.
TEST(NestedSimplification, ConstrainedSolveEqualsBruteForce)
{
  const GridDims d{ 9, 9, 9 };
  int checked = 0, infeasible = 0;
  for (unsigned seed = 1; seed <= 40 && checked < 150; ++seed)
  {
    const std::vector<float> image = noisyImage(d, seed, 6, 0.35);
    const ConstrainedLabelling solver = levelSetProblem(image, d, 0.55, LabellingOptions{});
    const int m = solver.candidateCount();
    if (m < 3 || m > 16)
      continue;
    std::mt19937 rng(seed);
    for (int trial = 0; trial < 8; ++trial, ++checked)
    {
      std::vector<std::pair<int32_t, uint8_t>> constraints;
      for (int32_t c = 0; c < m; ++c)
        if (rng() % 4 == 0)
          constraints.push_back({ c, static_cast<uint8_t>(rng() % 2) });
      Energy best{ INT64_MAX, 0 };
      for (uint32_t bits = 0; bits < (1u << m); ++bits)
      {
        std::vector<uint8_t> labels(static_cast<size_t>(m));
        for (int c = 0; c < m; ++c)
          labels[c] = (bits >> c) & 1;
        bool meets = true;
        for (const auto& [c, l] : constraints)
          meets = meets && labels[c] == l;
        const std::vector<uint8_t> nodes = solver.nodeLabels(labels);
        if (!meets || !isProper(solver.graph(), nodes))
          continue;
        const Energy e = evaluateLabelling(solver.graph(), nodes).energy;
        if (e < best)
          best = e;
      }
      std::vector<uint8_t> labels;
      Energy energy;
      const bool feasible = solver.solve(constraints, searchBudget(LabellingOptions{}, ProgressRange(nullptr, 0, 1)), labels, energy);
      ASSERT_EQ(feasible, best.topology != INT64_MAX) << "seed " << seed << " trial " << trial;
      if (!feasible)
      {
        ++infeasible;
        continue;
      }
      for (const auto& [c, l] : constraints)
        ASSERT_EQ(labels[c], l);
      const std::vector<uint8_t> nodes = solver.nodeLabels(labels);
      ASSERT_TRUE(isProper(solver.graph(), nodes));
      EXPECT_TRUE(sameEnergy(evaluateLabelling(solver.graph(), nodes).energy, energy));
      EXPECT_TRUE(sameEnergy(energy, best)) << "seed " << seed << " trial " << trial << ": "
                                            << energy.topology << "/" << energy.geometry << " vs "
                                            << best.topology << "/" << best.geometry;
    }
  }
  EXPECT_GE(checked, 100);
  EXPECT_GT(infeasible, 0); // some random constraints contradict properness
}

// The warm-started re-optimisation of large pieces (every piece large here:
// exactLimit 0): the result is proper, meets the constraints, and its energy
// is what the whole graph says.
TEST(NestedSimplification, WarmStartedConstrainedSolveIsValid)
{
  const GridDims d{ 24, 24, 24 };
  int feasible = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    const std::vector<float> image = noisyImage(d, seed, 60, 0.5);
    LabellingOptions options;
    options.exactLimit = 0;
    const ConstrainedLabelling solver = levelSetProblem(image, d, 0.55, options);
    const int m = solver.candidateCount();
    ASSERT_GT(m, 20);
    std::mt19937 rng(seed);
    for (int trial = 0; trial < 10; ++trial)
    {
      std::vector<std::pair<int32_t, uint8_t>> constraints;
      for (int k = 0; k < 3; ++k)
        constraints.push_back({ static_cast<int32_t>(rng() % m), static_cast<uint8_t>(rng() % 2) });
      std::sort(constraints.begin(), constraints.end());
      constraints.erase(std::unique(constraints.begin(), constraints.end(),
        [](const auto& a, const auto& b) { return a.first == b.first; }), constraints.end());
      std::vector<uint8_t> labels;
      Energy energy;
      if (!solver.solve(constraints, searchBudget(options, ProgressRange(nullptr, 0, 1)), labels, energy,
            &solver.unconstrainedLabels()))
        continue;
      ++feasible;
      for (const auto& [c, l] : constraints)
        ASSERT_EQ(labels[c], l);
      const std::vector<uint8_t> nodes = solver.nodeLabels(labels);
      ASSERT_TRUE(isProper(solver.graph(), nodes));
      EXPECT_TRUE(sameEnergy(evaluateLabelling(solver.graph(), nodes).energy, energy));
    }
  }
  EXPECT_GE(feasible, 20);
}

// Small sequences (at most 12 candidates in all): the optimal search equals
// exhaustive search over conflict-free labellings (Proposition 4 with an
// exact black box), beam search with a wide beam equals it too, and every
// strategy returns a valid conflict-free labelling.
TEST(NestedSimplification, OptimalSearchEqualsExhaustiveSearch)
{
  const GridDims d{ 8, 8, 8 };
  int compared = 0, withConflicts = 0;
  for (unsigned seed = 1; seed <= 500; ++seed)
  {
    // Three nested masks: a level set of one image, united with one of a
    // second image, united with a lower level set of the first. Level sets
    // of a single image rarely conflict; these do now and then.
    const std::vector<float> first = noisyImage(d, seed, 5, 0.3);
    const std::vector<float> second = noisyImage(d, seed + 1000, 5, 0.3);
    std::vector<uint8_t> m1(first.size()), m2(first.size()), m3(first.size());
    for (size_t v = 0; v < first.size(); ++v)
    {
      m1[v] = first[v] >= 0.7f;
      m2[v] = m1[v] || second[v] >= 0.6f;
      m3[v] = m2[v] || first[v] >= 0.45f;
    }
    if (std::find(m1.begin(), m1.end(), 1) == m1.end())
      continue;
    const NestedShapes shapes = nestedShapesFromMasks({ m1.data(), m2.data(), m3.data() }, d, kUnitSpacing);
    NestedSimplificationParameters p = exactParameters();
    p.cost = GeometricCostType::Unit;
    const NestedCandidates c = computeNestedCandidates(shapes, p, nullptr, nullptr, ProgressRange(nullptr, 0, 1));
    if (c.candidates < 2 || c.candidates > 12)
      continue;
    ++compared;
    const Energy optimum = exhaustiveOptimum(c.problem);
    NestedSearchOptions o;
    o.strategy = NestedStrategy::Optimal;
    const NestedSearchResult optimal = searchNestedLabelling(c.problem, o, ProgressRange(nullptr, 0, 1));
    expectValid(c.problem, optimal);
    withConflicts += optimal.initialConflicts > 0;
    EXPECT_TRUE(sameEnergy(optimal.energy, optimum))
      << "seed " << seed << ": " << optimal.energy.topology << "/" << optimal.energy.geometry
      << " vs exhaustive " << optimum.topology << "/" << optimum.geometry;
    EXPECT_FALSE(optimal.timeLimitReached);
    EXPECT_FALSE(optimal.fellBackToPropagation);
    o.strategy = NestedStrategy::Beam;
    o.beamWidth = 1 << 12; // no state is ever dropped
    const NestedSearchResult wide = searchNestedLabelling(c.problem, o, ProgressRange(nullptr, 0, 1));
    expectValid(c.problem, wide);
    EXPECT_TRUE(sameEnergy(wide.energy, optimum)) << "seed " << seed;
    for (int width : { 1, 2 })
    {
      o.beamWidth = width;
      const NestedSearchResult beam = searchNestedLabelling(c.problem, o, ProgressRange(nullptr, 0, 1));
      expectValid(c.problem, beam);
      EXPECT_FALSE(beam.energy < optimum);
    }
    o.strategy = NestedStrategy::Propagation;
    const NestedSearchResult propagation = searchNestedLabelling(c.problem, o, ProgressRange(nullptr, 0, 1));
    expectValid(c.problem, propagation);
    EXPECT_FALSE(propagation.energy < optimum);
  }
  EXPECT_GE(compared, 100);
  EXPECT_GE(withConflicts, 4); // the cases must exercise the search, not just its start
  std::printf("compared %d sequences with exhaustive search, %d with conflicts\n", compared, withConflicts);
}

// Random sequences at a larger size, every strategy: each output shape's
// Betti numbers, recomputed here from the nesting index, are those reported;
// the shapes lie between the kernel and the neighbourhood; nothing is worse
// than the input.
TEST(NestedSimplification, RandomSequencesStayNestedAndSimplify)
{
  const GridDims d{ 20, 18, 16 };
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    const std::vector<float> image = noisyImage(d, 100 + seed, 25, 0.45);
    const NestedShapes shapes =
      nestedShapesFromLevels(image.data(), d, kUnitSpacing, { 0.5, 0.9, 0.7, 0.6 });
    int64_t before = 0;
    for (int i = 1; i <= 4; ++i)
      before += computeBettiNumbers(shapeOf(shapes.nestingIndex, i).data(), d, Connectivity::TwentySix).total();
    for (NestedStrategy strategy : { NestedStrategy::Beam, NestedStrategy::Propagation, NestedStrategy::Optimal })
    {
      NestedSimplificationParameters p;
      p.cost = defaultNestedCost(shapes);
      p.search.strategy = strategy;
      p.search.timeLimitSeconds = 20;
      const NestedSimplificationResult r = simplifyNestedShapes(shapes, p, nullptr, nullptr, nullptr);
      ASSERT_EQ(r.shapes.size(), 4u);
      int64_t after = 0;
      for (int i = 1; i <= 4; ++i)
      {
        const std::vector<uint8_t> out = shapeOf(r.nestingIndex, i);
        const BettiNumbers b = computeBettiNumbers(out.data(), d, Connectivity::TwentySix);
        EXPECT_EQ(b, r.shapes[i - 1].after) << nestedStrategyName(strategy) << " shape " << i;
        EXPECT_EQ(shapes.shape(i) == out, r.shapes[i - 1].voxelsCut + r.shapes[i - 1].voxelsFilled == 0);
        after += b.total();
      }
      EXPECT_LT(after, before) << nestedStrategyName(strategy) << " seed " << seed;
      EXPECT_EQ(after, r.search.energy.topology);
      // Nesting constrains the labelling: never simpler than L(∅, ∅).
      EXPECT_GE(after, r.search.unconstrainedEnergy.topology);
    }
  }
}

// The single-shape solver's baselines as the black box: cuts only (fills stay
// out) or fills only (cuts stay in); the output still checks out.
TEST(NestedSimplification, CutOnlyAndFillOnlyBlackBoxes)
{
  const GridDims d{ 20, 18, 16 };
  const std::vector<float> image = noisyImage(d, 201, 25, 0.45);
  const NestedShapes shapes = nestedShapesFromLevels(image.data(), d, kUnitSpacing, { 0.5, 0.7, 0.6 });
  for (SolverMode mode : { SolverMode::CutOnly, SolverMode::FillOnly })
  {
    NestedSimplificationParameters p;
    p.cost = defaultNestedCost(shapes);
    p.solver.mode = mode;
    const NestedSimplificationResult r = simplifyNestedShapes(shapes, p, nullptr, nullptr, nullptr);
    for (int i = 1; i <= 3; ++i)
    {
      const std::vector<uint8_t> out = shapeOf(r.nestingIndex, i);
      const std::vector<uint8_t> in = shapes.shape(i);
      EXPECT_EQ(computeBettiNumbers(out.data(), d, Connectivity::TwentySix), r.shapes[i - 1].after);
      for (size_t v = 0; v < out.size(); ++v)
        ASSERT_TRUE(mode == SolverMode::CutOnly ? out[v] <= in[v] : out[v] >= in[v]) << solverModeName(mode);
    }
  }
}

// One shape: the nested filter is the single-shape filter.
TEST(NestedSimplification, SingleShapeEqualsSingleShapeSimplification)
{
  const GridDims d{ 24, 22, 20 };
  const std::vector<float> image = noisyImage(d, 7, 30, 0.4);
  SimplificationParameters sp;
  sp.method = CandidateMethod::Thresholds;
  sp.neighbourhoodThreshold = 0.4;
  sp.shapeThreshold = 0.6;
  sp.kernelThreshold = 0.9;
  sp.cost = GeometricCostType::IntensityDistance;
  const SimplificationResult single = simplifyTopology(image.data(), d, kUnitSpacing, sp, nullptr, nullptr, nullptr);
  ASSERT_GT(single.before.total(), single.after.total());

  std::vector<uint8_t> kernel(image.size()), neighbourhood(image.size());
  for (size_t v = 0; v < image.size(); ++v)
  {
    kernel[v] = image[v] >= 0.9f;
    neighbourhood[v] = image[v] >= 0.4f;
  }
  const NestedShapes shapes = nestedShapesFromLevels(image.data(), d, kUnitSpacing, { 0.6 });
  NestedSimplificationParameters p;
  p.cost = GeometricCostType::IntensityDistance;
  const NestedSimplificationResult nested = simplifyNestedShapes(shapes, p, kernel.data(), neighbourhood.data(), nullptr);
  EXPECT_EQ(shapeOf(nested.nestingIndex, 1), single.label);
  EXPECT_EQ(nested.shapes[0].after, single.after);
  EXPECT_EQ(nested.shapes[0].before, single.before);
  EXPECT_NEAR(nested.geometricCost, single.geometricCost, 1e-9 * (1 + single.geometricCost));
  EXPECT_EQ(nested.search.initialConflicts, 0);
}

namespace
{
// A ring around the z axis through the grid centre: tube radius r(angle).
std::vector<uint8_t> ring(const GridDims& d, double major, const std::function<double(double)>& tube)
{
  std::vector<uint8_t> m(static_cast<size_t>(d.voxelCount()));
  const double cx = (d.nx - 1) / 2.0, cy = (d.ny - 1) / 2.0, cz = (d.nz - 1) / 2.0;
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        const double a = std::atan2(y - cy, x - cx);
        const double rho = std::hypot(x - cx, y - cy) - major;
        m[d.index(x, y, z)] = std::hypot(rho, z - cz) <= tube(a);
      }
  return m;
}

// Voxels of `inner` outside `outer`.
int64_t outside(const std::vector<uint8_t>& inner, const std::vector<uint8_t>& outer)
{
  int64_t n = 0;
  for (size_t v = 0; v < inner.size(); ++v)
    n += inner[v] && !outer[v];
  return n;
}

// Each mask simplified alone, as the single-shape filter does it: kernel one
// deepest voxel, neighbourhood the whole grid, signed distance as the order,
// unit costs.
std::vector<std::vector<uint8_t>> independently(const std::vector<std::vector<uint8_t>>& masks, const GridDims& d)
{
  std::vector<std::vector<uint8_t>> out;
  for (const std::vector<uint8_t>& m : masks)
  {
    const NestedShapes one = nestedShapesFromMasks({ m.data() }, d, kUnitSpacing);
    NestedSimplificationParameters p;
    const NestedSimplificationResult r = simplifyNestedShapes(one, p, nullptr, nullptr, nullptr);
    EXPECT_EQ(r.shapes[0].after.total(), 1);
    out.push_back(shapeOf(r.nestingIndex, 1));
  }
  return out;
}

void expectNestedAndSimple(const std::vector<std::vector<uint8_t>>& masks, const GridDims& d)
{
  std::vector<const uint8_t*> pointers;
  for (const auto& m : masks)
    pointers.push_back(m.data());
  const NestedShapes shapes = nestedShapesFromMasks(pointers, d, kUnitSpacing);
  for (NestedStrategy strategy : { NestedStrategy::Beam, NestedStrategy::Propagation, NestedStrategy::Optimal })
  {
    NestedSimplificationParameters p;
    p.search.strategy = strategy;
    const NestedSimplificationResult r = simplifyNestedShapes(shapes, p, nullptr, nullptr, nullptr);
    for (size_t i = 1; i <= masks.size(); ++i)
    {
      const std::vector<uint8_t> out = shapeOf(r.nestingIndex, static_cast<int>(i));
      const BettiNumbers b = computeBettiNumbers(out.data(), d, Connectivity::TwentySix);
      EXPECT_EQ(b.b0, 1) << nestedStrategyName(strategy) << " shape " << i;
      EXPECT_EQ(b.b1, 0) << nestedStrategyName(strategy) << " shape " << i;
      EXPECT_EQ(b.b2, 0) << nestedStrategyName(strategy) << " shape " << i;
    }
  }
}
} // namespace

// Fig. 4.1 (left): a handle whose cheapest cut lies at different places in the
// two shapes. Alone, each is cut at its own thin spot, so the inner result
// pokes out of the outer one; nested, they are cut consistently.
TEST(NestedSimplification, HandleCutAtDifferentPlacesStaysNested)
{
  const GridDims d{ 30, 30, 9 };
  const double pi = std::acos(-1.0);
  auto dip = [](double a, double at, double depth) {
    double delta = std::abs(std::remainder(a - at, 2 * std::acos(-1.0)));
    return delta < 0.35 ? depth : 0.0;
  };
  const std::vector<uint8_t> inner = ring(d, 9, [&](double a) { return 2.0 - dip(a, 0, 1.4); });
  const std::vector<uint8_t> outer = ring(d, 9, [&](double a) { return 3.2 - dip(a, pi, 1.2); });
  ASSERT_EQ(outside(inner, outer), 0);
  ASSERT_EQ(computeBettiNumbers(inner.data(), d, Connectivity::TwentySix).b1, 1);
  ASSERT_EQ(computeBettiNumbers(outer.data(), d, Connectivity::TwentySix).b1, 1);
  const auto alone = independently({ inner, outer }, d);
  EXPECT_GT(outside(alone[0], alone[1]), 0); // independent simplification breaks nesting
  expectNestedAndSimple({ inner, outer }, d);
}

// Fig. 4.1 (right), islands: the inner shape's cheapest repair bridges two
// islands across a gap the outer shape does not cover (the outer shape joins
// them far away instead), so alone its bridge lies outside the outer result.
TEST(NestedSimplification, IslandBridgedOutsideTheNextShapeStaysNested)
{
  const GridDims d{ 30, 16, 12 };
  shapes::BinaryVolume innerV(d), outerV(d);
  innerV.box(3, 5, 4, 13, 10, 8);   // island A
  innerV.box(15, 5, 4, 25, 10, 8);  // island B, one voxel of gap at x = 14
  outerV.voxels = innerV.voxels;
  outerV.box(3, 12, 5, 25, 13, 6);  // a bar joining A and B ...
  outerV.box(3, 10, 5, 4, 12, 6);   // ... through two posts
  outerV.box(24, 10, 5, 25, 12, 6);
  const std::vector<uint8_t>& inner = innerV.voxels;
  const std::vector<uint8_t>& outer = outerV.voxels;
  ASSERT_EQ(outside(inner, outer), 0);
  ASSERT_EQ(computeBettiNumbers(inner.data(), d, Connectivity::TwentySix).b0, 2);
  ASSERT_EQ(computeBettiNumbers(outer.data(), d, Connectivity::TwentySix).total(), 1);
  const auto alone = independently({ inner, outer }, d);
  EXPECT_GT(outside(alone[0], alone[1]), 0);
  expectNestedAndSimple({ inner, outer }, d);
}

// The same two situations in 2D (a grid one voxel thick: the shapes are
// unions of closed squares, 8-connected, the background 4-connected).
TEST(NestedSimplification, TwoDimensionalCasesStayNested)
{
  {
    const GridDims d{ 40, 40, 1 };
    const double pi = std::acos(-1.0);
    auto annulus = [&](double inner, double outer, double thinAt, double thinOuter) {
      std::vector<uint8_t> m(static_cast<size_t>(d.voxelCount()));
      for (int64_t y = 0; y < d.ny; ++y)
        for (int64_t x = 0; x < d.nx; ++x)
        {
          const double a = std::atan2(y - 19.5, x - 19.5), r = std::hypot(x - 19.5, y - 19.5);
          const bool thin = std::abs(std::remainder(a - thinAt, 2 * pi)) < 0.3;
          m[d.index(x, y, 0)] = r >= inner && r <= (thin ? thinOuter : outer);
        }
      return m;
    };
    // A ring with a narrow spot at angle 0 inside a thicker ring narrow at pi.
    const std::vector<uint8_t> inner = annulus(7, 13, 0, 8);
    const std::vector<uint8_t> outer = annulus(6, 16, pi, 13.5);
    ASSERT_EQ(outside(inner, outer), 0);
    ASSERT_EQ(computeBettiNumbers(inner.data(), d, Connectivity::TwentySix).b1, 1);
    const auto alone = independently({ inner, outer }, d);
    EXPECT_GT(outside(alone[0], alone[1]), 0);
    expectNestedAndSimple({ inner, outer }, d);
  }
  {
    const GridDims d{ 30, 16, 1 };
    shapes::BinaryVolume innerV(d), outerV(d);
    innerV.box(3, 5, 0, 13, 10, 0);
    innerV.box(15, 5, 0, 25, 10, 0);
    outerV.voxels = innerV.voxels;
    outerV.box(3, 12, 0, 25, 13, 0);
    outerV.box(3, 10, 0, 4, 12, 0);
    outerV.box(24, 10, 0, 25, 12, 0);
    ASSERT_EQ(computeBettiNumbers(innerV.data(), d, Connectivity::TwentySix).b0, 2);
    const auto alone = independently({ innerV.voxels, outerV.voxels }, d);
    EXPECT_GT(outside(alone[0], alone[1]), 0);
    expectNestedAndSimple({ innerV.voxels, outerV.voxels }, d);
  }
}

TEST(NestedSimplification, BadInputIsRefusedWithAReason)
{
  const GridDims d{ 6, 6, 6 };
  std::vector<uint8_t> a(216, 0), b(216, 0), empty(216, 0);
  a[d.index(2, 2, 2)] = 1;
  b[d.index(3, 3, 3)] = 1;
  try
  {
    nestedShapesFromMasks({ a.data(), b.data() }, d, kUnitSpacing);
    FAIL() << "non-nested masks accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("(2, 2, 2)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mask 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mask 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(nestedShapesFromMasks({ empty.data(), b.data() }, d, kUnitSpacing), std::invalid_argument);
  EXPECT_THROW(nestedShapesFromMasks({}, d, kUnitSpacing), std::invalid_argument);

  std::vector<float> image(216, 0.0f);
  image[d.index(2, 2, 2)] = 1.0f;
  EXPECT_THROW(nestedShapesFromLevels(image.data(), d, kUnitSpacing, { 2.0, 0.5 }), std::invalid_argument); // empty innermost
  EXPECT_THROW(nestedShapesFromLevels(image.data(), d, kUnitSpacing, { 0.5, 0.5 }), std::invalid_argument); // repeated
  EXPECT_THROW(nestedShapesFromLevels(image.data(), d, kUnitSpacing, { std::nan("") }), std::invalid_argument);
  std::vector<double> many(kMaxNestedShapes + 1);
  for (size_t i = 0; i < many.size(); ++i)
    many[i] = -double(i);
  EXPECT_THROW(nestedShapesFromLevels(image.data(), d, kUnitSpacing, many), std::invalid_argument);
  std::vector<float> withNaN = image;
  withNaN[5] = std::nanf("");
  EXPECT_THROW(nestedShapesFromLevels(withNaN.data(), d, kUnitSpacing, { 0.5 }), std::invalid_argument);

  std::vector<uint16_t> index(216, 0);
  EXPECT_THROW(nestedShapesFromIndex(index, d, kUnitSpacing), std::invalid_argument); // all empty
  index[d.index(2, 2, 2)] = 1;
  index[d.index(3, 2, 2)] = 3;
  EXPECT_THROW(nestedShapesFromIndex(index, d, kUnitSpacing, 2), std::invalid_argument);
  EXPECT_THROW(nestedShapesFromIndex(index, d, kUnitSpacing, kMaxNestedShapes + 1), std::invalid_argument);
  const NestedShapes ok = nestedShapesFromIndex(index, d, kUnitSpacing);
  EXPECT_EQ(ok.shapeCount, 3);

  // A kernel outside shape 1, a neighbourhood that does not hold shape n.
  std::vector<uint8_t> kernel(216, 0), neighbourhood(216, 0);
  kernel[d.index(4, 4, 4)] = 1;
  NestedSimplificationParameters p;
  EXPECT_THROW(simplifyNestedShapes(ok, p, kernel.data(), nullptr, nullptr), std::invalid_argument);
  neighbourhood[d.index(2, 2, 2)] = 1;
  EXPECT_THROW(simplifyNestedShapes(ok, p, nullptr, neighbourhood.data(), nullptr), std::invalid_argument);
  EXPECT_THROW(simplifyNestedShapes(ok, p, empty.data(), nullptr, nullptr), std::invalid_argument);
}

TEST(NestedSimplification, AbortIsHonoured)
{
  struct AbortAtOnce : ProgressSink
  {
    void update(double) override {}
    bool abortRequested() override { return true; }
  } sink;
  const GridDims d{ 12, 12, 12 };
  const std::vector<float> image = noisyImage(d, 3, 10, 0.3);
  const NestedShapes shapes = nestedShapesFromLevels(image.data(), d, kUnitSpacing, { 0.7, 0.5 });
  EXPECT_THROW(simplifyNestedShapes(shapes, NestedSimplificationParameters{}, nullptr, nullptr, &sink), Aborted);
}

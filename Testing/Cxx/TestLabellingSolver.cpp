// The labelling solver's units on graphs built by hand: flip evaluation at
// hub nodes of any degree, the local search's promise never to end worse than
// its start, and an exhaustive search that honours the time limit and abort.
#include "BlockDecomposition.h"
#include "ExactSolver.h"
#include "LabellingSolver.h"
#include "PieceState.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace toporoot;

namespace
{
// A node-graph under construction (adjacency lists, then compressed rows).
struct GraphBuilder
{
  TopologyGraph g;
  std::vector<std::set<int32_t>> links;

  int32_t add(VoxelClass type, int64_t euler, double cost = 1.0)
  {
    g.type.push_back(type);
    g.euler.push_back(euler);
    g.cost.push_back(cost);
    links.emplace_back();
    return g.nodeCount() - 1;
  }
  void link(int32_t a, int32_t b)
  {
    links[a].insert(b);
    links[b].insert(a);
  }
  TopologyGraph build()
  {
    g.offsets.assign(1, 0);
    for (const auto& l : links)
    {
      g.adjacency.insert(g.adjacency.end(), l.begin(), l.end());
      g.offsets.push_back(static_cast<int64_t>(g.adjacency.size()));
    }
    return std::move(g);
  }
};

// One fill touching 65 cuts that each hang off a kernel of their own, and 10
// more cuts on the 65th kernel. Its Euler characteristic (-130) makes adding
// it join the 65 components at the price of 66 handles: 2 worse. Any
// labelling with the fill at 0 keeps the start's topology 65 (the cuts are
// leaves of both graphs and have euler 0); the fill at 1 forces every cut to
// 1 and gives 67. So the optimum is the start: 65, geometric cost 0.
TopologyGraph hubGraph(int kernels, int extraCutsOnLast)
{
  GraphBuilder b;
  const int32_t outside = b.add(VoxelClass::Neighbourhood, 0);
  const int32_t fill = b.add(VoxelClass::Fill, -130);
  b.link(fill, outside);
  int32_t last = -1;
  for (int i = 0; i < kernels; ++i)
  {
    last = b.add(VoxelClass::Kernel, 1);
    const int32_t cut = b.add(VoxelClass::Cut, 0);
    b.link(cut, last);
    b.link(cut, fill);
    b.link(cut, outside);
  }
  for (int j = 0; j < extraCutsOnLast; ++j)
  {
    const int32_t cut = b.add(VoxelClass::Cut, 0);
    b.link(cut, last);
    b.link(cut, fill);
    b.link(cut, outside);
  }
  TopologyGraph g = b.build();
  g.outsideNode = outside;
  return g;
}
} // namespace

// The review's reproduction: before the fix the flip evaluation remembered at
// most 64 neighbouring components, counted the 65th kernel's component once
// per extra cut, predicted a gain for adding the fill, and the descent flipped
// it back and forth until the time limit (ending at 65 or 67).
TEST(LabellingSolver, HubOfManyComponentsIsNotMisjudged)
{
  const TopologyGraph g = hubGraph(65, 10);
  const LabellingResult start = evaluateLabelling(g, originalLabels(g));
  ASSERT_EQ(start.energy.topology, 65);
  for (SolverMode mode : { SolverMode::Global, SolverMode::Greedy })
  {
    LabellingOptions options;
    options.mode = mode;
    options.exactLimit = 0;
    options.timeLimitSeconds = 20;
    const LabellingResult r = solveLabelling(g, options, ProgressRange(nullptr, 0, 1));
    EXPECT_EQ(r.energy.topology, 65) << solverModeName(mode);
    EXPECT_NEAR(r.energy.geometry, 0.0, 1e-12) << solverModeName(mode);
    EXPECT_FALSE(r.statistics.timeLimitReached) << solverModeName(mode);
    EXPECT_EQ(r.statistics.heuristicFreeNodes, 76) << solverModeName(mode);
  }
}

namespace
{
// A random piece with hubs: free nodes of mixed classes and Euler
// characteristics, fixed groups of both labels, a few hub free nodes linked
// to hundreds of fixed groups and free nodes (on real CT one kernel touches
// hundreds of cuts), and sparse links elsewhere.
Piece randomHubPiece(std::mt19937& rng, int freeNodes, int ones, int zeros, int hubs, int hubDegree)
{
  PieceBuilder b(freeNodes);
  std::uniform_int_distribution<int> rank(1, 3), euler(-3, 2), anyFree(0, freeNodes - 1);
  std::uniform_real_distribution<double> cost(0.1, 5.0);
  for (int i = 0; i < freeNodes; ++i)
  {
    const uint8_t r = static_cast<uint8_t>(rank(rng));
    b.setNode(i, i, r == 3 ? 1 : 0, r, euler(rng), cost(rng));
  }
  std::set<std::pair<int, int>> freeLinks;
  auto linkFree = [&](int i, int j) {
    if (i != j && freeLinks.insert({ std::min(i, j), std::max(i, j) }).second)
    {
      b.linkFree(i, j);
      b.linkFree(j, i);
    }
  };
  auto linkFixed = [&](int i) {
    const int group = static_cast<int>(rng() % (ones + zeros));
    b.linkFixed(i, group, group < ones ? 1 : 0);
  };
  for (int h = 0; h < hubs; ++h)
    for (int k = 0; k < hubDegree; ++k)
      (k % 3 == 0) ? linkFree(h, anyFree(rng)) : linkFixed(h);
  for (int i = hubs; i < freeNodes; ++i)
  {
    for (int k = 0; k < 2; ++k)
      linkFree(i, anyFree(rng));
    linkFixed(i);
  }
  return b.build();
}
} // namespace

// The predicted energy change of every single flip equals the change of the
// piece's energy recomputed from scratch, on random labellings of pieces with
// hubs of degree far above 64 (proper or not: the formula holds for any).
TEST(LabellingSolver, FlipDeltaEqualsReevaluationAtHubs)
{
  std::mt19937 rng(3);
  int64_t checked = 0, hubChecks = 0, maxDegree = 0;
  UnionFind uf;
  for (int trial = 0; trial < 12; ++trial)
  {
    const Piece p = randomHubPiece(rng, 300, 120, 120, 4, 600 + 100 * trial);
    std::vector<int> degree(p.vertexCount(), 0);
    for (const auto& [a, c] : p.freeEdges)
      ++degree[a], ++degree[c];
    for (const auto& e : p.oneEdges)
      ++degree[e.first];
    for (const auto& e : p.zeroEdges)
      ++degree[e.first];
    maxDegree = std::max<int64_t>(maxDegree, *std::max_element(degree.begin(), degree.end()));
    for (int round = 0; round < 6; ++round)
    {
      // Labellings from sparse to dense, so that hubs meet many components of either label.
      const double density = (round + 0.5) / 6.0;
      std::vector<uint8_t> labels(p.size());
      for (auto& l : labels)
        l = std::bernoulli_distribution(density)(rng);
      PieceState state(p, labels);
      const Energy current = p.evaluate(labels, uf);
      ASSERT_EQ(state.energy().topology, current.topology);
      for (int v = 0; v < p.size(); ++v)
      {
        std::vector<uint8_t> flipped = labels;
        flipped[v] = !flipped[v];
        const Energy after = p.evaluate(flipped, uf);
        const Energy delta = state.flipDelta(v);
        ASSERT_EQ(delta.topology, after.topology - current.topology)
          << "trial " << trial << " node " << v << " degree " << degree[v];
        ASSERT_NEAR(delta.geometry, after.geometry - current.geometry, 1e-9);
        ++checked;
        hubChecks += degree[v] > 200;
      }
    }
  }
  EXPECT_EQ(checked, 12 * 6 * 300);
  EXPECT_EQ(hubChecks, 12 * 6 * 4);
  EXPECT_GE(maxDegree, 400); // distinct neighbours (fixed groups are merged per piece)
}

// Block counts against their definition: removing v splits its component
// into blocks(v) parts (brute force by deleting each vertex in turn).
TEST(LabellingSolver, BlockCountsEqualComponentsLeftByRemoval)
{
  std::mt19937 rng(8);
  for (int trial = 0; trial < 40; ++trial)
  {
    const int n = 10 + static_cast<int>(rng() % 40);
    std::vector<std::set<int32_t>> links(n);
    const int edges = static_cast<int>(rng() % (2 * n));
    for (int e = 0; e < edges; ++e)
    {
      const int32_t a = static_cast<int32_t>(rng() % n), c = static_cast<int32_t>(rng() % n);
      if (a != c)
      {
        links[a].insert(c);
        links[c].insert(a);
      }
    }
    std::vector<int64_t> offsets(1, 0);
    std::vector<int32_t> adjacency;
    for (const auto& l : links)
    {
      adjacency.insert(adjacency.end(), l.begin(), l.end());
      offsets.push_back(static_cast<int64_t>(adjacency.size()));
    }
    BlockDecomposition blocks;
    int64_t blockEdges = 0;
    blocks.compute(n, offsets.data(), adjacency.data(), [](int32_t, int32_t) { return true; },
      [&](const BlockDecomposition::Edge* first, const BlockDecomposition::Edge* last) {
        blockEdges += last - first;
      });
    EXPECT_EQ(blockEdges, static_cast<int64_t>(adjacency.size() / 2)); // every edge in one block
    auto componentsWithout = [&](int32_t removed) {
      UnionFind uf(n);
      int count = n - (removed >= 0 ? 1 : 0);
      for (int32_t a = 0; a < n; ++a)
        for (int32_t c : links[a])
          if (a < c && a != removed && c != removed && uf.unite(a, c))
            --count;
      return count;
    };
    const int whole = componentsWithout(-1);
    EXPECT_EQ(blocks.components, whole);
    for (int32_t v = 0; v < n; ++v)
    {
      const int parts = componentsWithout(v) - (whole - 1); // v's component after removal
      ASSERT_EQ(blocks.blocks[v], links[v].empty() ? 0 : parts) << "trial " << trial << " vertex " << v;
    }
  }
}

namespace
{
// 28 cuts in a chain on one kernel: one piece, no properness constraint,
// 2^28 leaves for the exhaustive search (minutes).
TopologyGraph wideChain(int cuts)
{
  GraphBuilder b;
  const int32_t outside = b.add(VoxelClass::Neighbourhood, 0);
  const int32_t kernel = b.add(VoxelClass::Kernel, 1);
  int32_t previous = -1;
  for (int i = 0; i < cuts; ++i)
  {
    const int32_t cut = b.add(VoxelClass::Cut, i % 4 == 0 ? 1 : 0, 1.0 + i);
    b.link(cut, kernel);
    b.link(cut, outside);
    if (previous >= 0)
      b.link(cut, previous);
    previous = cut;
  }
  TopologyGraph g = b.build();
  g.outsideNode = outside;
  return g;
}

class AbortAfter : public ProgressSink
{
public:
  explicit AbortAfter(int calls)
    : Left(calls)
  {
  }
  void update(double) override {}
  bool abortRequested() override { return --this->Left < 0; }

private:
  int Left;
};
} // namespace

TEST(LabellingSolver, ExhaustiveSearchStopsAtTheTimeLimit)
{
  const TopologyGraph g = wideChain(28);
  LabellingOptions options;
  options.exactLimit = 30;
  options.timeLimitSeconds = 0.2;
  const LabellingResult r = solveLabelling(g, options, ProgressRange(nullptr, 0, 1));
  EXPECT_TRUE(r.statistics.timeLimitReached);
  EXPECT_EQ(r.statistics.heuristicPieces, 1);
  EXPECT_EQ(r.statistics.exactPieces, 0);
  const LabellingResult start = evaluateLabelling(g, originalLabels(g));
  EXPECT_FALSE(start.energy < r.energy);
}

TEST(LabellingSolver, ExhaustiveSearchHonoursAbort)
{
  const TopologyGraph g = wideChain(28);
  LabellingOptions options;
  options.exactLimit = 30;
  options.timeLimitSeconds = 1e6;
  AbortAfter sink(3); // past the first progress reports, inside the search
  EXPECT_THROW(solveLabelling(g, options, ProgressRange(&sink, 0, 1)), Aborted);
}

// The exhaustive search against brute force on random pieces: every proper
// labelling is a leaf (the same count), and the one returned has the least
// energy of them all, as evaluated in full. The search keeps its topology as
// it goes and evaluates in full only the leaves that can still win.
TEST(LabellingSolver, ExhaustiveSearchEqualsBruteForce)
{
  std::mt19937 rng(31);
  int withHandles = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 12);
    PieceBuilder b(n);
    for (int i = 0; i < n; ++i)
      b.setNode(i, i, static_cast<uint8_t>(rng() % 2), static_cast<uint8_t>(rng() % 4),
        static_cast<int64_t>(rng() % 5) - 2, 0.25 * static_cast<double>(rng() % 8));
    std::set<std::pair<int, int>> edges;
    for (int k = 0; k < 2 * n; ++k)
    {
      const int i = static_cast<int>(rng() % n), j = static_cast<int>(rng() % n);
      if (i != j && edges.insert({ std::min(i, j), std::max(i, j) }).second)
      {
        b.linkFree(i, j);
        b.linkFree(j, i);
      }
    }
    for (int k = 0; k < n; ++k)
      b.linkFixed(static_cast<int>(rng() % n), static_cast<int64_t>(rng() % 3), static_cast<uint8_t>(rng() % 2));
    if (rng() % 4 == 0)
      b.force(static_cast<int>(rng() % n), static_cast<uint8_t>(rng() % 2));
    const Piece p = b.build();
    const ExactSearchResult r = solveExactly(p, SearchBudget{});
    ASSERT_TRUE(r.complete);
    int64_t proper = 0;
    Energy best;
    bool any = false;
    UnionFind uf;
    std::vector<uint8_t> l(static_cast<size_t>(n));
    for (uint32_t bits = 0; bits < (1u << n); ++bits)
    {
      bool allowed = true;
      for (int i = 0; i < n; ++i)
      {
        l[static_cast<size_t>(i)] = (bits >> i) & 1u;
        allowed = allowed && (p.forced.empty() || p.forced[i] < 0 || p.forced[i] == l[static_cast<size_t>(i)]);
      }
      if (!allowed || !p.proper(l))
        continue;
      ++proper;
      const Energy e = p.evaluate(l, uf);
      if (!any || e < best)
        best = e, any = true;
      withHandles += e.topology > 4;
    }
    EXPECT_EQ(r.leaves, proper) << "trial " << trial;
    ASSERT_EQ(r.labels.empty(), !any) << "trial " << trial;
    if (!any)
      continue;
    EXPECT_TRUE(p.proper(r.labels));
    const Energy found = p.evaluate(r.labels, uf);
    EXPECT_EQ(found.topology, best.topology) << "trial " << trial;
    EXPECT_FALSE(best < found) << "trial " << trial;
  }
  EXPECT_GT(withHandles, 100); // the pieces are not all trivial
}

// Corrections by hand on hierarchies built in code, where the right answer
// of each edit follows from the construction; a property test on random
// trees of hundreds of roots; the edits file and the sample fingerprint.
#include "HierarchyEdits.h"
#include "HierarchyEditsFile.h"
#include "SampleFingerprint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

using namespace toporoot;

namespace
{
// A hierarchy written down root by root: a root starts at a point of its
// parent and runs straight, one unit per step.
struct Tree
{
  RootSkeleton s;
  HierarchyResult h;

  int32_t point(const Point3& p, double r)
  {
    s.points.push_back(p);
    s.radius.push_back(r);
    h.level.push_back(-1);
    h.rootId.push_back(-1);
    return s.pointCount() - 1;
  }
  // Root `parent` (-1: a stem from `start`), from its point `at` along d.
  int32_t root(int32_t parent, size_t at, const Point3& d, int steps, double r, const Point3& start = {})
  {
    HierarchyRoot root;
    root.id = static_cast<int32_t>(h.roots.size());
    root.parent = parent;
    root.level = parent < 0 ? 0 : h.roots[parent].level + 1;
    Point3 from = start;
    if (parent >= 0)
    {
      root.points.push_back(h.roots[parent].points[at]);
      from = s.points[root.points.front()];
    }
    for (int t = parent < 0 ? 0 : 1; t <= steps; ++t)
    {
      const int32_t q = point({ from[0] + t * d[0], from[1] + t * d[1], from[2] + t * d[2] }, r);
      h.level[q] = root.level;
      h.rootId[q] = root.id;
      root.points.push_back(q);
    }
    s.polylines.push_back(root.points);
    h.stems += parent < 0;
    h.levels = std::max(h.levels, root.level);
    h.roots.push_back(root);
    return root.id;
  }
  const Point3& tip(int32_t k) const { return s.points[h.roots[k].points.back()]; }
};

// The structure every hierarchy keeps, whatever was edited.
void expectConsistent(const RootSkeleton& s, const HierarchyResult& h)
{
  int32_t levels = 0;
  for (size_t k = 0; k < h.roots.size(); ++k)
  {
    const HierarchyRoot& r = h.roots[k];
    ASSERT_EQ(r.id, static_cast<int32_t>(k));
    ASSERT_GE(r.points.size(), 2u) << "root " << k;
    if (static_cast<int32_t>(k) < h.stems)
    {
      EXPECT_EQ(r.parent, -1);
      EXPECT_EQ(r.level, 0);
    }
    if (r.parent >= 0)
    {
      ASSERT_LT(r.parent, static_cast<int32_t>(k)) << "parents come first";
      const HierarchyRoot& p = h.roots[r.parent];
      EXPECT_EQ(r.level, p.level + 1) << "root " << k;
      // On one of the parent's own points (its base point is the grandparent's).
      const auto own = p.points.begin() + (p.parent >= 0 ? 1 : 0);
      EXPECT_NE(std::find(own, p.points.end(), r.points.front()), p.points.end())
        << "root " << k << " starts on its parent's own points";
    }
    for (size_t i = r.parent < 0 ? 0 : 1; i < r.points.size(); ++i)
    {
      EXPECT_EQ(h.rootId[r.points[i]], r.id) << "point " << r.points[i];
      EXPECT_EQ(h.level[r.points[i]], r.level);
    }
    levels = std::max(levels, r.level);
  }
  EXPECT_EQ(h.levels, levels);
  EXPECT_EQ(h.level.size(), s.points.size());
}

// A stem down z (0..100) with: nodal A (at z 20, along +x, 40 long) and B
// (at z 60, along -x, 40 long); on A, lateral C at step 2 (along +y, 30
// long: a nodal root seen branching from A near the stem) and lateral L at
// step 20 (along +y, 10 long) with a second-order lateral M on L; on B,
// lateral N at step 10 (along -y, 8 long).
struct Crown
{
  Tree t;
  int32_t stem, a, b, c, l, m, n;
  Crown()
  {
    stem = t.root(-1, 0, { 0, 0, 1 }, 100, 5);
    a = t.root(stem, 20, { 1, 0, 0 }, 40, 1.5);
    b = t.root(stem, 60, { -1, 0, 0 }, 40, 1.5);
    c = t.root(a, 2, { 0, 1, 0 }, 30, 1.2);
    l = t.root(a, 20, { 0, 1, 0 }, 10, 0.5);
    m = t.root(l, 5, { 0, 0, 1 }, 4, 0.2);
    n = t.root(b, 10, { 0, -1, 0 }, 8, 0.5);
    t.h.growth = { 0, 0, 1 };
  }
};

// The root of `h` whose tip is at `p`.
const HierarchyRoot& rootAt(const RootSkeleton& s, const HierarchyResult& h, const Point3& p)
{
  for (const HierarchyRoot& r : h.roots)
    if (distance(s.points[r.points.back()], p) < 1e-9)
      return r;
  throw std::logic_error("no root there");
}

double lengthOf(const RootSkeleton& s, const HierarchyRoot& r)
{
  return polylineLength(s, r.points);
}
} // namespace

TEST(HierarchyEdits, NoEditsKeepTheHierarchy)
{
  Crown c;
  const EditsResult r = applyEdits(c.t.s, c.t.h, {});
  expectConsistent(c.t.s, r.hierarchy);
  ASSERT_EQ(r.hierarchy.roots.size(), c.t.h.roots.size());
  for (const HierarchyRoot& root : c.t.h.roots)
  {
    const HierarchyRoot& same = rootAt(c.t.s, r.hierarchy, c.t.tip(root.id));
    EXPECT_EQ(same.level, root.level);
    EXPECT_EQ(same.points, root.points);
  }
  EXPECT_DOUBLE_EQ(r.tolerance, 2.0); // twice the unit step
}

TEST(HierarchyEdits, TheStemRegionStaysWithItsStem)
{
  // Parts of the stem region off the stem path, as a hierarchy read back from
  // a file gives them: their points carry no root. They stay, owned by the stem.
  Crown c;
  Tree& t = c.t;
  std::vector<int32_t> part{ t.h.roots[c.stem].points[50] };
  for (int k = 1; k <= 3; ++k)
    part.push_back(t.point({ 0.5 * k, 0.5 * k, 50 }, 4));
  std::vector<int32_t> loose;
  for (int k = 0; k < 3; ++k)
    loose.push_back(t.point({ -0.5 * k, 0.5, 70 }, 4)); // no point on the stem path at all
  t.h.stemRegion = { part, loose };
  const EditsResult r = applyEdits(t.s, t.h, { { EditAction::Delete, t.tip(c.b), {} } });
  ASSERT_EQ(r.hierarchy.stemRegion.size(), 2u);
  for (const auto& p : r.hierarchy.stemRegion)
    for (int32_t q : p)
    {
      EXPECT_EQ(r.hierarchy.rootId[q], 0);
      EXPECT_EQ(r.hierarchy.level[q], 0);
    }
}

TEST(HierarchyEdits, MarkNodalMovesTheRootToTheStem)
{
  Crown c;
  const EditsResult r = applyEdits(c.t.s, c.t.h, { { EditAction::MarkNodal, c.t.tip(c.c), {} } });
  ASSERT_EQ(r.applied, 1);
  EXPECT_TRUE(r.outcomes[0].applied) << r.outcomes[0].message;
  expectConsistent(c.t.s, r.hierarchy);
  const HierarchyRoot& moved = rootAt(c.t.s, r.hierarchy, c.t.tip(c.c));
  EXPECT_EQ(moved.level, 1);
  EXPECT_EQ(moved.parent, 0);
  // It starts at the stem point nearest its first own point (2, 1, 20): the stem's (0, 0, 20).
  EXPECT_EQ(moved.points.front(), c.t.h.roots[c.stem].points[20]);
  EXPECT_EQ(moved.points.size(), c.t.h.roots[c.c].points.size());
  EXPECT_NEAR(lengthOf(c.t.s, moved), std::sqrt(5.0) + 29, 1e-9);
  EXPECT_EQ(r.edited[moved.id], 1);
  EXPECT_EQ(r.hierarchy.levels, 3); // M on L on A
  EXPECT_EQ(std::count(r.edited.begin(), r.edited.end(), 1), 1);
}

TEST(HierarchyEdits, MarkLateralFindsTheNearestRoot)
{
  Crown c;
  // C made nodal first, then back: the nearest root to its first own point is A.
  const EditsResult r = applyEdits(c.t.s, c.t.h,
    { { EditAction::MarkNodal, c.t.tip(c.c), {} }, { EditAction::MarkLateral, c.t.tip(c.c), {} } });
  ASSERT_EQ(r.applied, 2) << r.outcomes[1].message;
  expectConsistent(c.t.s, r.hierarchy);
  const HierarchyRoot& back = rootAt(c.t.s, r.hierarchy, c.t.tip(c.c));
  EXPECT_EQ(back.level, 2);
  EXPECT_EQ(rootAt(c.t.s, r.hierarchy, c.t.tip(c.a)).id, back.parent);
  // Its first own point (2, 1, 20) is 1 from A's (2, 0, 20), where it was.
  EXPECT_EQ(back.points.front(), c.t.h.roots[c.a].points[2]);
}

TEST(HierarchyEdits, AttachMovesTheRootAndItsLaterals)
{
  Crown c;
  const EditsResult r = applyEdits(c.t.s, c.t.h, { { EditAction::Attach, c.t.tip(c.l), c.t.tip(c.n) } });
  ASSERT_EQ(r.applied, 1) << r.outcomes[0].message;
  expectConsistent(c.t.s, r.hierarchy);
  const HierarchyRoot& l = rootAt(c.t.s, r.hierarchy, c.t.tip(c.l));
  const HierarchyRoot& n = rootAt(c.t.s, r.hierarchy, c.t.tip(c.n));
  EXPECT_EQ(l.parent, n.id);
  EXPECT_EQ(l.level, 3);
  EXPECT_EQ(rootAt(c.t.s, r.hierarchy, c.t.tip(c.m)).level, 4) << "its lateral follows";
  // N runs from (-10, 0, 60) along -y: of its own points, (-10, -1, 60) is nearest L's (20, 1, 20).
  // (Not its base: that is B's, and would leave L behind were N moved.)
  EXPECT_EQ(l.points.front(), c.t.h.roots[c.n].points[1]);
}

TEST(HierarchyEdits, DeleteTakesTheLateralsWithIt)
{
  Crown c;
  const EditsResult r = applyEdits(c.t.s, c.t.h, { { EditAction::Delete, c.t.tip(c.a), {} } });
  ASSERT_EQ(r.applied, 1);
  expectConsistent(c.t.s, r.hierarchy);
  EXPECT_EQ(r.hierarchy.roots.size(), 3u); // stem, B, N
  EXPECT_NE(r.outcomes[0].message.find("3 laterals"), std::string::npos) << r.outcomes[0].message;
  for (int32_t q : c.t.h.roots[c.a].points)
    if (q != c.t.h.roots[c.a].points.front())
      EXPECT_EQ(r.hierarchy.rootId[q], -1);
}

TEST(HierarchyEdits, JoinAtAJunctionSwapsTheContinuation)
{
  Crown c;
  // A continues into L at its step 20; A's rest (steps 20..40) becomes a lateral there.
  const EditsResult r = applyEdits(c.t.s, c.t.h, { { EditAction::Join, c.t.tip(c.a), c.t.tip(c.l) } });
  ASSERT_EQ(r.applied, 1) << r.outcomes[0].message;
  expectConsistent(c.t.s, r.hierarchy);
  const HierarchyRoot& joined = rootAt(c.t.s, r.hierarchy, c.t.tip(c.l));
  const HierarchyRoot& rest = rootAt(c.t.s, r.hierarchy, c.t.tip(c.a));
  EXPECT_EQ(joined.level, 1);
  EXPECT_NEAR(lengthOf(c.t.s, joined), 30, 1e-9);
  EXPECT_EQ(rest.level, 2);
  EXPECT_EQ(rest.parent, joined.id);
  EXPECT_NEAR(lengthOf(c.t.s, rest), 20, 1e-9);
  EXPECT_EQ(rest.points.front(), c.t.h.roots[c.a].points[20]);
  EXPECT_EQ(rootAt(c.t.s, r.hierarchy, c.t.tip(c.m)).parent, joined.id) << "M was on L";
  EXPECT_EQ(rootAt(c.t.s, r.hierarchy, c.t.tip(c.c)).parent, joined.id) << "C is before the junction";
  EXPECT_EQ(r.hierarchy.roots.size(), c.t.h.roots.size());
  // Either order names the same join.
  const EditsResult same = applyEdits(c.t.s, c.t.h, { { EditAction::Join, c.t.tip(c.l), c.t.tip(c.a) } });
  ASSERT_EQ(same.hierarchy.roots.size(), r.hierarchy.roots.size());
  for (size_t k = 0; k < r.hierarchy.roots.size(); ++k)
    EXPECT_EQ(same.hierarchy.roots[k].points, r.hierarchy.roots[k].points);
}

TEST(HierarchyEdits, JoinTwoPiecesOfABrokenRoot)
{
  Crown c;
  // B's continuation, cut off by a gap: a piece from (-43, 0, 60) on out, read as a nodal root
  // coming from the stem at z 90, with a lateral on it.
  Tree& t = c.t;
  const int32_t piece = t.root(c.stem, 90, { -1, 0, 0 }, 1, 1.0);
  // Re-route the piece so that its own points lie beyond B's tip: build it by hand.
  HierarchyRoot& p = t.h.roots[piece];
  t.s.points[p.points[1]] = { -43, 0, 60 };
  for (int k = 1; k <= 10; ++k)
  {
    const int32_t q = t.point({ -43.0 - k, 0, 60 }, 1.0);
    t.h.level[q] = 1;
    t.h.rootId[q] = piece;
    p.points.push_back(q);
  }
  t.s.polylines[piece] = p.points;
  const int32_t late = t.root(piece, 6, { 0, 1, 0 }, 5, 0.4);
  const EditsResult r = applyEdits(t.s, t.h, { { EditAction::Join, t.tip(piece), t.tip(c.b) } });
  ASSERT_EQ(r.applied, 1) << r.outcomes[0].message;
  expectConsistent(t.s, r.hierarchy);
  const HierarchyRoot& whole = rootAt(t.s, r.hierarchy, t.tip(piece));
  EXPECT_EQ(whole.level, 1);
  // 40 of B, the gap of 3, 10 of the piece.
  EXPECT_NEAR(lengthOf(t.s, whole), 53, 1e-9);
  EXPECT_EQ(rootAt(t.s, r.hierarchy, t.tip(late)).parent, whole.id);
  EXPECT_EQ(r.hierarchy.roots.size(), t.h.roots.size() - 1);
}

TEST(HierarchyEdits, EditsThatNoLongerApplyAreReportedAndChangeNothing)
{
  Crown c;
  const std::vector<HierarchyEdit> edits = {
    { EditAction::Delete, { 500, 500, 500 }, {} },              // no root there
    { EditAction::Delete, c.t.tip(c.stem), {} },                // the stem
    { EditAction::Attach, c.t.tip(c.a), c.t.tip(c.m) },         // onto its own lateral
    { EditAction::Join, c.t.tip(c.a), c.t.tip(c.a) },           // with itself
    { EditAction::Attach, c.t.tip(c.a), { -500, 0, 0 } },       // no parent there
    { EditAction::MarkNodal, c.t.tip(c.stem), {} },             // the stem
  };
  const EditsResult r = applyEdits(c.t.s, c.t.h, edits);
  EXPECT_EQ(r.applied, 0);
  ASSERT_EQ(r.outcomes.size(), edits.size());
  for (const EditOutcome& o : r.outcomes)
  {
    EXPECT_FALSE(o.applied) << o.message;
    EXPECT_FALSE(o.message.empty());
  }
  EXPECT_NE(r.outcomes[0].message.find("no root has its tip within 2"), std::string::npos) << r.outcomes[0].message;
  EXPECT_NE(r.outcomes[0].message.find("gone or has moved"), std::string::npos);
  const EditsResult none = applyEdits(c.t.s, c.t.h, {});
  ASSERT_EQ(r.hierarchy.roots.size(), none.hierarchy.roots.size());
  for (size_t k = 0; k < none.hierarchy.roots.size(); ++k)
    EXPECT_EQ(r.hierarchy.roots[k].points, none.hierarchy.roots[k].points);
}

TEST(HierarchyEdits, TipsMatchWithinTheTolerance)
{
  Crown c;
  Point3 near = c.t.tip(c.n), far = c.t.tip(c.n);
  near[0] += 1.5; // within twice the spacing
  far[0] += 2.5;
  EXPECT_EQ(applyEdits(c.t.s, c.t.h, { { EditAction::Delete, near, {} } }).applied, 1);
  EXPECT_EQ(applyEdits(c.t.s, c.t.h, { { EditAction::Delete, far, {} } }).applied, 0);
  EXPECT_EQ(applyEdits(c.t.s, c.t.h, { { EditAction::Delete, far, {} } }, 3.0).applied, 1);
  // The tolerance follows the skeleton's spacing: the same crown at half the scale.
  Crown half;
  for (auto& p : half.t.s.points)
    p = scaled(p, 0.5);
  Point3 nearHalf = scaled(c.t.tip(c.n), 0.5), farHalf = nearHalf;
  nearHalf[0] += 0.75;
  farHalf[0] += 1.25;
  EXPECT_EQ(applyEdits(half.t.s, half.t.h, { { EditAction::Delete, nearHalf, {} } }).applied, 1);
  EXPECT_EQ(applyEdits(half.t.s, half.t.h, { { EditAction::Delete, farHalf, {} } }).applied, 0);
}

TEST(HierarchyEdits, EditsSurviveRenumbering)
{
  // The same crown with its roots listed in another order (other ids) takes
  // the same edits to the same hierarchy: edits name roots by tip.
  Crown c;
  HierarchyResult shuffled = c.t.h;
  std::vector<int32_t> perm = { 0, 6, 3, 5, 1, 4, 2 }; // new id of old root k
  for (HierarchyRoot& r : shuffled.roots)
  {
    r.id = perm[r.id];
    r.parent = r.parent >= 0 ? perm[r.parent] : -1;
  }
  for (int32_t& id : shuffled.rootId)
    id = id >= 0 ? perm[id] : -1;
  std::reverse(shuffled.roots.begin() + 1, shuffled.roots.end());
  const std::vector<HierarchyEdit> edits = { { EditAction::Join, c.t.tip(c.a), c.t.tip(c.l) },
    { EditAction::MarkNodal, c.t.tip(c.c), {} }, { EditAction::Attach, c.t.tip(c.n), c.t.tip(c.a) } };
  const EditsResult one = applyEdits(c.t.s, c.t.h, edits), two = applyEdits(c.t.s, shuffled, edits);
  EXPECT_EQ(one.applied, 3);
  EXPECT_EQ(two.applied, 3);
  ASSERT_EQ(one.hierarchy.roots.size(), two.hierarchy.roots.size());
  for (size_t k = 0; k < one.hierarchy.roots.size(); ++k)
  {
    EXPECT_EQ(one.hierarchy.roots[k].points, two.hierarchy.roots[k].points);
    EXPECT_EQ(one.hierarchy.roots[k].parent, two.hierarchy.roots[k].parent);
  }
  EXPECT_EQ(one.hierarchy.rootId, two.hierarchy.rootId);
}

TEST(HierarchyEdits, RandomEditsOnLargeTreesKeepAHierarchy)
{
  // Trees of 600 roots on a 400-point stem, each root on a random point of
  // an earlier one (up to hundreds of laterals on one root, as on CT), and
  // 400 random edits of every kind, applied one by one on the result.
  std::mt19937 random(20261218);
  for (int trial = 0; trial < 3; ++trial)
  {
    Tree t;
    t.root(-1, 0, { 0, 0, 1 }, 400, 6);
    std::uniform_real_distribution<double> unitRange(-1, 1);
    for (int k = 1; k < 600; ++k)
    {
      const int32_t parent = std::uniform_int_distribution<int32_t>(0, k < 60 ? 0 : k - 1)(random);
      const size_t at =
        std::uniform_int_distribution<size_t>(1, t.h.roots[parent].points.size() - 1)(random);
      Point3 d{ unitRange(random), unitRange(random), unitRange(random) };
      d = scaled(unit(d), 0.9);
      t.root(parent, at, d, std::uniform_int_distribution<int>(3, 30)(random), 1.0);
    }
    t.h.growth = { 0, 0, 1 };
    HierarchyResult h = t.h;
    int applied = 0, refusedCount = 0;
    for (int e = 0; e < 400; ++e)
    {
      const auto pick = [&]() {
        const auto& r = h.roots[std::uniform_int_distribution<size_t>(0, h.roots.size() - 1)(random)];
        return t.s.points[r.points.back()];
      };
      HierarchyEdit edit;
      edit.action = static_cast<EditAction>(std::uniform_int_distribution<int>(0, 4)(random));
      // Deletions rarer, so that the tree does not run out of roots.
      if (edit.action == EditAction::Delete && e % 4 != 0)
        edit.action = EditAction::Join;
      edit.tip = pick();
      edit.other = pick();
      const bool stem = e % 50 == 0; // now and then an edit of the stem, which must be refused
      if (stem)
        edit.tip = t.s.points[h.roots[0].points.back()];
      const bool failedBefore = ::testing::Test::HasFailure();
      const EditsResult r = applyEdits(t.s, h, { edit }, 1e-6);
      ASSERT_EQ(r.outcomes.size(), 1u);
      ASSERT_FALSE(r.outcomes[0].message.empty());
      (r.outcomes[0].applied ? applied : refusedCount)++;
      if (stem)
        EXPECT_FALSE(r.outcomes[0].applied) << r.outcomes[0].message;
      h = r.hierarchy;
      expectConsistent(t.s, h);
      if (!failedBefore && ::testing::Test::HasFailure())
        FAIL() << "after edit " << e << ": " << r.outcomes[0].message;
    }
    EXPECT_GT(applied, 300) << "most random edits apply";
    EXPECT_GT(refusedCount, 0);
    EXPECT_GT(h.roots.size(), 100u);
  }
}

TEST(HierarchyEdits, StemsAreNotMovedAndAmbiguousTipsNameNoRoot)
{
  Crown c;
  const EditsResult join = applyEdits(c.t.s, c.t.h, { { EditAction::Join, c.t.tip(c.stem), c.t.tip(c.a) } });
  EXPECT_EQ(join.applied, 0);
  EXPECT_NE(join.outcomes[0].message.find("a stem, which a join would reshape"), std::string::npos)
    << join.outcomes[0].message;
  // Two tips 1 apart, an edit between them within the tolerance (2) of both: refused.
  Tree& t = c.t;
  const int32_t twin = t.root(c.b, 20, { 0, -1, 0 }, 8, 0.5);
  Point3 between = t.tip(c.n);
  t.s.points[t.h.roots[twin].points.back()] = { between[0] + 1, between[1], between[2] };
  between[0] += 0.3; // 0.3 from N's tip, 0.7 from its twin's
  const EditsResult ambiguous = applyEdits(t.s, t.h, { { EditAction::Delete, between, {} } });
  EXPECT_EQ(ambiguous.applied, 0);
  EXPECT_NE(ambiguous.outcomes[0].message.find("two roots have their tips within"), std::string::npos)
    << ambiguous.outcomes[0].message;
  // A tolerance that reaches only the nearer tells them apart.
  EXPECT_EQ(applyEdits(t.s, t.h, { { EditAction::Delete, between, {} } }, 0.6).applied, 1);
}

TEST(HierarchyEdits, TaprootsHaveNoStemToMarkNodalOn)
{
  // A primary root (level 1, no parent) with a lateral: mark_nodal is refused, not a second main root.
  Tree t;
  const int32_t primary = t.root(-1, 0, { 0, 0, 1 }, 50, 2);
  t.h.roots[primary].level = 1;
  t.h.stems = 0;
  for (int32_t q : t.h.roots[primary].points)
    t.h.level[q] = 1;
  const int32_t lateral = t.root(primary, 10, { 1, 0, 0 }, 10, 0.5);
  t.h.growth = { 0, 0, 1 };
  const EditsResult r = applyEdits(t.s, t.h, { { EditAction::MarkNodal, t.tip(lateral), {} } });
  EXPECT_EQ(r.applied, 0);
  EXPECT_NE(r.outcomes[0].message.find("no stem"), std::string::npos) << r.outcomes[0].message;
  expectConsistent(t.s, r.hierarchy);
  EXPECT_EQ(r.hierarchy.roots[1].level, 2);
}

TEST(HierarchyEdits, ParentCyclesAreRefused)
{
  Crown c;
  HierarchyResult looped = c.t.h;
  looped.roots[c.a].parent = c.l; // A on L, L on A
  EXPECT_THROW(applyEdits(c.t.s, looped, {}), std::invalid_argument);
  HierarchyResult self = c.t.h;
  self.roots[c.n].parent = c.n;
  EXPECT_THROW(applyEdits(c.t.s, self, {}), std::invalid_argument);
  HierarchyResult orphan = c.t.h;
  orphan.roots[c.n].parent = 99;
  EXPECT_THROW(applyEdits(c.t.s, orphan, {}), std::invalid_argument);
}

TEST(HierarchyEditsFile, RoundTrip)
{
  EditsFile f;
  f.sample = "591-4 \"crown\".nrrd";
  f.fingerprint = "0123456789abcdef";
  f.unit = "cm";
  f.tolerance = 0.05;
  f.edits = { { EditAction::MarkNodal, { 1, 2, 3 }, {} }, { EditAction::MarkLateral, { 1.5, -2, 3e-3 }, {} },
    { EditAction::Attach, { 0.1, 0.2, 0.3 }, { 4, 5, 6 } }, { EditAction::Delete, { 7, 8, 9 }, {} },
    { EditAction::Join, { 1e6, 0, -1 }, { 0.125, 0.25, 0.5 } } };
  const EditsFile back = parseEditsFile(formatEditsFile(f));
  EXPECT_EQ(back.sample, f.sample);
  EXPECT_EQ(back.fingerprint, f.fingerprint);
  EXPECT_EQ(back.unit, f.unit);
  EXPECT_DOUBLE_EQ(back.tolerance, f.tolerance);
  ASSERT_EQ(back.edits.size(), f.edits.size());
  for (size_t i = 0; i < f.edits.size(); ++i)
  {
    EXPECT_EQ(back.edits[i].action, f.edits[i].action);
    EXPECT_EQ(back.edits[i].tip, f.edits[i].tip);
    EXPECT_EQ(back.edits[i].other, f.edits[i].other);
  }
}

TEST(HierarchyEditsFile, BadFilesGetOneSentence)
{
  const auto why = [](const std::string& text) {
    try
    {
      parseEditsFile(text);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = R"({"format": "toporoot-edits", "version": 1, "edits": )";
  EXPECT_NE(why("{not json").find("not JSON"), std::string::npos);
  EXPECT_NE(why(R"({"format": "rsml"})").find("not a TopoRoot edits file"), std::string::npos);
  EXPECT_NE(why(R"({"format": "toporoot-edits", "version": 2, "edits": []})").find("version"), std::string::npos);
  EXPECT_NE(why(R"({"format": "toporoot-edits", "version": 1})").find("no \"edits\""), std::string::npos);
  EXPECT_NE(why(head + R"([{"action": "prune", "tip": [1, 2, 3]}]})").find("'prune' is not an edit"),
    std::string::npos);
  EXPECT_NE(why(head + R"([{"action": "delete", "tip": [1, 2]}]})").find("three numbers"), std::string::npos);
  EXPECT_NE(why(head + R"([{"action": "attach", "tip": [1, 2, 3]}]})").find("no 'to' point"), std::string::npos);
  EXPECT_NE(why(head + R"([{"action": "join", "tip": [1, 2, 3], "with": [1, "a", 3]}]})").find("finite"),
    std::string::npos);
  EXPECT_NE(why(R"({"format": "toporoot-edits", "version": 1, "tolerance": -1, "edits": []})").find("tolerance"),
    std::string::npos);
  // Values of the wrong type and numbers out of range: still one sentence of ours.
  EXPECT_NE(why(R"({"format": 5})").find("not a TopoRoot edits file"), std::string::npos);
  EXPECT_NE(why(head + R"([{"action": "delete", "tip": [1e999, 2, 3]}]})").find("not JSON"), std::string::npos);
  EXPECT_NE(why(R"({"format": "toporoot-edits", "version": 1, "sample": 7, "edits": []})").find("must be strings"),
    std::string::npos);
  EXPECT_NE(why(head + R"([{"action": 3, "tip": [1, 2, 3]}]})").find("no \"action\""), std::string::npos);
  EXPECT_NE(why(head + R"({"action": "delete"}})").find("no \"edits\" list"), std::string::npos);
  for (const std::string& text : { std::string(R"({"format": "toporoot-edits", "version": 1.5, "edits": []})"),
         head + R"([[1, 2]]})", std::string("[]"), std::string("null"), std::string("") })
    EXPECT_NE(why(text), "accepted") << text;
  EXPECT_EQ(why(head + "[]}"), "accepted");
}

TEST(SampleFingerprint, NamesTheVoxels)
{
  std::vector<uint16_t> voxels(7 * 5 * 3);
  for (size_t i = 0; i < voxels.size(); ++i)
    voxels[i] = static_cast<uint16_t>(i * 37 % 1000);
  const int dims[3] = { 7, 5, 3 }, other[3] = { 5, 7, 3 };
  const double spacing[3] = { 0.1, 0.1, 0.2 }, coarser[3] = { 0.2, 0.1, 0.2 };
  const size_t bytes = voxels.size() * sizeof(uint16_t);
  const std::string f = sampleFingerprint(voxels.data(), bytes, dims, spacing, "unsigned short");
  EXPECT_EQ(f.size(), 16u);
  EXPECT_EQ(f, sampleFingerprint(std::vector<uint16_t>(voxels).data(), bytes, dims, spacing, "unsigned short"));
  EXPECT_NE(f, sampleFingerprint(voxels.data(), bytes, other, spacing, "unsigned short"));
  EXPECT_NE(f, sampleFingerprint(voxels.data(), bytes, dims, coarser, "unsigned short"));
  EXPECT_NE(f, sampleFingerprint(voxels.data(), bytes, dims, spacing, "short"));
  // Every single-bit change, anywhere (the tail bytes included), and every
  // pair of top-bit flips in two words (which a multiply-only hash cancels).
  std::set<std::string> seen{ f };
  const auto* raw = reinterpret_cast<const unsigned char*>(voxels.data());
  for (size_t byte = 0; byte < bytes; ++byte)
    for (int bit = 0; bit < 8; ++bit)
    {
      std::vector<unsigned char> changed(raw, raw + bytes);
      changed[byte] ^= static_cast<unsigned char>(1u << bit);
      seen.insert(sampleFingerprint(changed.data(), bytes, dims, spacing, "unsigned short"));
    }
  EXPECT_EQ(seen.size(), 8 * bytes + 1);
  std::set<std::string> pairs;
  size_t tried = 0;
  for (size_t a = 7; a < bytes; a += 8)
    for (size_t b = a + 8; b < bytes; b += 8, ++tried)
    {
      std::vector<unsigned char> changed(raw, raw + bytes);
      changed[a] ^= 0x80;
      changed[b] ^= 0x80;
      pairs.insert(sampleFingerprint(changed.data(), bytes, dims, spacing, "unsigned short"));
    }
  EXPECT_EQ(pairs.size(), tried);
  EXPECT_EQ(pairs.count(f), 0u);
  EXPECT_NE(contentFingerprint("edits", 5), contentFingerprint("edit", 4));
}

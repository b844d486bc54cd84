#include "RootWhorls.h"

#include "KernelDensity.h"
#include "SkeletonStretch.h"
#include "StemAxis.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace toporoot
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

// The stems' positions in h.roots (level 0, wherever they are listed).
std::vector<size_t> stemsOf(const HierarchyResult& h)
{
  std::vector<size_t> stems;
  for (size_t k = 0; k < h.roots.size(); ++k)
    if (h.roots[k].level == 0 && h.roots[k].points.size() >= 1)
      stems.push_back(k);
  return stems;
}

bool isNodalOf(const HierarchyRoot& root, const HierarchyRoot& stem)
{
  return root.level == 1 && root.parent == stem.id;
}

void checkTraits(const HierarchyResult& h, const std::vector<RootTraitRow>& traits)
{
  if (traits.size() != h.roots.size())
    throw std::invalid_argument("the traits hold " + std::to_string(traits.size()) + " roots, the hierarchy " +
      std::to_string(h.roots.size()));
  for (size_t k = 0; k < traits.size(); ++k)
    if (traits[k].id != h.roots[k].id)
      throw std::invalid_argument("the traits are not in the hierarchy's order");
}

// Where the line of the root's first stem radius, followed back, comes
// nearest the stem's axis: the root's node. The line is a least-squares fit
// of the points against their arc length, so that a voxel's step at the
// base does not tilt it. Its emergence height when the line passes more
// than a stem radius from the axis (a root leaving the stem tangentially).
double nodeHeightOf(const RootSkeleton& s, const std::vector<int32_t>& points, const StemAxis& axis, double fallback)
{
  const double reach = axis.radius();
  std::vector<double> arc{ 0 };
  std::vector<Point3> xs{ s.points[points.front()] };
  for (size_t i = 1; i < points.size(); ++i)
  {
    const double a = arc.back() + distance(s.points[points[i - 1]], s.points[points[i]]);
    if (a > reach && xs.size() >= 3)
      break;
    arc.push_back(a);
    xs.push_back(s.points[points[i]]);
  }
  if (xs.size() < 2 || !(reach > 0))
    return fallback;
  double meanArc = 0;
  Point3 meanX{ 0, 0, 0 };
  for (size_t i = 0; i < xs.size(); ++i)
  {
    meanArc += arc[i] / static_cast<double>(xs.size());
    meanX = add(meanX, scaled(xs[i], 1.0 / static_cast<double>(xs.size())));
  }
  double var = 0;
  Point3 cov{ 0, 0, 0 };
  for (size_t i = 0; i < xs.size(); ++i)
  {
    var += (arc[i] - meanArc) * (arc[i] - meanArc);
    cov = add(cov, scaled(subtract(xs[i], meanX), arc[i] - meanArc));
  }
  if (!(var > 0) || !(dot(cov, cov) > 0))
    return fallback;
  const Point3 outward = unit(cov);
  const Point3 start = subtract(meanX, scaled(outward, meanArc)); // the fitted line at arc 0
  double bestDistance = std::numeric_limits<double>::infinity(), best = fallback;
  const double step = reach / 64;
  for (double t = 0; t <= 3 * reach; t += step)
  {
    double d = 0;
    const double height = axis.heightOf(subtract(start, scaled(outward, t)), &d);
    if (d < bestDistance)
      bestDistance = d, best = height;
  }
  return bestDistance <= reach ? best : fallback;
}
} // namespace

WhorlResult describeWhorls(const RootSkeleton& s, const HierarchyResult& h, const std::vector<RootTraitRow>& traits,
  const std::vector<int32_t>& whorlOf)
{
  checkTraits(h, traits);
  if (whorlOf.size() != h.roots.size())
    throw std::invalid_argument("a whorl assignment needs one entry per root");
  WhorlResult r;
  r.whorlOf.assign(h.roots.size(), -1);
  r.emergenceHeight.assign(h.roots.size(), NaN);
  r.nodeHeight.assign(h.roots.size(), NaN);
  for (size_t stem : stemsOf(h))
  {
    const StemAxis axis(s, h.roots[stem].points);
    std::map<int32_t, std::vector<size_t>> members;
    for (size_t k = 0; k < h.roots.size(); ++k)
      if (isNodalOf(h.roots[k], h.roots[stem]) && whorlOf[k] >= 1)
      {
        r.emergenceHeight[k] = axis.heightOf(traits[k].base);
        r.nodeHeight[k] = nodeHeightOf(s, h.roots[k].points, axis, r.emergenceHeight[k]);
        members[whorlOf[k]].push_back(k);
      }
    std::vector<Whorl> stemWhorls;
    std::vector<std::vector<size_t>> stemMembers;
    for (const auto& [number, roots] : members)
    {
      Whorl w;
      w.stem = h.roots[stem].id;
      double angles = 0;
      int32_t withAngle = 0;
      for (size_t k : roots)
      {
        const double n = static_cast<double>(roots.size());
        w.centroid = add(w.centroid, scaled(traits[k].base, 1.0 / n));
        w.height += r.emergenceHeight[k] / n;
        w.nodeHeight += r.nodeHeight[k] / n;
        if (std::isfinite(traits[k].emergenceAngle))
          angles += traits[k].emergenceAngle, ++withAngle;
      }
      w.node = axis.pointAt(w.nodeHeight);
      w.nodalRoots = static_cast<int32_t>(roots.size());
      w.meanEmergenceAngle = withAngle > 0 ? angles / withAngle : NaN;
      stemWhorls.push_back(w);
      stemMembers.push_back(roots);
    }
    std::vector<size_t> order(stemWhorls.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = i;
    std::sort(order.begin(), order.end(),
      [&](size_t a, size_t b) { return stemWhorls[a].height < stemWhorls[b].height; });
    for (size_t i = 0; i < order.size(); ++i)
    {
      Whorl w = stemWhorls[order[i]];
      w.number = static_cast<int32_t>(r.whorls.size()) + 1;
      if (i + 1 < order.size())
        w.distanceToNext = stemWhorls[order[i + 1]].height - w.height;
      for (size_t k : stemMembers[order[i]])
        r.whorlOf[k] = w.number;
      r.whorls.push_back(w);
    }
  }
  return r;
}

// Whorls along one stem: the modes of the nodes' density (Gaussian kernel of
// width `sigma`) that a valley separates, the valley's density below
// `valleyRatio` of the lower of the two peaks; each node goes to the mode
// whose valleys enclose it.
std::vector<int32_t> modesOf(const std::vector<double>& sortedNodes, double sigma, double valleyRatio)
{
  const size_t n = sortedNodes.size();
  std::vector<int32_t> cluster(n, 0);
  if (n < 2)
    return cluster;
  const GridDensity grid = gaussianDensity(sortedNodes, sigma);
  const std::vector<double>& density = grid.values;
  const double low = grid.low, step = grid.step;
  const size_t cells = density.size();
  // Peaks and the valleys between them, then merge across shallow valleys.
  std::vector<size_t> peaks, valleys;
  for (size_t i = 1; i + 1 < cells; ++i)
    if (density[i] > density[i - 1] && density[i] >= density[i + 1])
    {
      if (!peaks.empty())
      {
        size_t v = peaks.back();
        for (size_t j = peaks.back(); j <= i; ++j)
          if (density[j] < density[v])
            v = j;
        valleys.push_back(v);
      }
      peaks.push_back(i);
    }
  for (bool merged = true; merged && !valleys.empty();)
  {
    merged = false;
    size_t shallowest = 0;
    double worst = -1;
    for (size_t k = 0; k < valleys.size(); ++k)
    {
      const double ratio = density[valleys[k]] / std::min(density[peaks[k]], density[peaks[k + 1]]);
      if (ratio > worst)
        worst = ratio, shallowest = k;
    }
    if (worst >= valleyRatio)
    {
      const size_t keep = density[peaks[shallowest]] >= density[peaks[shallowest + 1]] ? shallowest : shallowest + 1;
      peaks[shallowest] = peaks[keep];
      peaks.erase(peaks.begin() + static_cast<std::ptrdiff_t>(shallowest) + 1);
      valleys.erase(valleys.begin() + static_cast<std::ptrdiff_t>(shallowest));
      merged = true;
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    int32_t c = 0;
    while (static_cast<size_t>(c) < valleys.size() && low + static_cast<double>(valleys[c]) * step < sortedNodes[i])
      ++c;
    cluster[i] = c;
  }
  return cluster;
}

namespace
{
struct MixtureFit
{
  double logLikelihood = -std::numeric_limits<double>::infinity();
  std::vector<int32_t> label; // per node: its component
};

// EM for `k` Gaussians of one shared width (at least `minimumSigma`), from
// the components' first members `start` (per node, 0 .. k - 1).
MixtureFit fitMixture(const std::vector<double>& x, const std::vector<int32_t>& start, size_t k, double minimumSigma)
{
  const size_t n = x.size();
  const double pi2 = 6.283185307179586;
  std::vector<double> mean(k, 0), weight(k, 0);
  for (size_t i = 0; i < n; ++i)
  {
    mean[start[i]] += x[i];
    weight[start[i]] += 1;
  }
  for (size_t g = 0; g < k; ++g)
    mean[g] = weight[g] > 0 ? mean[g] / weight[g] : x[n / 2];
  double sigma2 = 0;
  for (size_t i = 0; i < n; ++i)
    sigma2 += (x[i] - mean[start[i]]) * (x[i] - mean[start[i]]);
  sigma2 = std::max(sigma2 / static_cast<double>(n), minimumSigma * minimumSigma);
  for (double& w : weight)
    w /= static_cast<double>(n);
  std::vector<double> resp(n * k);
  MixtureFit fit;
  for (int iteration = 0; iteration < 300; ++iteration)
  {
    // E: responsibilities (in log space: far nodes underflow), and the likelihood.
    double total = 0;
    for (size_t i = 0; i < n; ++i)
    {
      double* r = &resp[i * k];
      double top = -std::numeric_limits<double>::infinity();
      for (size_t g = 0; g < k; ++g)
      {
        const double d = x[i] - mean[g];
        r[g] = weight[g] > 0 ? std::log(weight[g]) - 0.5 * std::log(pi2 * sigma2) - 0.5 * d * d / sigma2
                             : -std::numeric_limits<double>::infinity();
        top = std::max(top, r[g]);
      }
      double sum = 0;
      for (size_t g = 0; g < k; ++g)
        sum += (r[g] = std::exp(r[g] - top));
      for (size_t g = 0; g < k; ++g)
        r[g] /= sum;
      total += top + std::log(sum);
    }
    const bool settled = total - fit.logLikelihood < 1e-10 * (1 + std::abs(total));
    fit.logLikelihood = total;
    if (settled)
      break;
    // M: means, weights and the shared width.
    double spread = 0;
    for (size_t g = 0; g < k; ++g)
    {
      double mass = 0, sum = 0;
      for (size_t i = 0; i < n; ++i)
      {
        mass += resp[i * k + g];
        sum += resp[i * k + g] * x[i];
      }
      weight[g] = mass / static_cast<double>(n);
      if (mass > 0)
        mean[g] = sum / mass;
      for (size_t i = 0; i < n; ++i)
        spread += resp[i * k + g] * (x[i] - mean[g]) * (x[i] - mean[g]);
    }
    sigma2 = std::max(spread / static_cast<double>(n), minimumSigma * minimumSigma);
  }
  fit.label.assign(n, 0);
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 1; c < k; ++c)
      if (resp[i * k + c] > resp[i * k + static_cast<size_t>(fit.label[i])])
        fit.label[i] = static_cast<int32_t>(c);
  return fit;
}
} // namespace

// Whorls along one stem as a mixture of Gaussians of one shared width, the
// number of whorls and their spread both from the nodes: for each k (1 to
// 16 whorls, at most one per node) EM from several starts (the nodes split
// at their k - 1 widest gaps, in k equal shares, and at the density modes
// of kernels 0.05 to 0.5 stem radii wide that give k), the best kept, and
// the k of least BIC (2k parameters: k means, k - 1 weights, the width).
// The width is kept at `minimumSigma` at least. Each node goes to its most
// likely whorl. (Measured, Benchmarks/results/whorls.md: it finds the
// original tool's five whorls on 591-4, but BIC merges the protocol's
// whorls, 0.6 stem radii apart with nodes spread 0.3 wide, into one on a
// third of the crowns. AIC splits real CT's whorls instead, and a uniform
// background for roots from no whorl took the whorls' own outlying nodes.)
std::vector<int32_t> mixtureOf(const std::vector<double>& sortedNodes, double minimumSigma, double stemRadius)
{
  const size_t n = sortedNodes.size();
  std::vector<int32_t> best(n, 0);
  if (n < 2)
    return best;
  std::vector<size_t> gaps(n - 1);
  for (size_t i = 0; i + 1 < n; ++i)
    gaps[i] = i;
  std::stable_sort(gaps.begin(), gaps.end(), [&](size_t a, size_t b) {
    return sortedNodes[a + 1] - sortedNodes[a] > sortedNodes[b + 1] - sortedNodes[b];
  });
  std::map<size_t, std::vector<std::vector<int32_t>>> starts; // by k
  const size_t most = std::min<size_t>(n, 16);
  for (size_t k = 1; k <= most; ++k)
  {
    std::vector<size_t> cuts(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(k - 1));
    std::sort(cuts.begin(), cuts.end());
    std::vector<int32_t> byGaps(n), byShares(n);
    for (size_t i = 0, g = 0; i < n; ++i)
    {
      byGaps[i] = static_cast<int32_t>(g);
      if (g < cuts.size() && i == cuts[g])
        ++g;
      byShares[i] = static_cast<int32_t>(i * k / n);
    }
    starts[k] = { byGaps, byShares };
  }
  for (double factor : { 0.05, 0.1, 0.2, 0.3, 0.5 })
  {
    const std::vector<int32_t> modes = modesOf(sortedNodes, factor * stemRadius, 0.6);
    const auto k = static_cast<size_t>(*std::max_element(modes.begin(), modes.end()) + 1);
    if (k <= most)
      starts[k].push_back(modes);
  }
  double bestBic = std::numeric_limits<double>::infinity();
  for (const auto& [k, list] : starts)
  {
    MixtureFit fit;
    for (const auto& start : list)
    {
      MixtureFit candidate = fitMixture(sortedNodes, start, k, minimumSigma);
      if (candidate.logLikelihood > fit.logLikelihood)
        fit = std::move(candidate);
    }
    const double bic = -2 * fit.logLikelihood + 2.0 * static_cast<double>(k) * std::log(static_cast<double>(n));
    if (bic < bestBic - 1e-9)
    {
      bestBic = bic;
      // Numbered in the order of the nodes, empty components left out.
      std::map<int32_t, int32_t> renumber;
      int32_t next = 0;
      for (size_t i = 0; i < n; ++i)
      {
        const auto found = renumber.find(fit.label[i]);
        best[i] = found != renumber.end() ? found->second : (renumber[fit.label[i]] = next++);
      }
    }
  }
  return best;
}

WhorlResult computeWhorls(const RootSkeleton& s, const HierarchyResult& h, const std::vector<RootTraitRow>& traits,
  const WhorlParameters& p)
{
  checkTraits(h, traits);
  if (!(p.bandwidthFactor > 0) || !std::isfinite(p.bandwidthFactor) || !(p.valleyRatio > 0 && p.valleyRatio <= 1))
    throw std::invalid_argument("the whorls' bandwidth must be positive and their valley ratio in (0, 1]");
  std::vector<int32_t> assignment(h.roots.size(), -1);
  int32_t next = 1;
  const double spacing = medianEdgeLength(s);
  for (size_t stem : stemsOf(h))
  {
    const StemAxis axis(s, h.roots[stem].points);
    if (!(axis.radius() > 0))
      continue; // a skeleton without thickness (RSML without diameters): no scale, no whorls
    std::vector<std::pair<double, size_t>> nodes;
    for (size_t k = 0; k < h.roots.size(); ++k)
      if (isNodalOf(h.roots[k], h.roots[stem]))
        nodes.emplace_back(nodeHeightOf(s, h.roots[k].points, axis, axis.heightOf(traits[k].base)), k);
    if (nodes.empty())
      continue;
    std::sort(nodes.begin(), nodes.end());
    std::vector<double> heights;
    for (const auto& node : nodes)
      heights.push_back(node.first);
    const std::vector<int32_t> cluster = p.clustering == WhorlClustering::Mixture
      ? mixtureOf(heights, std::max(spacing, p.minimumSpreadFactor * axis.radius()), axis.radius())
      : modesOf(heights, p.bandwidthFactor * axis.radius(), p.valleyRatio);
    for (size_t i = 0; i < nodes.size(); ++i)
      assignment[nodes[i].second] = next + cluster[i];
    next += *std::max_element(cluster.begin(), cluster.end()) + 1;
  }
  return describeWhorls(s, h, traits, assignment);
}

} // namespace toporoot

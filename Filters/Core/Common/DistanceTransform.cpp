#include "DistanceTransform.h"

#include "Parallel.h"

#include <cmath>
#include <limits>

namespace toporoot
{
namespace
{
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// One 1D pass: f[i] = min_j (w (i - j))^2 + g[j], over the n samples of a line
// and, when `outside`, over virtual zero-valued sites at j = -1 and j = n.
// site, value, boundary are scratch arrays of at least n + 2 entries.
void envelope(const float* g, float* f, int64_t n, double w, bool outside, std::vector<double>& site,
  std::vector<double>& value, std::vector<double>& boundary)
{
  // Sites (position, value) with finite value, in increasing position.
  int64_t k = -1;
  auto intersect = [&](double p, double gp, int64_t top) {
    const double q = site[top];
    const double gq = value[top];
    return ((gp + w * w * p * p) - (gq + w * w * q * q)) / (2.0 * w * w * (p - q));
  };
  auto push = [&](double p, double gp) {
    while (k >= 0)
    {
      const double s = intersect(p, gp, k);
      if (s > boundary[k])
      {
        ++k;
        site[k] = p;
        value[k] = gp;
        boundary[k] = s;
        return;
      }
      --k;
    }
    k = 0;
    site[0] = p;
    value[0] = gp;
    boundary[0] = -std::numeric_limits<double>::infinity();
  };
  if (outside)
    push(-1.0, 0.0);
  for (int64_t j = 0; j < n; ++j)
    if (g[j] < kInfinity)
      push(static_cast<double>(j), g[j]);
  if (outside)
    push(static_cast<double>(n), 0.0);
  if (k < 0)
  {
    for (int64_t i = 0; i < n; ++i)
      f[i] = kInfinity;
    return;
  }
  int64_t s = 0;
  for (int64_t i = 0; i < n; ++i)
  {
    while (s < k && boundary[s + 1] < static_cast<double>(i))
      ++s;
    const double d = w * (static_cast<double>(i) - site[s]);
    f[i] = static_cast<float>(d * d + value[s]);
  }
}

// The three separable passes. `load(start, stride, length, line)` fills a
// line and returns false when the line needs no work (all zero: a line of
// target voxels stays zero); `store(start, stride, length, line)` writes it back.
template <typename Load, typename Store>
void separablePasses(const GridDims& dims, const double spacing[3], bool outsideIsTarget,
  Load&& load, Store&& store)
{
  const int64_t nx = dims.nx, ny = dims.ny, nz = dims.nz;
  auto pass = [&](int64_t length, int64_t stride, int64_t lines, auto&& lineStart, double w) {
    parallelFor(lines, [&](int64_t begin, int64_t end) {
      std::vector<float> in(length), out(length);
      std::vector<double> site(length + 3), value(length + 3), boundary(length + 3);
      for (int64_t l = begin; l < end; ++l)
      {
        const int64_t start = lineStart(l);
        if (!load(start, stride, length, in.data()))
          continue;
        envelope(in.data(), out.data(), length, w, outsideIsTarget, site, value, boundary);
        store(start, stride, length, out.data());
      }
    });
  };
  pass(nx, 1, ny * nz, [&](int64_t l) { return l * nx; }, spacing[0]);
  pass(ny, nx, nx * nz, [&](int64_t l) { return (l % nx) + (l / nx) * nx * ny; }, spacing[1]);
  pass(nz, nx * ny, nx * ny, [&](int64_t l) { return l; }, spacing[2]);
}
} // namespace

std::vector<float> squaredDistanceTransform(const uint8_t* mask, const GridDims& dims,
  const double spacing[3], bool target, bool outsideIsTarget)
{
  std::vector<float> dist(static_cast<size_t>(dims.voxelCount()));
  for (int64_t i = 0; i < dims.voxelCount(); ++i)
    dist[i] = ((mask[i] != 0) == target) ? 0.0f : kInfinity;
  separablePasses(dims, spacing, outsideIsTarget,
    [&](int64_t start, int64_t stride, int64_t length, float* line) {
      bool allZero = true;
      for (int64_t i = 0; i < length; ++i)
      {
        line[i] = dist[start + i * stride];
        allZero = allZero && line[i] == 0.0f;
      }
      return !allZero;
    },
    [&](int64_t start, int64_t stride, int64_t length, const float* line) {
      for (int64_t i = 0; i < length; ++i)
        dist[start + i * stride] = line[i];
    });
  return dist;
}

MaskedValues squaredDistanceInside(
  const uint8_t* mask, const GridDims& dims, const double spacing[3], bool outsideIsBackground)
{
  // The background are the targets: their value is 0 before and after every
  // pass, so only the mask's voxels carry numbers, and only they are stored.
  MaskedValues dist(mask, dims);
  std::vector<float>& values = dist.values();
  std::fill(values.begin(), values.end(), kInfinity);
  separablePasses(dims, spacing, outsideIsBackground,
    [&](int64_t start, int64_t stride, int64_t length, float* line) {
      bool any = false;
      for (int64_t i = 0; i < length; ++i)
      {
        const int64_t v = start + i * stride;
        const bool inside = dist.contains(v);
        line[i] = inside ? values[static_cast<size_t>(dist.rank(v))] : 0.0f;
        any = any || inside;
      }
      return any;
    },
    [&](int64_t start, int64_t stride, int64_t length, const float* line) {
      for (int64_t i = 0; i < length; ++i)
      {
        const int64_t v = start + i * stride;
        if (dist.contains(v))
          values[static_cast<size_t>(dist.rank(v))] = line[i];
      }
    });
  return dist;
}

} // namespace toporoot

#include "ThresholdPlateau.h"

#include <algorithm>
#include <cmath>

namespace toporoot
{
namespace
{
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Largest |x - median| / median over [first, last] of `value`; a count
// (`whole`) may be one off whatever its size (one root in eight is no change
// of the method).
template <typename Value>
double spread(const std::vector<SweepPoint>& sweep, size_t first, size_t last, Value value, bool whole)
{
  std::vector<double> v;
  for (size_t i = first; i <= last; ++i)
    v.push_back(value(sweep[i]));
  const double m = median(v);
  double worst = 0;
  for (double x : v)
  {
    const double off = std::abs(x - m) - (whole ? 1.0 : 0.0);
    worst = std::max(worst, off <= 0 ? 0.0 : m > 0 ? off / m : 1.0);
  }
  return worst;
}
} // namespace

Plateau findPlateau(const std::vector<SweepPoint>& sweep, double tolerance, size_t shortest)
{
  Plateau best;
  double bestSpread = 0;
  for (size_t a = 0; a < sweep.size(); ++a)
    for (size_t b = a; b < sweep.size() && !sweep[b].failed && !sweep[a].failed; ++b)
    {
      const double nodal = spread(sweep, a, b, [](const SweepPoint& p) { return p.nodalRoots; }, true);
      const double length = spread(sweep, a, b, [](const SweepPoint& p) { return p.totalLength; }, false);
      if (nodal > tolerance || length > tolerance)
        break;
      const size_t n = b - a + 1;
      const double total = nodal + length;
      if (n < shortest)
        continue;
      const size_t have = best.found ? best.last - best.first + 1 : 0;
      if (!best.found || n > have || (n == have && total < bestSpread))
      {
        best.found = true;
        best.first = a;
        best.last = b;
        best.chosen = a + (n - 1) / 2;
        best.nodalSpread = nodal;
        best.lengthSpread = length;
        bestSpread = total;
      }
    }
  return best;
}

} // namespace toporoot

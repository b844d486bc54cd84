#include "KernelDensity.h"

#include <algorithm>
#include <cmath>

namespace toporoot
{

GridDensity gaussianDensity(const std::vector<double>& samples, double sigma)
{
  GridDensity d;
  if (samples.empty() || !(sigma > 0) || !std::isfinite(sigma))
    return d;
  const auto [lowIt, highIt] = std::minmax_element(samples.begin(), samples.end());
  d.low = *lowIt - 3 * sigma;
  d.step = sigma / 10;
  const size_t cells = static_cast<size_t>(std::ceil((*highIt + 3 * sigma - d.low) / d.step)) + 1;
  d.values.assign(cells, 0.0);
  for (double x : samples)
  {
    const size_t from = static_cast<size_t>(std::max(0.0, std::floor((x - 4 * sigma - d.low) / d.step)));
    const size_t to = std::min(cells - 1, static_cast<size_t>(std::ceil((x + 4 * sigma - d.low) / d.step)));
    for (size_t i = from; i <= to; ++i)
    {
      const double u = (d.position(i) - x) / sigma;
      d.values[i] += std::exp(-0.5 * u * u);
    }
  }
  return d;
}

} // namespace toporoot

// A Gaussian kernel density of values along a line, sampled on a grid: what
// the whorls (modes of the nodal roots' nodes) and the soil line (the rise
// of the laterals' bases) are read from.
#pragma once

#include <cstddef>
#include <vector>

namespace toporoot
{

struct GridDensity
{
  double low = 0;  // the first cell's position
  double step = 0; // between cells
  std::vector<double> values;
  double position(size_t cell) const { return low + static_cast<double>(cell) * step; }
};

/// Sum over `samples` of exp(-u^2 / 2), u = (x - sample) / sigma, on cells a
/// tenth of sigma apart from 3 sigma below the least sample to 3 sigma above
/// the largest; each kernel cut at 4 sigma (where it is below 3.4e-4 of its
/// peak). Empty without samples or for sigma <= 0.
GridDensity gaussianDensity(const std::vector<double>& samples, double sigma);

} // namespace toporoot

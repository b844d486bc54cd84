#include "Histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace toporoot
{

Histogram::Histogram(ScalarField field, int64_t count)
{
  if (count <= 0)
    throw std::invalid_argument("histogram of no values");
  // Values are read as float, the type the thresholds were always compared in.
  field.visit([&](const auto* values) {
    using Value = std::remove_cv_t<std::remove_pointer_t<decltype(values)>>;
    float lo = static_cast<float>(values[0]), hi = lo;
    // Integer types are whole numbers as floats too (to 2^24, and the span
    // test below takes larger ones to 256 bins): no test per voxel.
    bool integral = true;
    for (int64_t i = 0; i < count; ++i)
    {
      const float v = static_cast<float>(values[i]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      if (!std::is_integral<Value>::value)
        integral = integral && v == std::floor(v);
    }
    const double span = static_cast<double>(hi) - lo;
    int64_t bins;
    if (integral && span < (1 << 20))
    {
      this->Width = 1.0;
      bins = static_cast<int64_t>(span) + 1;
    }
    else
    {
      // Like an 8-bit scan of the same range: 256 levels, the minimum at the
      // lower edge of the first and the maximum at the lower edge of the last.
      bins = 256;
      this->Width = span > 0 ? span / (bins - 1) : 1.0;
    }
    this->Level = this->Width;
    this->Minimum = lo;
    this->Counts.assign(static_cast<size_t>(bins), 0);
    this->Smallest.assign(static_cast<size_t>(bins), hi);
    // Whole numbers in unit bins: the bin is the offset from the minimum,
    // what binOf() computes, without its division and floor per voxel.
    const bool unitBins = integral && this->Width == 1.0;
    for (int64_t i = 0; i < count; ++i)
    {
      const float v = static_cast<float>(values[i]);
      const int64_t b = unitBins ? static_cast<int64_t>(v - lo) : this->binOf(v);
      ++this->Counts[b];
      this->Smallest[b] = std::min(this->Smallest[b], v);
    }
  });
  this->Cumulative.resize(this->Counts.size());
  int64_t running = 0;
  for (size_t b = 0; b < this->Counts.size(); ++b)
  {
    running += this->Counts[b];
    this->Cumulative[b] = static_cast<double>(running) / count;
  }
}

int64_t Histogram::binOf(double value) const
{
  // Float data on a lattice (a scan divided by 255) sits at bin edges up to
  // rounding; a ten-thousandth of a bin keeps each value in its own bin.
  const double b = std::floor((value - this->Minimum) / this->Width + 1e-4);
  return std::clamp<int64_t>(static_cast<int64_t>(b), 0, this->binCount() - 1);
}

double Histogram::mode() const
{
  const auto it = std::max_element(this->Counts.begin(), this->Counts.end());
  return this->binValue(it - this->Counts.begin());
}

double autoNeighbourhoodThreshold(const Histogram& h, double shapeThreshold)
{
  const int64_t s = h.binOf(shapeThreshold);
  const double target = h.cdf(s) - 0.01;
  int64_t b = s - 1;
  while (b > 0 && h.cdf(b) >= target)
    --b;
  const double n = std::max(h.binValue(std::max<int64_t>(b, 0)), h.mode() + 3 * h.level());
  return std::min(n, shapeThreshold);
}

double autoKernelThreshold(const Histogram& h, double shapeThreshold)
{
  const int64_t s = h.binOf(shapeThreshold);
  const double target = h.cdf(s) + 0.001;
  int64_t b = s + 1;
  while (b < h.binCount() - 1 && h.cdf(b) <= target)
    ++b;
  return std::max(h.binValue(std::min(b, h.binCount() - 1)), shapeThreshold);
}

double autoShapeThreshold(const Histogram& h)
{
  const int64_t bins = h.binCount();
  // Class weights and means from the cumulative distribution; bin centres
  // are represented by their index (the bins are of equal width).
  double total = 0;
  for (int64_t b = 0; b < bins; ++b)
    total += (h.cdf(b) - (b > 0 ? h.cdf(b - 1) : 0)) * static_cast<double>(b);
  double weight = 0, sum = 0, best = -1;
  int64_t split = -1;
  for (int64_t b = 0; b + 1 < bins; ++b)
  {
    const double p = h.cdf(b) - (b > 0 ? h.cdf(b - 1) : 0);
    weight += p;
    sum += p * static_cast<double>(b);
    if (weight <= 0 || weight >= 1)
      continue;
    const double between = (total * weight - sum) * (total * weight - sum) / (weight * (1 - weight));
    if (between > best)
      best = between, split = b;
  }
  if (split < 0)
    throw std::invalid_argument("the image is constant: there is no threshold to choose");
  int64_t upper = split + 1;
  while (upper + 1 < bins && h.cdf(upper) == h.cdf(upper - 1))
    ++upper; // the first non-empty bin of the upper class
  return h.binValue(upper);
}

} // namespace toporoot

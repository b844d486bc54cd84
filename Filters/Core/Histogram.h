// Intensity histogram and the automatic choice of the N and K thresholds.
#pragma once

#include <cstdint>
#include <vector>

namespace toporoot
{

/// Histogram of an image, with one bin per integer when the values are whole
/// numbers spanning at most 2^20 levels, otherwise 4096 equal bins.
class Histogram
{
public:
  Histogram(const float* values, int64_t count);

  int64_t binCount() const { return static_cast<int64_t>(this->Counts.size()); }
  /// Value represented by a bin (its lower edge; the integer itself for integer bins).
  double binValue(int64_t bin) const { return this->Minimum + bin * this->Width; }
  int64_t binOf(double value) const;
  /// Fraction of values <= binValue(bin) (for integer bins: <= that integer).
  double cdf(int64_t bin) const { return this->Cumulative[bin]; }
  /// The most frequent value.
  double mode() const;

private:
  double Minimum = 0;
  double Width = 1;
  std::vector<int64_t> Counts;
  std::vector<double> Cumulative;
};

/// The rules of the original TopoRoot tool (DESIGN.md): N is the first value
/// below S where CDF < CDF(S) - 0.01, but at least mode + 3 (and at most S);
/// K is the first value above S where CDF > CDF(S) + 0.001 (at most the maximum).
double autoNeighbourhoodThreshold(const Histogram& h, double shapeThreshold);
double autoKernelThreshold(const Histogram& h, double shapeThreshold);

} // namespace toporoot

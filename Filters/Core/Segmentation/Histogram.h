// Intensity histogram and the automatic choice of the N and K thresholds.
#pragma once

#include "ScalarField.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// Histogram of an image, with one bin per integer when the values are whole
/// numbers spanning at most 2^20 levels (8- and 16-bit scans), otherwise 256
/// equal bins over the value range, as if the data were an 8-bit scan of it
/// (so the automatic thresholds below do not depend on the data's scale).
class Histogram
{
public:
  Histogram(ScalarField values, int64_t count);

  int64_t binCount() const { return static_cast<int64_t>(this->Counts.size()); }
  /// Value represented by a bin: the smallest value in it (the integer itself
  /// for integer bins), or its lower edge when empty. Thresholding at it
  /// keeps exactly the values of this bin and the ones above.
  double binValue(int64_t bin) const
  {
    return this->Counts[bin] ? this->Smallest[bin] : this->Minimum + bin * this->Width;
  }
  int64_t binOf(double value) const;
  /// Fraction of values <= binValue(bin) (for integer bins: <= that integer).
  double cdf(int64_t bin) const { return this->Cumulative[bin]; }
  /// The most frequent value.
  double mode() const;
  /// One intensity level, the width of a bin: 1 for whole-number data, and
  /// 1/255 of the value range for other data (float, [0, 1] probability maps).
  double level() const { return this->Level; }

private:
  double Minimum = 0;
  double Width = 1;
  double Level = 1;
  std::vector<int64_t> Counts;
  std::vector<float> Smallest; // per bin
  std::vector<double> Cumulative;
};

/// The rules of the original TopoRoot tool (DESIGN.md): N is the first value
/// below S where CDF < CDF(S) - 0.01, but at least mode + 3 levels (and at
/// most S); K is the first value above S where CDF > CDF(S) + 0.001 (at most
/// the maximum). The original works on 8-bit scans, where a level is 1; on
/// non-integer data a level is 1/255 of the range (Histogram::level), so that
/// a scan, the scan divided by 255 and any affine rescaling of it get the
/// same segmentations.
double autoNeighbourhoodThreshold(const Histogram& h, double shapeThreshold);
double autoKernelThreshold(const Histogram& h, double shapeThreshold);

/// Otsu's threshold (the split of the histogram into two classes of largest
/// between-class variance), as the value of the first bin of the upper
/// class: {I >= S} is the bright class. The automatic S of the one-click
/// analysis; on the CT root crown it gives 14 (the hand-picked S is 15).
/// Throws std::invalid_argument for a constant image.
double autoShapeThreshold(const Histogram& h);

} // namespace toporoot

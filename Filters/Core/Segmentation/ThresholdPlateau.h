// Where an analysis is stable against its threshold: the plateau of a sweep.
#pragma once

#include <cstddef>
#include <vector>

namespace toporoot
{

/// One analysis of a sweep: the threshold and what it gave.
struct SweepPoint
{
  double threshold = 0;
  double nodalRoots = 0, roots = 0, totalLength = 0;
  bool failed = false;
};

struct Plateau
{
  bool found = false;
  size_t first = 0, last = 0; // indices into the sweep, inclusive
  size_t chosen = 0;          // its middle
  /// The largest relative deviation, within the plateau, of the nodal root
  /// count and of the total length from their medians over it.
  double nodalSpread = 0, lengthSpread = 0;
};

/// The longest run of consecutive analyses (thresholds in increasing
/// order; failed ones break runs) whose nodal root counts and total lengths
/// all lie within `tolerance` (relative) of their medians over the run (a
/// count may also be one root off), of
/// at least `shortest` analyses; ties go to the run with the smaller spread.
/// The chosen threshold is the run's middle one (the lower of two).
Plateau findPlateau(const std::vector<SweepPoint>& sweep, double tolerance = 0.1, size_t shortest = 3);

} // namespace toporoot

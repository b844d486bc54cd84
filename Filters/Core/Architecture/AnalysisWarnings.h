// What makes a whole analysis doubtful, in sentences that say what to try.
#pragma once

#include "RootSkeleton.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace toporoot
{

/// The figures of one analysis that the warnings are drawn from.
struct AnalysisFigures
{
  std::array<int64_t, 3> bettiAfter{ 1, 0, 0 }; // of the segmentation
  bool timeLimitReached = false;
  double timeLimit = 0;                         // seconds
  double shapeThreshold = 0, neighbourhoodThreshold = 0, kernelThreshold = 0;
  bool integerScan = false;                     // grey levels one apart
  bool automaticNeighbourhood = false, automaticKernel = false;
  int64_t componentsDropped = 0;
  double lengthDropped = 0, lengthKept = 0;     // of the skeleton, world units
  bool taproot = false;
  bool stemTopAtBorder = false;                 // within a stem radius of the image's border
  Point3 growth{ 0, 0, 1 };                     // unit
  bool growthGiven = false;
  int64_t roots = 0;                            // levels >= 1
};

/// One sentence per doubt, each with what to try: handles or cavities left
/// by the simplification, its time limit reached, a margin N or K of one
/// grey level, much of the skeleton left out as pieces not connected to the
/// root system, a stem cut by the image's border, a plant lying sideways (its
/// growth direction nearer x or y than the slice axis z), no roots found.
std::vector<std::string> analysisWarnings(const AnalysisFigures& f);

} // namespace toporoot

// analyze --sweep: the analysis over a range of shape thresholds S (and of
// the margins N and K), the plateau where its results hold, and S chosen in it.
#pragma once

#include "JsonObject.h"

#include "ThresholdPlateau.h"

#include <string>
#include <vector>

class vtkRootAnalysis;

namespace toporootcli
{

struct SweepRange
{
  double from = 0, to = 0, step = 1;
};

/// "from:to:step" (step > 0, from <= to, at most 200 values); UsageError otherwise.
SweepRange parseSweepRange(const std::string& text);

struct SweepRow
{
  std::string varied; // "S", "N" or "K"
  double s = 0, n = 0, k = 0;
  toporoot::SweepPoint point;
  double b0 = 0, b1 = 0, b2 = 0;
  double seconds = 0;
  std::string error;
};

struct SweepReport
{
  std::vector<SweepRow> rows;
  toporoot::Plateau plateau; // over the rows varying S
  double chosenS = 0;
  bool chosen = false;
};

/// Runs `analysis` (its input connected, its options set) for each S of
/// `range` (N and K as set: fixed when given, from the histogram at each S
/// otherwise), finds the plateau of the nodal root count and total length
/// (within 10 %), then, with `margins`, for N and K each at five values
/// around their value at the plateau's S (one `range.step` apart), keeping
/// the other two. The analysis is left configured as it was (its S
/// restored). Progress: one line per analysis on stderr.
SweepReport runThresholdSweep(vtkRootAnalysis* analysis, const SweepRange& range, bool margins, bool progress);

/// sweep.csv (one row per analysis) and sweep.svg (nodal roots, roots and
/// total length against S, the plateau shaded, the chosen S marked).
void writeSweep(const SweepReport& report, const std::string& folder);

/// The report for summary.json.
JsonObject sweepJson(const SweepReport& report);

} // namespace toporootcli

#include "AnalysisWarnings.h"

#include <cmath>
#include <sstream>

namespace toporoot
{
namespace
{
std::string number(double v)
{
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}
} // namespace

std::vector<std::string> analysisWarnings(const AnalysisFigures& f)
{
  std::vector<std::string> w;
  const int64_t b1 = f.bettiAfter[1], b2 = f.bettiAfter[2];
  if (b1 > 0 || b2 > 0)
    w.push_back(std::to_string(b1) + " handles and " + std::to_string(b2) +
      " cavities remain in the segmentation (Betti " + std::to_string(f.bettiAfter[0]) + "/" + std::to_string(b1) +
      "/" + std::to_string(b2) + "); cycle breaking cut the handles on the skeleton, where a cut may split a "
      "root: wider margins (N lower, K higher) let the simplification remove them.");
  if (f.timeLimitReached)
    w.push_back("the simplification reached its time limit (" + number(f.timeLimit) +
      " s) before it finished, so its result is its local search's best so far: raise --time-limit, or narrow "
      "N and K around S.");
  if (f.integerScan && f.kernelThreshold - f.shapeThreshold <= 1)
    w.push_back(std::string("K (") + number(f.kernelThreshold) + ") is " +
      (f.kernelThreshold == f.shapeThreshold ? "S itself" : "one grey level above S (" + number(f.shapeThreshold) + ")") +
      (f.automaticKernel ? ", as the histogram put it" : "") +
      ", so almost nothing is safe from cuts and roots may be cut where they touch: give --K a few grey levels "
      "above S.");
  if (f.integerScan && f.shapeThreshold - f.neighbourhoodThreshold <= 1)
    w.push_back(std::string("N (") + number(f.neighbourhoodThreshold) + ") is " +
      (f.neighbourhoodThreshold == f.shapeThreshold ? "S itself"
                                                    : "one grey level below S (" + number(f.shapeThreshold) + ")") +
      (f.automaticNeighbourhood ? ", as the histogram put it" : "") +
      ", so gaps in thin roots cannot be filled: give --N a few grey levels below S.");
  const double total = f.lengthKept + f.lengthDropped;
  if (total > 0 && f.lengthDropped > 0.05 * total)
    w.push_back(number(100 * f.lengthDropped / total) + " % of the skeleton's length (" +
      std::to_string(f.componentsDropped) + " pieces) is not connected to the root system and was left out: "
      "a lower N joins pieces across gaps, a lower S keeps thin roots whole.");
  if (f.stemTopAtBorder)
    w.push_back(std::string("the ") + (f.taproot ? "primary root's" : "stem's") +
      " top touches the image's border, so it may go on outside the image: its length is a lower bound.");
  if (!f.growthGiven && std::abs(f.growth[2]) < std::max(std::abs(f.growth[0]), std::abs(f.growth[1])))
    w.push_back(std::string("the plant lies sideways in the scan: its growth direction (") + number(f.growth[0]) +
      ", " + number(f.growth[1]) + ", " + number(f.growth[2]) +
      ", from the stem) is nearer the image's x or y axis than its slice axis z; angles are measured from it, "
      "so check it, or give --growth.");
  if (f.roots == 0)
    w.push_back("no roots were found beside the " + std::string(f.taproot ? "primary root" : "stem") +
      ": check the threshold S (the roots may be below it) and the voxel size.");
  return w;
}

} // namespace toporoot

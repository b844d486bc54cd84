#include "Grid.h"

#include <stdexcept>

namespace toporoot
{

std::string GridDims::toString() const
{
  return std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
}

Connectivity connectivityFromInt(int value)
{
  if (value == 6)
  {
    return Connectivity::Six;
  }
  if (value == 26)
  {
    return Connectivity::TwentySix;
  }
  throw std::invalid_argument(
    "connectivity must be 6 or 26, got " + std::to_string(value));
}

} // namespace toporoot

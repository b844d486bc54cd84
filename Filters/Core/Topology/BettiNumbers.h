// Betti numbers and Euler characteristic of a binary voxel shape (thesis 2.3).
#pragma once

#include "Grid.h"
#include "Progress.h"

#include <cstdint>
#include <string>

namespace toporoot
{

struct BettiNumbers
{
  int64_t b0 = 0;    // connected components
  int64_t b1 = 0;    // handles (independent tunnels)
  int64_t b2 = 0;    // cavities
  int64_t euler = 0; // chi = b0 - b1 + b2

  int64_t total() const { return b0 + b1 + b2; }
  bool operator==(const BettiNumbers& o) const
  {
    return b0 == o.b0 && b1 == o.b1 && b2 == o.b2 && euler == o.euler;
  }
  bool operator!=(const BettiNumbers& o) const { return !(*this == o); }
  std::string toString() const;
};

/// Euler characteristic of the shape (mask value nonzero) from the cell counts
/// of its cubical complex, chi = k0 - k1 + k2 - k3 (Eq. 2.2). For TwentySix the
/// complex is the closure of the voxel cubes; for Six it is the complex on
/// voxel centres (a cell is present when all voxels at its corners are).
int64_t eulerCharacteristic(const uint8_t* mask, const GridDims& dims, Connectivity c);

/// beta0 from the components of the shape, beta2 from the components of the
/// background that do not reach the grid border (the border is background),
/// beta1 = beta0 + beta2 - chi (Eq. 2.1).
BettiNumbers computeBettiNumbers(const uint8_t* mask, const GridDims& dims, Connectivity c,
  ProgressSink* progress = nullptr);

} // namespace toporoot

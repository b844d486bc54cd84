// Growing or shrinking a voxel mask one simple voxel at a time.
//
// This is the inflation/deflation of the thesis (2.4, 3.4.1, 4.4.3): the kernel
// grows into the shape and the neighbourhood shrinks towards it, each keeping
// its topology, so that what they cannot absorb or give up becomes the
// candidate cuts and fills. The same front erodes {I >= N} onto {I >= S} for
// hollow-stem filling.
#pragma once

#include "Grid.h"
#include "MaskedValues.h"
#include "ScalarField.h"
#include "VoxelArray.h"
#include "VoxelBits.h"
#include "Progress.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace toporoot
{

enum class FrontDirection
{
  Grow,  // add voxels of the region to the mask, highest key first
  Shrink // remove voxels of the region from the mask, lowest key first
};

struct FrontStatistics
{
  int64_t changed = 0;     // voxels added or removed
  int64_t simpleTests = 0; // simple-point tests performed
};

/// The voxels a front may change: all, those of a byte or bit mask or of its
/// complement, or those below a threshold of a scalar field. The last two save
/// the caller a full-grid mask of their own.
class FrontRegion
{
public:
  /// The voxels where `mask` is nonzero; null: every voxel.
  FrontRegion(const uint8_t* mask)
    : Mask(mask)
    , Kind(mask ? Sense::Inside : Sense::All)
  {
  }
  /// The voxels where `mask` is zero.
  static FrontRegion outside(const uint8_t* mask)
  {
    FrontRegion r(mask);
    r.Kind = Sense::Outside;
    return r;
  }
  /// The voxels of `bits`, or those not in it.
  static FrontRegion of(const VoxelBits& bits)
  {
    FrontRegion r(nullptr);
    r.Bits = &bits;
    r.Kind = Sense::InsideBits;
    return r;
  }
  static FrontRegion outside(const VoxelBits& bits)
  {
    FrontRegion r = of(bits);
    r.Kind = Sense::OutsideBits;
    return r;
  }
  /// The voxels whose value (as float, like every comparison of the
  /// algorithms) is below `threshold`.
  static FrontRegion below(ScalarField values, double threshold)
  {
    FrontRegion r(nullptr);
    r.Values = values;
    r.Threshold = threshold;
    r.Kind = Sense::Below;
    return r;
  }
  bool contains(int64_t i) const
  {
    switch (this->Kind)
    {
      case Sense::All:
        return true;
      case Sense::Inside:
        return this->Mask[i] != 0;
      case Sense::Outside:
        return this->Mask[i] == 0;
      case Sense::InsideBits:
        return this->Bits->test(i);
      case Sense::OutsideBits:
        return !this->Bits->test(i);
      case Sense::Below:
        return this->Values[i] < this->Threshold;
    }
    return false;
  }

private:
  enum class Sense
  {
    All,
    Inside,
    Outside,
    InsideBits,
    OutsideBits,
    Below
  };
  const uint8_t* Mask = nullptr;
  const VoxelBits* Bits = nullptr;
  ScalarField Values;
  double Threshold = 0;
  Sense Kind = Sense::All;
};

/// Changes voxels of `region` (null: every voxel) in `mask` (nonzero = in the
/// mask) while the change keeps the topology of the mask: a voxel changes
/// only when it is a simple point of the current mask and `keep` (if given)
/// does not hold it back. Voxels are taken in order of `key` (highest first
/// when growing, lowest first when shrinking; ties by index), and a voxel
/// that did not change is tested again whenever one of its 26 neighbours
/// changes, so at the end no voxel of the region can change. Voxels outside
/// `region` never change. Throws Aborted on request.
FrontStatistics propagateFront(std::vector<uint8_t>& mask, const FrontRegion& region, ScalarField key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t index)>& keep = {});
/// The same on a mask handed over to VTK later (the simplification's classes).
FrontStatistics propagateFront(VoxelArray<uint8_t>& mask, const FrontRegion& region, ScalarField key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t index)>& keep = {});
/// The same with keys stored on a mask's voxels only (voxels outside it key 0).
FrontStatistics propagateFront(std::vector<uint8_t>& mask, const FrontRegion& region,
  const MaskedValues& key, const GridDims& dims, Connectivity connectivity,
  FrontDirection direction, const ProgressRange& progress,
  const std::function<bool(int64_t index)>& keep = {});

} // namespace toporoot

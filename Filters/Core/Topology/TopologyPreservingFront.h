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

/// Changes voxels of `region` (null: every voxel) in `mask` (nonzero = in the
/// mask) while the change keeps the topology of the mask: a voxel changes
/// only when it is a simple point of the current mask and `keep` (if given)
/// does not hold it back. Voxels are taken in order of `key` (highest first
/// when growing, lowest first when shrinking; ties by index), and a voxel
/// that did not change is tested again whenever one of its 26 neighbours
/// changes, so at the end no voxel of the region can change. Voxels outside
/// `region` never change. Throws Aborted on request.
FrontStatistics propagateFront(std::vector<uint8_t>& mask, const uint8_t* region, ScalarField key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t index)>& keep = {});
/// The same with keys stored on a mask's voxels only (voxels outside it key 0).
FrontStatistics propagateFront(std::vector<uint8_t>& mask, const uint8_t* region,
  const MaskedValues& key, const GridDims& dims, Connectivity connectivity,
  FrontDirection direction, const ProgressRange& progress,
  const std::function<bool(int64_t index)>& keep = {});

} // namespace toporoot

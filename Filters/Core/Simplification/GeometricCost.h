// What it costs, geometrically, to flip a voxel (cut it away or fill it in).
#pragma once

#include "Grid.h"
#include "ScalarField.h"

#include <cstdint>
#include <string>

namespace toporoot
{

enum class GeometricCostType
{
  Unit,              // every voxel costs 1: the number of voxels changed
  IntensityDistance, // |I - S|: flipping a voxel far from the threshold costs more (default)
  GradientMagnitude  // |grad I|: cutting or filling across strong edges costs more
};

/// "unit", "intensity" or "gradient"; throws std::invalid_argument otherwise.
GeometricCostType geometricCostFromName(const std::string& name);
const char* geometricCostName(GeometricCostType type);

/// Per-voxel cost, evaluated on demand (only candidate voxels are ever asked).
class GeometricCost
{
public:
  /// `intensity` may be empty for Unit. Spacing is used by the gradient.
  GeometricCost(GeometricCostType type, ScalarField intensity, const GridDims& dims,
    const double spacing[3], double shapeThreshold);

  double at(int64_t index) const;

private:
  GeometricCostType Type;
  ScalarField Intensity;
  GridDims Dims;
  double Spacing[3];
  double Threshold;
};

} // namespace toporoot

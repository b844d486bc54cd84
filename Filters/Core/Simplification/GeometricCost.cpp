#include "GeometricCost.h"

#include <cmath>
#include <stdexcept>

namespace toporoot
{

GeometricCostType geometricCostFromName(const std::string& name)
{
  if (name == "unit")
    return GeometricCostType::Unit;
  if (name == "intensity")
    return GeometricCostType::IntensityDistance;
  if (name == "gradient")
    return GeometricCostType::GradientMagnitude;
  throw std::invalid_argument("geometric cost must be unit, intensity or gradient, not '" + name + "'");
}

const char* geometricCostName(GeometricCostType type)
{
  switch (type)
  {
    case GeometricCostType::Unit:
      return "unit";
    case GeometricCostType::IntensityDistance:
      return "intensity";
    case GeometricCostType::GradientMagnitude:
      return "gradient";
  }
  return "?";
}

GeometricCost::GeometricCost(GeometricCostType type, ScalarField intensity,
  const GridDims& dims, const double spacing[3], double shapeThreshold)
  : Type(type)
  , Intensity(intensity)
  , Dims(dims)
  , Spacing{ spacing[0], spacing[1], spacing[2] }
  , Threshold(shapeThreshold)
{
  if (type != GeometricCostType::Unit && !intensity)
    throw std::invalid_argument("this geometric cost needs intensities");
}

double GeometricCost::at(int64_t index) const
{
  switch (this->Type)
  {
    case GeometricCostType::Unit:
      return 1.0;
    case GeometricCostType::IntensityDistance:
      return std::fabs(static_cast<double>(this->Intensity[index]) - this->Threshold);
    case GeometricCostType::GradientMagnitude:
    {
      const GridDims& d = this->Dims;
      const int64_t x = index % d.nx, y = (index / d.nx) % d.ny, z = index / (d.nx * d.ny);
      const int64_t c[3] = { x, y, z };
      const int64_t n[3] = { d.nx, d.ny, d.nz };
      const int64_t stride[3] = { 1, d.nx, d.nx * d.ny };
      double g2 = 0;
      for (int a = 0; a < 3; ++a)
      {
        // Central differences inside, one-sided at the border.
        const int64_t lo = c[a] > 0 ? index - stride[a] : index;
        const int64_t hi = c[a] + 1 < n[a] ? index + stride[a] : index;
        const double steps = static_cast<double>((hi - lo) / stride[a]);
        if (steps == 0)
          continue;
        const double g =
          (double(this->Intensity[hi]) - double(this->Intensity[lo])) / (steps * this->Spacing[a]);
        g2 += g * g;
      }
      return std::sqrt(g2);
    }
  }
  return 1.0;
}

} // namespace toporoot

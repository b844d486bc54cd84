// Binary morphology with a Euclidean ball, through the exact distance transform.
#pragma once

#include "Grid.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// Voxels whose whole ball of radius r (world units) lies in the shape; the
/// world beyond the grid is background.
std::vector<uint8_t> erodeBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r);
/// Voxels within distance r of the shape.
std::vector<uint8_t> dilateBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r);
/// dilate(erode(shape)): removes parts thinner than the ball.
std::vector<uint8_t> openBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r);
/// erode(dilate(shape)): fills gaps narrower than the ball.
std::vector<uint8_t> closeBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r);

} // namespace toporoot

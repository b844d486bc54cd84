// Connected components of a voxel set, by union-find over runs along x.
#pragma once

#include "Grid.h"
#include "SparseVoxelMap.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// Components of the voxels whose membership (mask value nonzero) equals
/// `member`. With `borderJoinsOutside`, every voxel on the grid border is
/// joined to one extra "outside" component, which always exists: this is the
/// background convention (the world beyond the grid is background), used to
/// tell cavities from the outer background.
class ConnectedComponents
{
public:
  ConnectedComponents(const uint8_t* mask, const GridDims& dims, bool member,
    Connectivity adjacency, bool borderJoinsOutside = false);

  /// Components of the voxels whose value equals `value` exactly.
  static ConnectedComponents ofValue(const uint8_t* values, const GridDims& dims, uint8_t value,
    Connectivity adjacency, bool borderJoinsOutside = false);

  /// Number of components, the outside one included when present.
  int64_t count() const { return this->Count; }

  /// Per voxel: component label in [0, count) for members, -1 elsewhere.
  /// Labels follow the order of first voxels (the outside component, if any, is 0).
  std::vector<int32_t> labels() const;

  /// Writes label + offset into `out` at member voxels; other voxels are untouched.
  void paintLabels(int32_t* out, int32_t offset) const;
  void paintLabels(SparseVoxelMap<int32_t>& out, int32_t offset) const;

  /// Voxel count per label (same labelling as labels()).
  std::vector<int64_t> sizes() const;

  /// Calls visit(first voxel index, last voxel index, label) for every run of
  /// member voxels along x, in voxel order. Cheaper than labels() when only
  /// per-component facts are needed.
  template <typename Visit>
  void forEachRun(Visit&& visit) const
  {
    const int64_t rows = this->Dims.ny * this->Dims.nz;
    for (int64_t row = 0; row < rows; ++row)
      for (int64_t r = this->RowStart[row]; r < this->RowStart[row + 1]; ++r)
        visit(row * this->Dims.nx + this->Runs[r].x0, row * this->Dims.nx + this->Runs[r].x1,
          this->RunLabel[r]);
  }

private:
  struct Run
  {
    int32_t x0; // first voxel
    int32_t x1; // last voxel (inclusive)
  };

  ConnectedComponents(const GridDims& dims, bool borderJoinsOutside);
  void label(Connectivity adjacency);
  uint32_t find(uint32_t node);
  void unite(uint32_t a, uint32_t b);
  template <typename Scan>
  void extractRuns(Scan&& scan);
  void joinRows(int64_t row, int64_t otherRow, int overlapSlack);
  void assignLabels();

  GridDims Dims;
  bool HasOutside;
  std::vector<Run> Runs;
  std::vector<int64_t> RowStart; // runs of row r are [RowStart[r], RowStart[r+1])
  std::vector<uint32_t> Parent;  // union-find over runs (+1 outside node)
  std::vector<int32_t> RunLabel;
  int64_t Count = 0;
};

} // namespace toporoot

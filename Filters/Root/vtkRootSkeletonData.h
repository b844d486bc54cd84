/**
 * @class   vtkRootSkeletonData
 * @brief   Moves skeletons between vtkPolyData and the core's RootSkeleton.
 *
 * The architecture filters read polylines (our skeleton's branches, another
 * tool's single edges, a hierarchy's roots) with a point array Radius, and
 * write their results back as polydata with the input's points first, so a
 * point keeps its id from the skeleton to the hierarchy.
 */
#ifndef vtkRootSkeletonData_h
#define vtkRootSkeletonData_h

#include "TopoRootFiltersRootModule.h" // for export macro

#include "RootHierarchy.h"
#include "RootSkeleton.h"

#include "vtkType.h" // for vtkIdType

#include <map>
#include <string>
#include <vector>

class vtkPolyData;
class vtkPointData;

class TOPOROOTFILTERSROOT_EXPORT vtkRootSkeletonData
{
public:
  /// Points, the point array Radius (zero radii when absent and
  /// `requireRadius` is false) and every line/polyline cell. Returns false
  /// with a sentence in `error` for input that is not a skeleton.
  static bool ToCore(vtkPolyData* input, toporoot::RootSkeleton& out, std::string& error,
    bool requireRadius = true);

  /// A hierarchy as vtkRootHierarchy or vtkRSMLReader write it: one polyline
  /// per root with cell data Level, RootId, ParentRootId (cells with
  /// StemRegion = 1 are left out), point data Radius (zero when absent), and
  /// field data GrowthDirection (else taken from the stem, base to end, or
  /// from the first root without parent). Returns false with a sentence in
  /// `error` for anything else.
  static bool HierarchyToCore(vtkPolyData* input, toporoot::RootSkeleton& skeleton,
    toporoot::HierarchyResult& hierarchy, std::string& error);

  /// Each root's polyline cell in a hierarchy, by RootId (the stem region's
  /// cells, StemRegion = 1, left out); empty without a RootId cell array.
  static std::map<int32_t, vtkIdType> GetRootCells(vtkPolyData* hierarchy);

  /// Points of `s` into `output`; point data of `input` copied through
  /// `sourcePoint` (output point i takes input point sourcePoint[i]; identity when empty).
  static void CopyPoints(const toporoot::RootSkeleton& s, vtkPolyData* input,
    const std::vector<int32_t>& sourcePoint, vtkPolyData* output);

  /// Writes hierarchy `h` of the points already in `output` as
  /// vtkRootHierarchy documents it: point data Level, RootId, LevelColour;
  /// one polyline per root, then the stem region's parts (cell data Level,
  /// RootId, ParentRootId, StemRegion, LevelColour); field data
  /// GrowthDirection, GrowthFromSkeleton, Stems, Levels, RootsPerLevel.
  static void AddHierarchy(const toporoot::HierarchyResult& h, vtkPolyData* output);

  /// Points and the point array Radius of `s` into `output`.
  static void FromCore(const toporoot::RootSkeleton& s, vtkPolyData* output);

  /// The thesis' level colours (Fig. 3.9), the one source of LevelColour and
  /// of the ParaView plugin's default colour map for Level: stem dark blue,
  /// nodal light blue, then green, orange, red, and dark red for level 5 and
  /// beyond; grey for a negative (unassigned) level.
  static void GetLevelColour(int level, unsigned char rgb[3]);
  /// "stem", "nodal", "lateral 1" (level 2), "lateral 2" ...; "unassigned" below 0.
  static std::string GetLevelName(int level);
  /// Levels with a colour of their own (0 .. NumberOfLevelColours - 1).
  static constexpr int NumberOfLevelColours = 6;
};

#endif

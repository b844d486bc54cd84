// The skeleton files of the original TopoRoot tool: an ASCII PLY (vertex
// properties such as bt2, level, radius, x, y, z; edges vertex1 vertex2) and
// its annotation file (stem path, stem region, roots with their levels).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace toporoot
{

struct TopoRootPly
{
  std::vector<std::string> vertexProperties;    // in file order
  std::vector<std::vector<double>> vertexValues; // per property, per vertex
  std::vector<std::pair<int32_t, int32_t>> edges;
  int64_t declaredVertices = 0, declaredEdges = 0;

  /// The values of a vertex property, or nullptr.
  const std::vector<double>* property(const std::string& name) const;
};

struct TopoRootAnnotations
{
  bool present = false;
  std::vector<int32_t> stemPath, stemRegion;
  std::vector<std::pair<int32_t, std::vector<int32_t>>> roots; // (level, vertex ids)
  std::map<int32_t, int64_t> rootsPerLevel;
};

/// Reads `path`; throws std::runtime_error with one sentence naming the file
/// and the problem (not PLY, not ASCII, no x/y/z, counts that the body does
/// not hold, an edge to a vertex that does not exist).
TopoRootPly readTopoRootPly(const std::string& path);

/// The annotation file next to a PLY: "name.ply" -> "name-annotations.txt".
std::string annotationPathFor(const std::string& plyPath);

/// Reads an annotation file (absent: present = false); throws
/// std::runtime_error on a malformed one. Ids are checked against `vertices`.
TopoRootAnnotations readTopoRootAnnotations(const std::string& path, int64_t vertices);

} // namespace toporoot

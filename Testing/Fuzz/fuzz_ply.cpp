// The TopoRoot PLY skeleton and its annotation file, then (for skeletons of
// up to 400 vertices) the whole architecture stage on what was read: cycle
// breaking, hierarchy and traits. Readers throw std::runtime_error and the
// stages std::invalid_argument on bad input; nothing may crash or hang.
#include "CycleBreaking.h"
#include "RootHierarchy.h"
#include "RootTraits.h"
#include "TopoRootPly.h"

#include "FuzzFile.h"

#include <stdexcept>
#include <string>

using namespace toporoot;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t split = text.find("TopoRoot Annotation File");
  const std::string ply = text.substr(0, split), annotations = split == std::string::npos ? "" : text.substr(split);
  const std::string path = fuzzFile("skeleton.ply", reinterpret_cast<const uint8_t*>(ply.data()), ply.size());
  fuzzFile("skeleton-annotations.txt", reinterpret_cast<const uint8_t*>(annotations.data()), annotations.size());
  try
  {
    const TopoRootPly p = readTopoRootPly(path);
    if (!annotations.empty())
      readTopoRootAnnotations(annotationPathFor(path), p.declaredVertices);
    if (p.declaredVertices > 400 || !p.property("radius"))
      return 0;
    RootSkeleton s;
    for (int64_t v = 0; v < p.declaredVertices; ++v)
    {
      s.points.push_back({ (*p.property("x"))[v], (*p.property("y"))[v], (*p.property("z"))[v] });
      s.radius.push_back((*p.property("radius"))[v]);
    }
    for (const auto& [a, b] : p.edges)
      s.polylines.push_back({ a, b });
    for (bool taproot : { false, true })
    {
      try
      {
        CycleBreakingParameters cp;
        cp.taproot = taproot;
        const CycleBreakingResult r = breakCycles(s, cp);
        HierarchyParameters hp;
        hp.taproot = taproot;
        hp.stemPaths = r.stem.paths;
        const HierarchyResult h = computeHierarchy(r.tree, hp);
        computeRootTraits(r.tree, h);
      }
      catch (const std::invalid_argument&)
      {
      }
    }
  }
  catch (const std::runtime_error& e)
  {
    for (const char* c = e.what(); *c; ++c)
      if (static_cast<unsigned char>(*c) < 0x20)
        __builtin_trap(); // a sentence, not raw bytes of the file
  }
  return 0;
}

#include "vtkRootSkeletonData.h"

#include "vtkTopoRootProgress.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

bool vtkRootSkeletonData::ToCore(
  vtkPolyData* input, toporoot::RootSkeleton& out, std::string& error, bool requireRadius)
{
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfLines() == 0)
  {
    error = "The skeleton is empty: it has no polylines.";
    return false;
  }
  vtkDataArray* radius = input->GetPointData()->GetArray("Radius");
  if (!radius && requireRadius)
  {
    error = "The skeleton has no point array 'Radius' (thickness); it comes with TopoRoot Root Skeleton, "
            "the TopoRoot PLY reader and the RSML reader.";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  out.points.resize(static_cast<size_t>(n));
  out.radius.assign(static_cast<size_t>(n), 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, out.points[i].data());
    if (radius)
      out.radius[i] = radius->GetComponent(i, 0);
  }
  out.polylines.clear();
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* ids;
    it->GetCurrentCell(count, ids);
    if (count < 2)
      continue;
    out.polylines.emplace_back(ids, ids + count);
  }
  try
  {
    toporoot::validateSkeleton(out);
  }
  catch (const std::exception& e)
  {
    error = vtkTopoRootProgress::Sentence(e);
    return false;
  }
  return true;
}

void vtkRootSkeletonData::CopyPoints(const toporoot::RootSkeleton& s, vtkPolyData* input,
  const std::vector<int32_t>& sourcePoint, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(s.pointCount());
  for (int32_t i = 0; i < s.pointCount(); ++i)
    points->SetPoint(i, s.points[i].data());
  output->SetPoints(points);
  vtkPointData* in = input->GetPointData();
  vtkPointData* pd = output->GetPointData();
  pd->CopyAllocate(in, s.pointCount());
  for (int32_t i = 0; i < s.pointCount(); ++i)
    pd->CopyData(in, sourcePoint.empty() ? i : sourcePoint[i], i);
}

bool vtkRootSkeletonData::HierarchyToCore(vtkPolyData* input, toporoot::RootSkeleton& skeleton,
  toporoot::HierarchyResult& h, std::string& error)
{
  if (!ToCore(input, skeleton, error, false))
    return false;
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* level = cd->GetArray("Level");
  vtkDataArray* rootId = cd->GetArray("RootId");
  vtkDataArray* parent = cd->GetArray("ParentRootId");
  vtkDataArray* region = cd->GetArray("StemRegion");
  if (!level || !rootId || !parent)
  {
    error = "The input is not a root hierarchy: it lacks the cell arrays Level, RootId and ParentRootId "
            "(made by TopoRoot Root Hierarchy or the RSML reader).";
    return false;
  }
  if (input->GetNumberOfCells() != input->GetNumberOfLines())
  {
    error = "The hierarchy must hold polylines only.";
    return false;
  }
  h = toporoot::HierarchyResult();
  h.level.assign(skeleton.points.size(), -1);
  h.rootId.assign(skeleton.points.size(), -1);
  std::vector<int32_t> seen;
  size_t line = 0;
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++line)
  {
    const vtkIdType cell = it->GetCurrentCellId();
    vtkIdType count;
    const vtkIdType* ids;
    it->GetCurrentCell(count, ids);
    if (count < 2 || (region && region->GetComponent(cell, 0) != 0))
      continue;
    toporoot::HierarchyRoot root;
    root.id = static_cast<int32_t>(rootId->GetComponent(cell, 0));
    root.level = static_cast<int32_t>(level->GetComponent(cell, 0));
    root.parent = static_cast<int32_t>(parent->GetComponent(cell, 0));
    root.points.assign(ids, ids + count);
    if (std::find(seen.begin(), seen.end(), root.id) != seen.end())
    {
      error = "Root " + std::to_string(root.id) + " has more than one polyline; a hierarchy has one per root.";
      return false;
    }
    seen.push_back(root.id);
    h.stems += root.level == 0;
    h.levels = std::max(h.levels, root.level);
    for (vtkIdType k = 0; k < count; ++k)
      if (k > 0 || root.parent < 0)
      {
        h.level[ids[k]] = root.level;
        h.rootId[ids[k]] = root.id;
      }
    h.roots.push_back(std::move(root));
  }
  if (h.roots.empty())
  {
    error = "The hierarchy has no roots.";
    return false;
  }
  // Growth direction: recorded, or from the stem (or a root without parent).
  vtkDataArray* growth = input->GetFieldData()->GetArray("GrowthDirection");
  toporoot::Point3 g{ 0, 0, 0 };
  if (growth && growth->GetNumberOfComponents() == 3 && growth->GetNumberOfTuples() > 0)
  {
    growth->GetTuple(0, g.data());
    h.growthFromSkeleton = false;
  }
  else
  {
    const toporoot::HierarchyRoot* base = &h.roots[0];
    for (const auto& r : h.roots)
      if (r.level == 0 || (base->level != 0 && r.parent < 0 && r.level < base->level))
        base = &r;
    const auto& a = skeleton.points[base->points.front()];
    const auto& b = skeleton.points[base->points.back()];
    g = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  }
  const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(norm > 0))
  {
    error = "The hierarchy gives no growth direction (its stem or first root has no extent).";
    return false;
  }
  for (int a = 0; a < 3; ++a)
    h.growth[a] = g[a] / norm;
  return true;
}

#include "vtkRootPhantomSource.h"

#include <limits>

#include "vtkRSMLReader.h"
#include "vtkRootSkeletonData.h"
#include "vtkTopoRootArrayRange.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"

#include "PlantRootSystem.h"
#include "RootRasterizer.h"
#include "SyntheticRootSystem.h"

#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <map>
#include <cstring>

vtkStandardNewMacro(vtkRootPhantomSource);

struct vtkRootPhantomSource::Architecture
{
  toporoot::RootSkeleton skeleton; // every root, rendered
  toporoot::HierarchyResult truth; // roots of at least one voxel
  std::vector<int32_t> whorlOf;     // per root of `truth` (1 = the top whorl), -1 when none
  toporoot::RasterGrid grid;
};

namespace
{
// The thesis' truth leaves out roots shorter than one voxel. A root with
// children is kept (its children hang from it); the others are dropped,
// repeatedly, and the ids renumbered in order.
toporoot::HierarchyResult withoutShortRoots(
  const toporoot::RootSkeleton& s, const toporoot::HierarchyResult& h, double shortest)
{
  std::vector<char> keep(h.roots.size(), 1);
  std::vector<int> index(h.roots.size());
  std::vector<int> byId;
  for (size_t k = 0; k < h.roots.size(); ++k)
  {
    if (h.roots[k].id >= static_cast<int>(byId.size()))
      byId.resize(static_cast<size_t>(h.roots[k].id) + 1, -1);
    byId[h.roots[k].id] = static_cast<int>(k);
  }
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<int> children(h.roots.size(), 0);
    for (size_t k = 0; k < h.roots.size(); ++k)
      if (keep[k] && h.roots[k].parent >= 0 && h.roots[k].parent < static_cast<int>(byId.size()) &&
        byId[h.roots[k].parent] >= 0)
        ++children[byId[h.roots[k].parent]];
    for (size_t k = 0; k < h.roots.size(); ++k)
      if (keep[k] && h.roots[k].level > 0 && children[k] == 0 &&
        toporoot::polylineLength(s, h.roots[k].points) < shortest)
        keep[k] = 0, changed = true;
  }
  toporoot::HierarchyResult out = h;
  out.roots.clear();
  out.levels = 0;
  std::vector<int> newId(byId.size(), -1);
  for (size_t k = 0; k < h.roots.size(); ++k)
    if (keep[k])
      newId[h.roots[k].id] = static_cast<int>(out.roots.size()), out.roots.push_back(h.roots[k]);
  std::fill(out.level.begin(), out.level.end(), -1);
  std::fill(out.rootId.begin(), out.rootId.end(), -1);
  for (auto& r : out.roots)
  {
    r.id = newId[r.id];
    r.parent = r.parent >= 0 && r.parent < static_cast<int>(newId.size()) ? newId[r.parent] : -1;
    out.levels = std::max(out.levels, r.level);
    for (size_t i = r.parent < 0 ? 0 : 1; i < r.points.size(); ++i)
    {
      out.level[r.points[i]] = r.level;
      out.rootId[r.points[i]] = r.id;
    }
  }
  return out;
}
} // namespace

vtkRootPhantomSource::vtkRootPhantomSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkRootPhantomSource::~vtkRootPhantomSource() = default;

void vtkRootPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Whorls: " << this->Whorls << "\n";
  os << indent << "NodalRoots: " << this->NodalRoots << "\n";
  os << indent << "MaximumLevel: " << this->MaximumLevel << "\n";
  os << indent << "StemDiameter: " << this->StemDiameter << "\n";
  os << indent << "NodalLengthRange: " << this->NodalLengthRange[0] << " " << this->NodalLengthRange[1] << "\n";
  os << indent << "Species: " << (this->Species == Maize ? "Maize" : this->Species == Taproot ? "Taproot" : "Protocol")
     << "\n";
  os << indent << "ExcavationDepth: " << this->ExcavationDepth << "\n";
  os << indent << "TruthLevelsAsGenerated: " << this->TruthLevelsAsGenerated << "\n";
  os << indent << "SoilLevel: " << this->SoilLevel << "\n";
  os << indent << "RSMLFileName: " << this->RSMLFileName << "\n";
  os << indent << "DefaultRadius: " << this->DefaultRadius << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "Noise: " << this->Noise << "\n";
  os << indent << "Band: " << this->Band << "\n";
  os << indent << "MaximumVoxels: " << this->MaximumVoxels << "\n";
}

vtkPolyData* vtkRootPhantomSource::GetTruth()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkRootPhantomSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

bool vtkRootPhantomSource::MakeArchitecture()
{
  auto a = std::make_unique<Architecture>();
  std::map<int32_t, int32_t> whorlAtTip; // a generated nodal root's whorl, by its tip point
  try
  {
    if (!this->RSMLFileName.empty())
    {
      vtkNew<vtkRSMLReader> reader;
      reader->SetFileName(this->RSMLFileName.c_str());
      reader->Update();
      if (reader->GetErrorCode() || reader->GetOutput()->GetNumberOfPoints() == 0)
      {
        vtkErrorMacro("Cannot read the RSML file '" << this->RSMLFileName << "'.");
        return false;
      }
      std::string error;
      if (!vtkRootSkeletonData::HierarchyToCore(reader->GetOutput(), a->skeleton, a->truth, error))
      {
        vtkErrorMacro(<< error);
        return false;
      }
      const double fallback = this->DefaultRadius > 0 ? this->DefaultRadius : this->VoxelSize;
      for (double& r : a->skeleton.radius)
        if (!(r > 0))
          r = fallback;
      a->skeleton.polylines.clear();
      for (const auto& root : a->truth.roots)
        a->skeleton.polylines.push_back(root.points);
    }
    else if (this->Species != Protocol)
    {
      toporoot::PlantRootParameters p;
      p.species = this->Species == Maize ? toporoot::PlantSpecies::Maize : toporoot::PlantSpecies::Taproot;
      p.seed = static_cast<uint64_t>(this->Seed);
      p.maxLevel = this->MaximumLevel;
      p.excavationDepth = this->ExcavationDepth;
      toporoot::SyntheticRootSystem system = toporoot::makePlantRootSystem(p);
      a->skeleton = std::move(system.skeleton);
      a->truth = std::move(system.hierarchy);
    }
    else
    {
      toporoot::SyntheticRootParameters p;
      p.seed = static_cast<uint64_t>(this->Seed);
      p.whorls = this->Whorls;
      p.nodalRoots = this->NodalRoots;
      p.maxLevel = this->MaximumLevel;
      p.stemDiameter = this->StemDiameter;
      p.nodalLengthMin = this->NodalLengthRange[0];
      p.nodalLengthMax = this->NodalLengthRange[1];
      p.soilLevel = this->SoilLevel >= 0 ? this->SoilLevel : std::numeric_limits<double>::quiet_NaN();
      toporoot::SyntheticRootSystem system = toporoot::makeSyntheticRootSystem(p);
      a->skeleton = std::move(system.skeleton);
      a->truth = std::move(system.hierarchy);
      for (size_t k = 0; k < a->truth.roots.size(); ++k)
        if (!a->truth.roots[k].points.empty())
          whorlAtTip[a->truth.roots[k].points.back()] = system.whorlOf[k];
    }
    // Levels as the method means them: a root from the stem region is nodal.
    if (!this->TruthLevelsAsGenerated)
      toporoot::levelsFromStemRegion(a->skeleton, a->truth);
    a->truth = withoutShortRoots(a->skeleton, a->truth, this->VoxelSize);
    // Whorls follow their roots through the renumbering, by tip point.
    a->whorlOf.assign(a->truth.roots.size(), -1);
    for (size_t k = 0; k < a->truth.roots.size(); ++k)
    {
      const auto known = a->truth.roots[k].points.empty() ? whorlAtTip.end()
                                                          : whorlAtTip.find(a->truth.roots[k].points.back());
      if (known != whorlAtTip.end() && a->truth.roots[k].level == 1)
        a->whorlOf[k] = known->second;
    }
    a->grid = toporoot::gridAround(
      a->skeleton, this->VoxelSize, this->Margin, static_cast<int64_t>(this->MaximumVoxels));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< vtkTopoRootProgress::Sentence(e, this));
    return false;
  }
  this->Current = std::move(a);
  return true;
}

int vtkRootPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->MakeArchitecture())
    return 0;
  const toporoot::RasterGrid& g = this->Current->grid;
  vtkInformation* info = outputVector->GetInformationObject(0);
  int extent[6] = { 0, static_cast<int>(g.dims.nx) - 1, 0, static_cast<int>(g.dims.ny) - 1, 0,
    static_cast<int>(g.dims.nz) - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { g.spacing, g.spacing, g.spacing };
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkDataObject::ORIGIN(), g.origin.data(), 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkRootPhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    if (!this->Current && !this->MakeArchitecture())
      return 0;
    const Architecture& a = *this->Current;
    vtkImageData* image = vtkImageData::GetData(outputVector, 0);
    vtkPolyData* truth = vtkPolyData::GetData(outputVector, 1);
    toporoot::RasterParameters rp;
    rp.band = this->Band;
    rp.noise = this->Noise;
    rp.seed = static_cast<uint64_t>(this->Seed);
    // A generated stem (or taproot) is cut at its top, as an excavated plant
    // is; its truth starts there.
    if (this->RSMLFileName.empty())
      rp.flatStarts = { 0 };
    std::vector<float> values;
    vtkTopoRootProgress sink(this);
    values = toporoot::rasterizeSignedDistance(a.skeleton, a.grid, rp, toporoot::ProgressRange(&sink, 0, 0.95));
    const toporoot::RasterGrid& g = a.grid;
    image->SetDimensions(static_cast<int>(g.dims.nx), static_cast<int>(g.dims.ny), static_cast<int>(g.dims.nz));
    image->SetSpacing(g.spacing, g.spacing, g.spacing);
    image->SetOrigin(g.origin.data());
    vtkNew<vtkFloatArray> distance;
    distance->SetName("SignedDistance");
    distance->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::memcpy(distance->GetPointer(0), values.data(), values.size() * sizeof(float));
    values = std::vector<float>();
    vtkTopoRootArrayRange::Store(distance);
    image->GetPointData()->SetScalars(distance);
    using F = vtkTopoRootFieldData;
    for (vtkFieldData* fd : { image->GetFieldData(), truth->GetFieldData() })
    {
      F::SetNumber(fd, "VoxelSize", this->VoxelSize);
      F::SetNumber(fd, "Noise", this->Noise);
      F::SetNumber(fd, "Seed", this->Seed);
      F::SetNumber(fd, "Roots", static_cast<double>(a.truth.roots.size()));
      if (!this->RSMLFileName.empty())
        F::SetString(fd, "Architecture", this->RSMLFileName);
      else
        F::SetString(fd, "Architecture", this->Species == Maize ? "maize" : this->Species == Taproot ? "taproot" : "protocol");
      F::SetNumber(fd, "ExcavationDepth", this->ExcavationDepth);
      F::SetVersion(fd);
    }
    vtkRootSkeletonData::FromCore(a.skeleton, truth);
    vtkRootSkeletonData::AddHierarchy(a.truth, truth);
    // Each root's whorl, as generated (cell data Whorl: vtkRootWhorls' UseInputWhorls).
    {
      std::map<int32_t, int32_t> whorlOfRoot;
      for (size_t k = 0; k < a.truth.roots.size(); ++k)
        whorlOfRoot[a.truth.roots[k].id] = a.whorlOf[k];
      vtkDataArray* ids = truth->GetCellData()->GetArray("RootId");
      vtkDataArray* region = truth->GetCellData()->GetArray("StemRegion");
      vtkNew<vtkIntArray> whorl;
      whorl->SetName("Whorl");
      whorl->SetNumberOfTuples(truth->GetNumberOfCells());
      for (vtkIdType c = 0; c < truth->GetNumberOfCells(); ++c)
      {
        const bool inRegion = region && region->GetComponent(c, 0) != 0;
        const auto known = whorlOfRoot.find(static_cast<int32_t>(ids->GetComponent(c, 0)));
        whorl->SetValue(c, inRegion || known == whorlOfRoot.end() ? -1 : known->second);
      }
      truth->GetCellData()->AddArray(whorl);
    }
    for (vtkFieldData* fd : { image->GetFieldData(), truth->GetFieldData() })
      F::SetNumber(fd, "SoilLevel", this->SoilLevel >= 0 ? this->SoilLevel : std::numeric_limits<double>::quiet_NaN());
    return 1;
  });
}

#include "vtkRootWhorls.h"

#include "vtkRootSkeletonData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootRequest.h"
#include "vtkTopoRootTable.h"

#include "RootTraits.h"
#include "RootWhorls.h"
#include "SoilPlane.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <cmath>
#include <map>

vtkStandardNewMacro(vtkRootWhorls);

vtkRootWhorls::vtkRootWhorls()
{
  this->SetNumberOfOutputPorts(4);
}

void vtkRootWhorls::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BandwidthFactor: " << this->BandwidthFactor << "\n";
  os << indent << "Clustering: " << (this->Clustering == Mixture ? "Mixture" : "Modes") << "\n";
  os << indent << "UseInputWhorls: " << this->UseInputWhorls << "\n";
  os << indent << "UseGivenSoilPlane: " << this->UseGivenSoilPlane << "\n";
  os << indent << "SoilPlane: " << this->SoilPlane[0] << " " << this->SoilPlane[1] << " " << this->SoilPlane[2]
     << " / " << this->SoilPlane[3] << " " << this->SoilPlane[4] << " " << this->SoilPlane[5] << "\n";
 os << indent << "FindSoilPlane: " << this->FindSoilPlane << "\n";
  os << indent << "SoilBandwidthFactor: " << this->SoilBandwidthFactor << "\n";
}

int vtkRootWhorls::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}


int vtkRootWhorls::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
    toporoot::RootSkeleton skeleton;
    toporoot::HierarchyResult hierarchy;
    std::string error;
    if (!vtkRootSkeletonData::HierarchyToCore(input, skeleton, hierarchy, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    vtkDataArray* inputWhorls = input->GetCellData()->GetArray("Whorl");
    if (this->UseInputWhorls && !inputWhorls)
    {
      vtkErrorMacro(<< "UseInputWhorls is on but the input has no cell array Whorl.");
      return 0;
    }
    const toporoot::TraitsResult traits = toporoot::computeRootTraits(skeleton, hierarchy);
    this->UpdateProgress(0.5);

    const std::map<int32_t, vtkIdType> cellOf = vtkRootSkeletonData::GetRootCells(input);

    toporoot::WhorlResult whorls;
    if (this->UseInputWhorls)
    {
      std::vector<int32_t> given(hierarchy.roots.size(), -1);
      for (size_t k = 0; k < hierarchy.roots.size(); ++k)
        given[k] = static_cast<int32_t>(inputWhorls->GetComponent(cellOf.at(hierarchy.roots[k].id), 0));
      whorls = toporoot::describeWhorls(skeleton, hierarchy, traits.roots, given);
    }
    else
    {
      toporoot::WhorlParameters p;
      p.bandwidthFactor = this->BandwidthFactor;
      p.clustering =
        this->Clustering == Mixture ? toporoot::WhorlClustering::Mixture : toporoot::WhorlClustering::Modes;
      whorls = toporoot::computeWhorls(skeleton, hierarchy, traits.roots, p);
    }
    toporoot::SoilPlane soil;
    if (this->UseGivenSoilPlane)
    {
      const double* g = this->SoilPlane;
      soil = toporoot::givenSoilPlane({ g[0], g[1], g[2] }, { g[3], g[4], g[5] }, hierarchy.growth);
    }
    else if (this->FindSoilPlane)
    {
      toporoot::SoilParameters p;
      p.bandwidthFactor = this->SoilBandwidthFactor;
      soil = toporoot::findSoilPlane(skeleton, hierarchy, traits.roots, p);
    }
    this->UpdateProgress(0.8);

    // Output 0: the hierarchy with Whorl and AboveSoil per root.
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    output->ShallowCopy(input);
    vtkNew<vtkIntArray> whorlArray, aboveArray;
    whorlArray->SetName("Whorl");
    aboveArray->SetName("AboveSoil");
    whorlArray->SetNumberOfTuples(input->GetNumberOfCells());
    aboveArray->SetNumberOfTuples(input->GetNumberOfCells());
    whorlArray->FillValue(-1);
    aboveArray->FillValue(-1);
    for (size_t k = 0; k < hierarchy.roots.size(); ++k)
    {
      const vtkIdType c = cellOf.at(hierarchy.roots[k].id);
      whorlArray->SetValue(c, whorls.whorlOf[k]);
      if (hierarchy.roots[k].level == 1)
        aboveArray->SetValue(c, toporoot::aboveSoil(soil, traits.roots[k].base));
    }
    output->GetCellData()->RemoveArray("Whorl");
    output->GetCellData()->RemoveArray("AboveSoil");
    output->GetCellData()->AddArray(whorlArray);
    output->GetCellData()->AddArray(aboveArray);
    vtkFieldData* fd = output->GetFieldData();
    vtkTopoRootFieldData::SetNumber(fd, "WhorlCount", static_cast<double>(whorls.whorls.size()));
    {
      vtkNew<vtkDoubleArray> plane;
      plane->SetName("SoilPlane");
      for (int k = 0; k < 3; ++k)
        plane->InsertNextValue(soil.point[k]);
      for (int k = 0; k < 3; ++k)
        plane->InsertNextValue(soil.normal[k]);
      fd->RemoveArray("SoilPlane");
      fd->AddArray(plane);
    }
    vtkTopoRootFieldData::SetNumber(fd, "SoilPlaneGiven", soil.given ? 1 : 0);
    vtkTopoRootFieldData::SetNumber(fd, "SoilPlaneLaterals", static_cast<double>(soil.laterals));
    vtkTopoRootFieldData::SetNumber(fd, "WhorlBandwidthFactor", this->BandwidthFactor);
    vtkTopoRootFieldData::SetString(fd, "WhorlClustering", this->Clustering == Mixture ? "mixture" : "modes");

    // Output 1: the whorls table.
    vtkTable* table = vtkTable::GetData(outputVector, 1);
    std::vector<int> number, stem, count, above;
    std::vector<double> cx, cy, cz, height, node, angle, next;
    for (const toporoot::Whorl& w : whorls.whorls)
    {
      number.push_back(w.number);
      stem.push_back(w.stem);
      cx.push_back(w.centroid[0]);
      cy.push_back(w.centroid[1]);
      cz.push_back(w.centroid[2]);
      height.push_back(w.height);
      node.push_back(w.nodeHeight);
      count.push_back(w.nodalRoots);
      angle.push_back(w.meanEmergenceAngle);
      next.push_back(w.distanceToNext);
      above.push_back(toporoot::aboveSoil(soil, w.node));
    }
    vtkTopoRootTable::AddColumn<vtkIntArray>(table, "whorl", number);
    vtkTopoRootTable::AddColumn<vtkIntArray>(table, "stem_id", stem);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "centroid_x", cx);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "centroid_y", cy);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "centroid_z", cz);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "height", height);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "node_height", node);
    vtkTopoRootTable::AddColumn<vtkIntArray>(table, "nodal_roots", count);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "mean_emergence_angle", angle);
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(table, "distance_to_next", next);
    vtkTopoRootTable::AddColumn<vtkIntArray>(table, "above_soil", above);
    vtkTopoRootFieldData::SetVersion(table->GetFieldData());

    // Output 2: the centroids, for glyphs.
    vtkPolyData* centroids = vtkPolyData::GetData(outputVector, 2);
    {
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> vertices;
      vtkNew<vtkIntArray> w, n, a;
      vtkNew<vtkDoubleArray> h;
      w->SetName("Whorl");
      n->SetName("NodalRoots");
      a->SetName("AboveSoil");
      h->SetName("Height");
      for (size_t i = 0; i < number.size(); ++i)
      {
        const vtkIdType id = points->InsertNextPoint(cx[i], cy[i], cz[i]);
        vertices->InsertNextCell(1, &id);
        w->InsertNextValue(number[i]);
        n->InsertNextValue(count[i]);
        a->InsertNextValue(above[i]);
        h->InsertNextValue(height[i]);
      }
      centroids->SetPoints(points);
      centroids->SetVerts(vertices);
      for (vtkDataArray* array : { static_cast<vtkDataArray*>(w), static_cast<vtkDataArray*>(n),
             static_cast<vtkDataArray*>(a), static_cast<vtkDataArray*>(h) })
        centroids->GetPointData()->AddArray(array);
    }

    // Output 3: the plane as a square as wide as the root system.
    vtkPolyData* planeOutput = vtkPolyData::GetData(outputVector, 3);
    if (soil.found)
    {
      double bounds[6];
      input->GetBounds(bounds);
      const double half = 0.5 *
        std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) + (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
          (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
      const toporoot::Point3 n = soil.normal;
      toporoot::Point3 u = std::abs(n[0]) < 0.9 ? toporoot::cross(n, { 1, 0, 0 }) : toporoot::cross(n, { 0, 1, 0 });
      u = toporoot::unit(u);
      const toporoot::Point3 v = toporoot::cross(n, u);
      vtkNew<vtkPoints> points;
      for (const auto& [a, b] : { std::pair{ -1, -1 }, std::pair{ 1, -1 }, std::pair{ 1, 1 }, std::pair{ -1, 1 } })
        points->InsertNextPoint(soil.point[0] + half * (a * u[0] + b * v[0]),
          soil.point[1] + half * (a * u[1] + b * v[1]), soil.point[2] + half * (a * u[2] + b * v[2]));
      vtkNew<vtkCellArray> polys;
      const vtkIdType quad[4] = { 0, 1, 2, 3 };
      polys->InsertNextCell(4, quad);
      planeOutput->SetPoints(points);
      planeOutput->SetPolys(polys);
    }
    return 1;
  });
}

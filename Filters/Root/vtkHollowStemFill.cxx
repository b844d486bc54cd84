#include "vtkHollowStemFill.h"

#include "vtkTopoRootArrayRange.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"

#include "Histogram.h"
#include "HollowStemFill.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>

vtkStandardNewMacro(vtkHollowStemFill);

vtkHollowStemFill::vtkHollowStemFill()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkHollowStemFill::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShapeThreshold: " << this->ShapeThreshold << "\n";
  os << indent << "NeighbourhoodThreshold: " << this->NeighbourhoodThreshold
     << (this->AutomaticNeighbourhoodThreshold ? " (automatic)" : "") << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
}

int vtkHollowStemFill::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkImageData* image = vtkImageData::GetData(inputVector[0]);
    vtkImageData* output = vtkImageData::GetData(outputVector);
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
    const vtkTopoRootImageInput input(image, scalars, association, this->Connectivity);
    if (!input.IsValid())
    {
      vtkErrorMacro(<< input.GetError());
      return 0;
    }
    const std::string error = input.CheckThreshold("ShapeThreshold", this->ShapeThreshold);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    std::vector<float> converted; // only for array types the core does not read as they are
    const toporoot::ScalarField intensity = input.Field(converted);
    double n = this->NeighbourhoodThreshold;
    if (this->AutomaticNeighbourhoodThreshold)
    {
      const toporoot::Histogram histogram(intensity, input.GetDims().voxelCount());
      n = toporoot::autoNeighbourhoodThreshold(histogram, this->ShapeThreshold);
    }
    if (!(n <= this->ShapeThreshold))
    {
      vtkErrorMacro("NeighbourhoodThreshold (" << n << ") must not exceed ShapeThreshold ("
                                               << this->ShapeThreshold << ").");
      return 0;
    }

    vtkTopoRootProgress progress(this, 0.0, 0.95);
    toporoot::HollowFillResult fill;
    fill = toporoot::findHollowFill(intensity, input.GetDims(), n, this->ShapeThreshold,
      input.GetConnectivity(),
      toporoot::ProgressRange(&progress, 0.0, 1.0));

    // The output shares every input array but the processed one, which is
    // copied, unless the input is released after this filter (its producer's
    // ReleaseDataFlag, or the global one): then, as vtkImageInPlaceFilter
    // does, the scan is filled where it is and never held twice.
    const bool inPlace = vtkTopoRootRequest::IsReleasedAfterUse(inputVector[0]->GetInformationObject(0));
    output->ShallowCopy(image);
    vtkSmartPointer<vtkDataArray> values = scalars;
    if (!inPlace)
    {
      values = vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
      values->DeepCopy(scalars);
    }
    // Integer arrays: the smallest representable value >= S.
    const bool integral = values->GetDataType() != VTK_FLOAT && values->GetDataType() != VTK_DOUBLE;
    const double raised = integral ? std::ceil(this->ShapeThreshold) : this->ShapeThreshold;
    for (int64_t i : fill.voxels)
      values->SetComponent(static_cast<vtkIdType>(i), 0, raised);
    values->Modified();
    vtkTopoRootArrayRange::Store(values);
    vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
      : static_cast<vtkDataSetAttributes*>(output->GetPointData());
    const bool wasScalars = attributes->GetScalars() == scalars;
    if (scalars->GetName())
      attributes->RemoveArray(scalars->GetName());
    if (wasScalars)
      attributes->SetScalars(values);
    else
      attributes->AddArray(values);

    vtkFieldData* fd = output->GetFieldData();
    vtkTopoRootFieldData::SetIntegers(fd, "VoidsFilled", { fill.voids });
    vtkTopoRootFieldData::SetIntegers(fd, "VoxelsChanged", { static_cast<int64_t>(fill.voxels.size()) });
    vtkTopoRootFieldData::SetNumber(fd, "ShapeThreshold", this->ShapeThreshold);
    vtkTopoRootFieldData::SetNumber(fd, "NeighbourhoodThreshold", n);
    vtkTopoRootFieldData::SetIntegers(fd, "Connectivity", { this->Connectivity });
    vtkTopoRootFieldData::SetVersion(fd);
    return 1;
  });
}

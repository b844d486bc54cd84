#include "vtkBettiNumbers.h"

#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"

#include "BettiNumbers.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkBettiNumbers);

vtkBettiNumbers::vtkBettiNumbers()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkBettiNumbers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
}

int vtkBettiNumbers::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkBettiNumbers::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkImageData* image = vtkImageData::GetData(inputVector[0]);
    vtkTable* output = vtkTable::GetData(outputVector);

    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
    const vtkTopoRootImageInput input(image, scalars, association, this->Connectivity);
    if (!input.IsValid())
    {
      vtkErrorMacro(<< input.GetError());
      return 0;
    }
    const std::string thresholdError = input.CheckThreshold("Threshold", this->Threshold);
    if (!thresholdError.empty())
    {
      vtkErrorMacro(<< thresholdError);
      return 0;
    }

    const std::vector<uint8_t> mask = input.ThresholdMask(this->Threshold);
    this->UpdateProgress(0.2);
    vtkTopoRootProgress progress(this, 0.2, 1.0);
    toporoot::BettiNumbers betti;
    betti = toporoot::computeBettiNumbers(
      mask.data(), input.GetDims(), input.GetConnectivity(), &progress);
    const int64_t shapeVoxels = std::count(mask.begin(), mask.end(), uint8_t(1));

    auto column = [output](const char* name, int64_t value) {
      vtkNew<vtkTypeInt64Array> a;
      a->SetName(name);
      a->InsertNextValue(value);
      output->AddColumn(a);
    };
    column("Beta0", betti.b0);
    column("Beta1", betti.b1);
    column("Beta2", betti.b2);
    column("EulerCharacteristic", betti.euler);
    column("ShapeVoxels", shapeVoxels);

    vtkFieldData* fd = output->GetFieldData();
    vtkTopoRootFieldData::SetIntegers(fd, "BettiNumbers", { betti.b0, betti.b1, betti.b2 });
    vtkTopoRootFieldData::SetIntegers(fd, "EulerCharacteristic", { betti.euler });
    vtkTopoRootFieldData::SetNumber(fd, "Threshold", this->Threshold);
    vtkTopoRootFieldData::SetIntegers(fd, "Connectivity", { this->Connectivity });
    vtkTopoRootFieldData::SetVersion(fd);
    return 1;
  });
}

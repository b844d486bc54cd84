#include "vtkRootHierarchyEdits.h"

#include "vtkRootSkeletonData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootRequest.h"

#include "HierarchyEdits.h"
#include "HierarchyEditsFile.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <stdexcept>

vtkStandardNewMacro(vtkRootHierarchyEdits);

vtkRootHierarchyEdits::vtkRootHierarchyEdits()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkRootHierarchyEdits::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Edits: " << this->Edits.size() << " characters\n";
}

int vtkRootHierarchyEdits::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

namespace
{
std::string refusalOf(const toporoot::EditsFile& file, const std::string& fingerprint)
{
  if (file.fingerprint.empty() || fingerprint.empty() || file.fingerprint == fingerprint)
    return std::string();
  return "The edits were made on another sample" +
    (file.sample.empty() ? std::string() : " (" + file.sample + ")") + ": its image's fingerprint is " +
    file.fingerprint + ", this one's is " + fingerprint + "; use the edits file saved with this sample.";
}
} // namespace

std::string vtkRootHierarchyEdits::CheckSample(const std::string& edits, const std::string& fingerprint)
{
  return refusalOf(toporoot::parseEditsFile(edits), fingerprint);
}

int vtkRootHierarchyEdits::RequestData(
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
    toporoot::EditsFile file;
    if (!this->Edits.empty())
    {
      try
      {
        file = toporoot::parseEditsFile(this->Edits);
        error = refusalOf(file, vtkTopoRootFieldData::GetString(input->GetFieldData(), "SampleFingerprint"));
      }
      catch (const std::invalid_argument& e)
      {
        error = std::string("The edits are not an edits file: ") + e.what() + ".";
      }
      if (!error.empty())
      {
        vtkErrorMacro(<< error);
        return 0;
      }
    }
    const toporoot::EditsResult edited =
      toporoot::applyEdits(skeleton, hierarchy, file.edits, file.tolerance);
    this->UpdateProgress(0.7);

    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    output->Initialize();
    vtkRootSkeletonData::CopyPoints(skeleton, input, {}, output);
    output->GetFieldData()->PassData(input->GetFieldData());
    vtkRootSkeletonData::AddHierarchy(edited.hierarchy, output);
    vtkNew<vtkUnsignedCharArray> changed;
    changed->SetName("Edited");
    changed->SetNumberOfTuples(output->GetNumberOfCells());
    changed->FillValue(0);
    for (size_t k = 0; k < edited.edited.size(); ++k)
      changed->SetValue(static_cast<vtkIdType>(k), edited.edited[k]);
    output->GetCellData()->AddArray(changed);

    using F = vtkTopoRootFieldData;
    vtkFieldData* fd = output->GetFieldData();
    const auto notApplied = static_cast<int>(edited.outcomes.size()) - edited.applied;
    F::SetNumber(fd, "EditsApplied", edited.applied);
    F::SetNumber(fd, "EditsNotApplied", notApplied);
    F::SetNumber(fd, "EditsTolerance", edited.tolerance);
    vtkNew<vtkStringArray> report;
    report->SetName("EditsReport");
    vtkTable* table = vtkTable::GetData(outputVector, 1);
    vtkNew<vtkIntArray> number, applied;
    vtkNew<vtkStringArray> action, message;
    number->SetName("edit");
    action->SetName("action");
    applied->SetName("applied");
    message->SetName("message");
    for (size_t i = 0; i < edited.outcomes.size(); ++i)
    {
      const toporoot::EditOutcome& o = edited.outcomes[i];
      report->InsertNextValue(
        "edit " + std::to_string(i + 1) + (o.applied ? ": " : " does not apply: ") + o.message);
      number->InsertNextValue(static_cast<int>(i) + 1);
      action->InsertNextValue(toporoot::editActionName(file.edits[i].action));
      applied->InsertNextValue(o.applied ? 1 : 0);
      message->InsertNextValue(o.message);
      if (!o.applied)
        vtkWarningMacro(<< "Edit " << i + 1 << " does not apply: " << o.message << ".");
    }
    fd->RemoveArray("EditsReport");
    fd->AddArray(report);
    table->AddColumn(number);
    table->AddColumn(action);
    table->AddColumn(applied);
    table->AddColumn(message);
    F::SetVersion(table->GetFieldData());
    return 1;
  });
}

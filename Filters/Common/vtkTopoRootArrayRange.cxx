#include "vtkTopoRootArrayRange.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"

void vtkTopoRootArrayRange::Store(vtkDataArray* array)
{
  if (!array || array->GetNumberOfComponents() != 1 || !array->HasStandardMemoryLayout() ||
    array->GetNumberOfTuples() == 0)
    return;
  double range[2];
  bool any = false;
  switch (array->GetDataType())
  {
    vtkTemplateMacro(any = Compute(static_cast<const VTK_TT*>(array->GetVoidPointer(0)),
                       array->GetNumberOfTuples(), range));
    default:
      return;
  }
  if (!any)
    return; // all NaN: let VTK report it its own way
  // The layout VTK reads back (vtkDataArray::ComputeRange): one information
  // object per component under PER_COMPONENT, holding COMPONENT_RANGE.
  vtkInformation* info = array->GetInformation();
  vtkInformationVector* perComponent = info->Get(vtkAbstractArray::PER_COMPONENT());
  if (!perComponent)
  {
    vtkNew<vtkInformationVector> created;
    info->Set(vtkAbstractArray::PER_COMPONENT(), created);
    perComponent = created;
  }
  if (perComponent->GetNumberOfInformationObjects() < 1)
    perComponent->SetNumberOfInformationObjects(1);
  perComponent->GetInformationObject(0)->Set(vtkDataArray::COMPONENT_RANGE(), range, 2);
}

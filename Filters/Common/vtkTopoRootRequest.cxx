#include "vtkTopoRootRequest.h"

#include "vtkTopoRootProgress.h"
#include "vtkTopoRootThreads.h"

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkInformation.h>
#include <vtkSetGet.h>

bool vtkTopoRootRequest::IsReleasedAfterUse(vtkInformation* info)
{
  return vtkDataObject::GetGlobalReleaseDataFlag() || (info && info->Get(vtkDemandDrivenPipeline::RELEASE_DATA()));
}

void vtkTopoRootRequest::Begin()
{
  vtkTopoRootThreads::Apply();
}

void vtkTopoRootRequest::Finish(vtkAlgorithm* filter)
{
  filter->UpdateProgress(1.0);
}

void vtkTopoRootRequest::Fail(vtkAlgorithm* filter, const std::exception& e)
{
  vtkErrorWithObjectMacro(filter, << vtkTopoRootProgress::Sentence(e, filter));
}

#include "vtkTopoRootProgress.h"

#include "vtkAlgorithm.h"

vtkTopoRootProgress::vtkTopoRootProgress(vtkAlgorithm* algorithm, double begin, double end)
  : Algorithm(algorithm)
  , Begin(begin)
  , End(end)
{
}

void vtkTopoRootProgress::update(double fraction)
{
  this->Algorithm->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
}

bool vtkTopoRootProgress::abortRequested()
{
  return this->Algorithm->CheckAbort();
}

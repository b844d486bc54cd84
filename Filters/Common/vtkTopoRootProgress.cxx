#include "vtkTopoRootProgress.h"

#include "ProcessMemory.h"
#include "VolumeFileChecks.h"

#include "vtkAlgorithm.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"

#include <new>
#include <sstream>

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

std::string vtkTopoRootProgress::Sentence(const std::exception& e, vtkAlgorithm* step)
{
  if (dynamic_cast<const std::bad_alloc*>(&e))
  {
    // One sentence naming the step and the size, not "Std::bad_alloc.".
    std::ostringstream s;
    s.precision(3);
    s << "Not enough memory for " << (step ? step->GetClassName() : "this step");
    vtkDataObject* input = step && step->GetNumberOfInputPorts() > 0 && step->GetNumberOfInputConnections(0) > 0
      ? step->GetInputDataObject(0, 0)
      : nullptr;
    if (auto* image = vtkImageData::SafeDownCast(input))
    {
      int d[3];
      image->GetDimensions(d);
      s << " on a " << d[0] << "x" << d[1] << "x" << d[2] << " image (" << double(d[0]) * d[1] * d[2]
        << " voxels)";
    }
    else if (auto* data = vtkDataSet::SafeDownCast(input))
      s << " on " << data->GetNumberOfPoints() << " points";
    const double peak = toporoot::peakMemoryMB(), machine = toporoot::physicalMemoryBytes();
    if (peak > 0 && machine > 0)
      s << ": the process had reached " << peak / 1024 << " GB of this machine's " << machine / (1 << 30) << " GB";
    s << ".";
    return s.str();
  }
  std::string s = e.what();
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z')
    s[0] = static_cast<char>(s[0] - 'a' + 'A');
  if (!s.empty() && s.back() != '.')
    s += '.';
  return s;
}

std::string vtkTopoRootProgress::MessageText(const std::string& vtkMessage)
{
  std::string s = vtkMessage;
  const size_t header = s.find("): ");
  if ((s.compare(0, 6, "ERROR:") == 0 || s.compare(0, 8, "Warning:") == 0) && header != std::string::npos)
    s = s.substr(header + 3);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  return s;
}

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

std::string vtkTopoRootProgress::Sentence(const std::exception& e)
{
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

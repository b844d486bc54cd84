// toporoot betti <input> --threshold T [--connectivity 26|6]
#include "CommandLine.h"
#include "Commands.h"
#include "Pipeline.h"
#include "ResultTable.h"

#include "vtkBettiNumbers.h"
#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <iostream>

namespace toporootcli
{

int runBetti(const Arguments& args)
{
  CommandLine cl("betti",
    "Betti numbers (components, handles, cavities) and Euler characteristic of the shape\n"
    "{voxels >= threshold} of a 3D image. The image border counts as background.");
  cl.addImageInput();
  cl.addOption("threshold", "T", "voxels with value >= T form the shape");
  cl.addConnectivity();
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const double threshold = cl.number("threshold");
  const std::string connectivity = cl.choice("connectivity", { "26", "6" });
  const std::string format = cl.format();
  const bool progress = cl.progress();

  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(cl.text("input").c_str());
  vtkNew<vtkBettiNumbers> betti;
  betti->SetInputConnection(reader->GetOutputPort());
  betti->SetThreshold(threshold);
  betti->SetConnectivity(std::stoi(connectivity));
  runPipeline(betti, progress);

  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  vtkTable* t = betti->GetOutput();
  ResultTable table({ "input", "dimensions", "threshold", "connectivity", "beta0", "beta1",
    "beta2", "euler" });
  table.addRow({ cl.text("input"),
    std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]),
    vtkVariant(threshold).ToString(), connectivity,
    t->GetValueByName(0, "Beta0").ToString(), t->GetValueByName(0, "Beta1").ToString(),
    t->GetValueByName(0, "Beta2").ToString(),
    t->GetValueByName(0, "EulerCharacteristic").ToString() });
  table.print(std::cout, format);
  return 0;
}

} // namespace toporootcli

// toporoot demo: the pipeline on generated shapes, needing no data at all.
#include "CommandLine.h"
#include "Commands.h"
#include "Pipeline.h"
#include "ResultTable.h"

#include "AnalyticShapes.h"

#include "vtkBettiNumbers.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <functional>
#include <iostream>

namespace toporootcli
{
namespace
{
using toporoot::shapes::BinaryVolume;

struct DemoShape
{
  std::string name;
  std::string expected; // b0/b1/b2 known analytically
  std::function<BinaryVolume()> make;
};

std::vector<DemoShape> demoShapes()
{
  using namespace toporoot::shapes;
  return {
    { "torus", "1/1/0",
      [] {
        BinaryVolume v({ 48, 48, 20 });
        v.paint(torus(23.5, 23.5, 9.5, 14, 5));
        return v;
      } },
    { "genus-3 slab", "1/3/0", [] { return pierced(3); } },
    { "hollow sphere", "1/0/1",
      [] {
        BinaryVolume v({ 40, 40, 40 });
        v.paint(shell(19.5, 19.5, 19.5, 10, 16));
        return v;
      } },
    { "shells with core", "3/0/2",
      [] {
        BinaryVolume v({ 41, 41, 41 });
        v.paint(shell(20, 20, 20, 16.5, 19.5));
        v.paint(shell(20, 20, 20, 8.5, 12.5));
        v.paint(ball(20, 20, 20, 4.5));
        return v;
      } },
    { "five islands", "5/0/0",
      [] {
        BinaryVolume v({ 40, 10, 10 });
        for (int i = 0; i < 5; ++i)
          v.box(1 + 8 * i, 2, 2, 5 + 8 * i, 7, 7);
        return v;
      } },
  };
}

vtkSmartPointer<vtkImageData> toImage(const BinaryVolume& v)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(int(v.dims.nx), int(v.dims.ny), int(v.dims.nz));
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(v.dims.voxelCount());
  std::copy(v.voxels.begin(), v.voxels.end(), mask->GetPointer(0));
  image->GetPointData()->SetScalars(mask);
  return image;
}
} // namespace

int runDemo(const Arguments& args)
{
  CommandLine cl("demo",
    "Runs the TopoRoot pipeline on generated shapes whose topology is known, and prints\n"
    "what each step finds next to what it should find. Needs no input data.");
  cl.addOption("format", "table|csv|json", "output format", "table");
  if (cl.parseOrHelp(args))
    return 0;
  const std::string format = cl.format();

  ResultTable table(
    { "shape", "voxels", "connectivity", "beta0", "beta1", "beta2", "euler", "expected", "check" });
  int failures = 0;
  for (const DemoShape& shape : demoShapes())
  {
    const BinaryVolume volume = shape.make();
    vtkNew<vtkTrivialProducer> source;
    source->SetOutput(toImage(volume));
    for (int connectivity : { 26, 6 })
    {
      vtkNew<vtkBettiNumbers> betti;
      betti->SetInputConnection(source->GetOutputPort());
      betti->SetConnectivity(connectivity);
      runPipeline(betti, false);
      vtkTable* t = betti->GetOutput();
      const std::string b0 = t->GetValueByName(0, "Beta0").ToString();
      const std::string b1 = t->GetValueByName(0, "Beta1").ToString();
      const std::string b2 = t->GetValueByName(0, "Beta2").ToString();
      const bool ok = b0 + "/" + b1 + "/" + b2 == shape.expected;
      failures += ok ? 0 : 1;
      table.addRow({ shape.name, volume.dims.toString(), std::to_string(connectivity), b0, b1, b2,
        t->GetValueByName(0, "EulerCharacteristic").ToString(), shape.expected,
        ok ? "ok" : "MISMATCH" });
    }
  }
  table.print(std::cout, format);
  if (failures)
    throw RunError(std::to_string(failures) + " result(s) differ from the known topology.");
  return 0;
}

} // namespace toporootcli

// toporoot demo: the pipeline on generated shapes, needing no data at all.
#include "CommandLine.h"
#include "Commands.h"
#include "FieldText.h"
#include "Pipeline.h"
#include "ResultTable.h"

#include "AnalyticShapes.h"
#include "RootPhantom.h"

#include "vtkBettiNumbers.h"
#include "vtkFloatArray.h"
#include "vtkHollowStemFill.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkRootAnalysis.h"
#include "vtkRootPhantomSource.h"
#include "vtkRootTraits.h"
#include "vtkRootSkeleton.h"
#include "vtkTopologicalSimplification.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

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
// A synthetic root crown imaged badly: bright roots (120) on a dark
// background (20), a stem whose core is dark (hollow at S, closed at N), and
// noise that breaks thin roots, merges touching ones and speckles the soil.
vtkSmartPointer<vtkImageData> noisyRootImage(const toporoot::RootPhantom& phantom)
{
  const toporoot::GridDims& d = phantom.dims;
  std::vector<float> values(phantom.mask.size());
  const toporoot::PhantomRoot& stem = phantom.roots.front();
  const auto& top = stem.centreline.front();
  const double stemLength = stem.length();
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        const int64_t i = d.index(x, y, z);
        float v = phantom.mask[i] ? 120.f : 20.f;
        const double r = std::hypot(x - top[0], y - top[1]);
        if (phantom.mask[i] && z > top[2] + 2 && z < top[2] + stemLength - 2 && r < 0.55 * stem.radius)
          v = 60.f; // hollow stem: below S = 70, above N = 50
        values[i] = v;
      }
  // Smooth (3x3x3 box), then add noise.
  std::vector<float> smooth(values.size());
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        float sum = 0;
        int count = 0;
        d.forEachNeighbour26(x, y, z, [&](int64_t j) {
          sum += values[j];
          ++count;
        });
        smooth[d.index(x, y, z)] = (sum + values[d.index(x, y, z)]) / (count + 1);
      }
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.f, 14.f);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(int(d.nx), int(d.ny), int(d.nz));
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  intensity->SetNumberOfTuples(d.voxelCount());
  for (int64_t i = 0; i < d.voxelCount(); ++i)
    intensity->SetValue(i, smooth[i] + noise(rng));
  image->GetPointData()->SetScalars(intensity);
  return image;
}

void rootPipeline(ResultTable& table)
{
  toporoot::RootPhantomParameters p;
  p.size = 160;
  p.seed = 5;
  p.nodalRoots = 10;
  p.lateralsPerNodal = 4;
  p.stemRadius = 0.035;    // 5.6 voxels
  p.nodalRadius = 0.016;   // 2.6 voxels
  p.lateralRadius = 0.010; // 1.6 voxels
  const toporoot::RootPhantom phantom = toporoot::makeRootPhantom(p);
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(noisyRootImage(phantom));
  const double s = 70, n = 50, k = 90;

  vtkNew<vtkBettiNumbers> raw;
  raw->SetInputConnection(source->GetOutputPort());
  raw->SetThreshold(s);
  vtkNew<vtkHollowStemFill> hollow;
  hollow->SetInputConnection(source->GetOutputPort());
  hollow->SetShapeThreshold(s);
  hollow->AutomaticNeighbourhoodThresholdOff();
  hollow->SetNeighbourhoodThreshold(n);
  vtkNew<vtkTopologicalSimplification> simplify;
  simplify->SetInputConnection(hollow->GetOutputPort());
  simplify->SetShapeThreshold(s);
  simplify->AutomaticNeighbourhoodThresholdOff();
  simplify->SetNeighbourhoodThreshold(n);
  simplify->AutomaticKernelThresholdOff();
  simplify->SetKernelThreshold(k);
  vtkNew<vtkRootSkeleton> skeleton;
  skeleton->SetInputConnection(simplify->GetOutputPort(0));
  runPipeline(raw, false);
  runPipeline(skeleton, false);

  vtkTable* r = raw->GetOutput();
  const std::string rawBetti = r->GetValueByName(0, "Beta0").ToString() + "/" +
    r->GetValueByName(0, "Beta1").ToString() + "/" + r->GetValueByName(0, "Beta2").ToString();
  vtkDataObject* seg = simplify->GetOutputDataObject(0);
  vtkPolyData* skel = skeleton->GetOutput();
  const double length = fieldValue(skel, "TotalLength"), truth = phantom.totalLength();
  const std::string after = bettiText(seg, "BettiAfter");
  const bool consistent = numberText(fieldValue(skel, "Components")) + "/" +
      numberText(fieldValue(skel, "Cycles")) ==
    numberText(fieldValue(seg, "BettiAfter", 0)) + "/" + numberText(fieldValue(seg, "BettiAfter", 1));
  table.addRow({ "noisy image, thresholded at S = 70", rawBetti,
    std::to_string(phantom.roots.size()) + " roots, " + phantom.dims.toString() });
  table.addRow({ "hollow stem filled (N = 50)", bettiText(seg, "BettiBefore"),
    numberText(fieldValue(hollow->GetOutputDataObject(0), "VoidsFilled")) + " voids, " +
      numberText(fieldValue(hollow->GetOutputDataObject(0), "VoxelsChanged")) + " voxels" });
  table.addRow({ "topologically simplified (K = 90)", after,
    numberText(fieldValue(seg, "VoxelsCut")) + " voxels cut, " +
      numberText(fieldValue(seg, "VoxelsFilled")) + " filled" });
  table.addRow({ "curve skeleton",
    numberText(fieldValue(skel, "Components")) + "/" + numberText(fieldValue(skel, "Cycles")) +
      " comp./cycles",
    numberText(fieldValue(skel, "Branches")) + " branches, length " +
      numberText(std::round(length)) + " (truth " + numberText(std::round(truth)) + ", " +
      (length >= truth ? "+" : "") + numberText(std::round(1000 * (length / truth - 1)) / 10) + " %)" +
      (consistent ? "" : " TOPOLOGY MISMATCH") });
  if (!consistent)
    throw RunError("the skeleton's topology differs from its segmentation's.");
}
// The whole analysis (one vtkRootAnalysis) on a phantom crown of the
// thesis' protocol, per level next to the ground truth from its geometry.
void architecturePipeline(ResultTable& table)
{
  vtkNew<vtkRootPhantomSource> phantom;
  phantom->SetSeed(3);
  phantom->SetWhorls(2);
  phantom->SetNodalRoots(12);
  phantom->SetMaximumLevel(2);
  const double lengths[2] = { 4, 6 };
  phantom->SetNodalLengthRange(lengths);
  phantom->SetNoise(0.02);
  vtkNew<vtkRootTraits> truth;
  truth->SetInputConnection(phantom->GetOutputPort(1));
  vtkNew<vtkRootAnalysis> analysis;
  analysis->SetInputConnection(phantom->GetOutputPort(0));
  // The accuracy protocol's stated parameters (Benchmarks/accuracy.py) for
  // voxels of h = 0.05 cm: S = -h/4, N = -h, K = 0, aspect rule 4.
  analysis->AutomaticShapeThresholdOff();
  analysis->SetShapeThreshold(-0.0125);
  analysis->AutomaticNeighbourhoodThresholdOff();
  analysis->SetNeighbourhoodThreshold(-0.05);
  analysis->AutomaticKernelThresholdOff();
  analysis->SetKernelThreshold(0.0);
  analysis->SetMinimumAspectRatio(4);
  runPipeline(truth, false);
  runPipeline(analysis, false);
  vtkTable* expected = truth->GetOutput(0);
  vtkTable* measured = analysis->GetLevelTraits();
  auto value = [](vtkTable* t, const std::string& group, const char* column, double scale) {
    for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
      if (t->GetValueByName(r, "group").ToString() == group)
      {
        const double x = t->GetValueByName(r, column).ToDouble();
        return std::isnan(x) ? std::string("-") : numberText(std::round(x * scale) / scale);
      }
    // A group the table lacks: no roots, no length, and no angle.
    return std::string(column == std::string("count") || column == std::string("total_length") ? "0" : "-");
  };
  // Every level either table has (a level found but not in the truth is a
  // mistake to show), then all roots.
  std::vector<std::string> groups;
  for (vtkTable* t : { expected, measured })
    for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
    {
      const std::string g = t->GetValueByName(r, "group").ToString();
      if (t->GetValueByName(r, "level").ToInt() >= 0 && std::find(groups.begin(), groups.end(), g) == groups.end())
        groups.push_back(g);
    }
  groups.push_back("all roots");
  for (const std::string& group : groups)
    table.addRow({ group, value(measured, group, "count", 1), value(expected, group, "count", 1),
      value(measured, group, "total_length", 10), value(expected, group, "total_length", 10),
      value(measured, group, "average_emergence_angle", 10), value(expected, group, "average_emergence_angle", 10),
      value(measured, group, "average_tip_angle", 10), value(expected, group, "average_tip_angle", 10) });
}
} // namespace

int runDemo(const Arguments& args)
{
  CommandLine cl("demo",
    "Runs the TopoRoot pipeline on generated data and prints what each step finds next to\n"
    "what it should find: Betti numbers of shapes with known topology, then a synthetic\n"
    "root system imaged with noise and a hollow stem, through hollow filling, topological\n"
    "simplification and the skeleton, and last the whole analysis of a phantom maize crown\n"
    "(thesis protocol, noise 0.02 cm) per level next to its ground truth. Needs no input data.");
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
  ResultTable pipeline({ "root pipeline step", "betti", "details" });
  rootPipeline(pipeline);
  std::cout << "\n";
  pipeline.print(std::cout, format);
  ResultTable architecture({ "phantom crown (cm)", "count", "truth", "length", "truth", "emergence", "truth",
    "tip angle", "truth" });
  architecturePipeline(architecture);
  std::cout << "\n";
  architecture.print(std::cout, format);
  if (failures)
    throw RunError(std::to_string(failures) + " result(s) differ from the known topology.");
  return 0;
}

} // namespace toporootcli

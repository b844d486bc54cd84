#include "vtkRootAnalysis.h"

#include "vtkHollowStemFill.h"
#include "vtkRootCycleBreaking.h"
#include "vtkRootHierarchy.h"
#include "vtkRootHierarchyEdits.h"
#include "vtkRootSkeleton.h"
#include "vtkRootTraits.h"
#include "vtkRootWhorls.h"
#include "vtkTopoRootArrayRange.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"
#include "vtkTopologicalSimplification.h"

#include "AnalysisWarnings.h"
#include "Histogram.h"
#include "ProcessMemory.h"
#include "SampleFingerprint.h"
#include "VoxelBits.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSignedCharArray.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>


vtkStandardNewMacro(vtkRootAnalysis);

namespace
{
// Runs one step of the chain: its progress is mapped onto [begin, end] of
// the analysis', an abort of the analysis aborts it, and its error message
// (captured, not printed) is returned instead of being shown twice.
class StepRunner
{
public:
  StepRunner(vtkAlgorithm* owner)
    : Owner(owner)
  {
  }

  bool run(vtkAlgorithm* step, const char* name, double begin, double end)
  {
    this->Begin = begin;
    this->End = end;
    // The step's name is the analysis' progress text (the CLI's bar shows it).
    this->Owner->SetProgressText(name);
    this->Error.clear();
    this->Step = step;
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(this);
    progress->SetCallback([](vtkObject* caller, unsigned long, void* self, void* data) {
      auto* runner = static_cast<StepRunner*>(self);
      const double f = *static_cast<double*>(data);
      runner->Owner->UpdateProgress(runner->Begin + (runner->End - runner->Begin) * f);
      if (runner->Owner->CheckAbort())
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    });
    vtkNew<vtkCallbackCommand> error;
    error->SetClientData(this);
    error->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* runner = static_cast<StepRunner*>(self);
      if (runner->Error.empty() && data)
        runner->Error = static_cast<const char*>(data);
    });
    const unsigned long p = step->AddObserver(vtkCommand::ProgressEvent, progress);
    const unsigned long e = step->AddObserver(vtkCommand::ErrorEvent, error);
    const auto start = std::chrono::steady_clock::now();
    step->Update();
    this->Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    step->RemoveObserver(p);
    step->RemoveObserver(e);
    if (this->Error.empty() && step->GetAbortExecute())
      this->Error = "Aborted.";
    step->SetAbortExecute(0);
    this->Owner->UpdateProgress(end);
    return this->Error.empty();
  }

  // The sentence of the step's error message.
  std::string message() const { return vtkTopoRootProgress::MessageText(this->Error); }

  double Seconds = 0;

private:
  vtkAlgorithm* Owner;
  vtkAlgorithm* Step = nullptr;
  double Begin = 0, End = 1;
  std::string Error;
};

// Mean of each d x d x d block (a partial block at the far faces is dropped,
// as in the original tool), as float, spacing x d, origin at the first
// block's centre.
// The grid of the image downsampled by d: extent from 0, spacing x d, the
// origin at the first block's centre (in place). RequestInformation
// announces it and downsample() builds it.
void downsampledGrid(int extent[6], double spacing[3], double origin[3], int d)
{
  for (int a = 0; a < 3; ++a)
  {
    const int count = (extent[2 * a + 1] - extent[2 * a] + 1) / d;
    origin[a] += spacing[a] * (extent[2 * a] + (d - 1) / 2.0);
    spacing[a] *= d;
    extent[2 * a] = 0;
    extent[2 * a + 1] = count - 1;
  }
}

vtkSmartPointer<vtkImageData> downsample(vtkImageData* image, vtkDataArray* values, int d)
{
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3], origin[3];
  int extent[6];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  image->GetExtent(extent);
  downsampledGrid(extent, spacing, origin, d);
  const int n[3] = { extent[1] + 1, extent[3] + 1, extent[5] + 1 };
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetExtent(extent);
  out->SetSpacing(spacing);
  out->SetOrigin(origin);
  vtkNew<vtkFloatArray> mean;
  mean->SetName(values->GetName() ? values->GetName() : "ImageScalars");
  mean->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  const double scale = 1.0 / (static_cast<double>(d) * d * d);
  const vtkIdType sliceSize = static_cast<vtkIdType>(dims[0]) * dims[1];
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x)
      {
        double sum = 0;
        for (int k = 0; k < d; ++k)
          for (int j = 0; j < d; ++j)
          {
            const vtkIdType row = (static_cast<vtkIdType>(z) * d + k) * sliceSize +
              (static_cast<vtkIdType>(y) * d + j) * dims[0] + static_cast<vtkIdType>(x) * d;
            for (int i = 0; i < d; ++i)
              sum += values->GetComponent(row + i, 0);
          }
        mean->SetValue((static_cast<vtkIdType>(z) * n[1] + y) * n[0] + x, static_cast<float>(sum * scale));
      }
  out->GetPointData()->SetScalars(mean);
  return out;
}
} // namespace

vtkRootAnalysis::vtkRootAnalysis()
{
  this->SetNumberOfOutputPorts(NUMBER_OF_OUTPUTS);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkRootAnalysis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DownsampleFactor: " << this->DownsampleFactor << "\n";
  os << indent << "Edits: " << this->Edits.size() << " characters\n";
  os << indent << "ShapeThreshold: " << this->ShapeThreshold
     << (this->AutomaticShapeThreshold ? " (automatic)" : "") << "\n";
  os << indent << "NeighbourhoodThreshold: " << this->NeighbourhoodThreshold
     << (this->AutomaticNeighbourhoodThreshold ? " (automatic)" : "") << "\n";
  os << indent << "KernelThreshold: " << this->KernelThreshold
     << (this->AutomaticKernelThreshold ? " (automatic)" : "") << "\n";
  os << indent << "FillHollow: " << this->FillHollow << "\n";
  os << indent << "BridgeRounds: " << this->BridgeRounds << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
  os << indent << "PruneRatio: " << this->PruneRatio << "\n";
  os << indent << "MinimumLength: " << this->MinimumLength << "\n";
  os << indent << "NoiseVoxels: " << this->NoiseVoxels << "\n";
  os << indent << "MinimumAspectRatio: " << this->MinimumAspectRatio << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "StemLowerFraction: " << this->StemLowerFraction << "\n";
  os << indent << "StemUpperFraction: " << this->StemUpperFraction << "\n";
  os << indent << "StemRegionFactor: " << this->StemRegionFactor << "\n";
  os << indent << "Taproot: " << this->Taproot << "\n";
  os << indent << "MultipleTillers: " << this->MultipleTillers << "\n";
  os << indent << "Continuation: " << this->Continuation << "\n";
  os << indent << "StemEnd: " << this->StemEnd << "\n";
  os << indent << "GrowthDirection: " << this->GrowthDirection[0] << " " << this->GrowthDirection[1] << " "
     << this->GrowthDirection[2] << "\n";
  os << indent << "WhorlBandwidthFactor: " << this->WhorlBandwidthFactor << "\n";
  os << indent << "WhorlClustering: " << this->WhorlClustering << "\n";
  os << indent << "UseGivenSoilPlane: " << this->UseGivenSoilPlane << "\n";
}

vtkImageData* vtkRootAnalysis::GetSegmentation()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(SEGMENTATION));
}
vtkPolyData* vtkRootAnalysis::GetSkeleton()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(SKELETON));
}
vtkPolyData* vtkRootAnalysis::GetHierarchy()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(HIERARCHY));
}
vtkTable* vtkRootAnalysis::GetLevelTraits()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(LEVEL_TRAITS));
}
vtkTable* vtkRootAnalysis::GetRootTraits()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(ROOT_TRAITS));
}
vtkTable* vtkRootAnalysis::GetSystemTraits()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(SYSTEM_TRAITS));
}
vtkTable* vtkRootAnalysis::GetWhorls()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(WHORLS));
}
vtkTable* vtkRootAnalysis::GetSteps()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(STEPS));
}

int vtkRootAnalysis::FillOutputPortInformation(int port, vtkInformation* info)
{
  const char* type = port == SEGMENTATION ? "vtkImageData"
    : port <= HIERARCHY                   ? "vtkPolyData"
                                          : "vtkTable";
  info->Set(vtkDataObject::DATA_TYPE_NAME(), type);
  return 1;
}

int vtkRootAnalysis::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(SEGMENTATION);
  int extent[6];
  double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (in->Has(vtkDataObject::SPACING()))
    in->Get(vtkDataObject::SPACING(), spacing);
  if (in->Has(vtkDataObject::ORIGIN()))
    in->Get(vtkDataObject::ORIGIN(), origin);
  if (this->DownsampleFactor > 1)
    downsampledGrid(extent, spacing, origin, this->DownsampleFactor);
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  out->Set(vtkDataObject::SPACING(), spacing, 3);
  out->Set(vtkDataObject::ORIGIN(), origin, 3);
  return 1;
}

int vtkRootAnalysis::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole image, whatever part of the segmentation is asked for.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

namespace
{
std::string fingerprintOf(vtkImageData* image, vtkDataArray* scalars)
{
  if (!image || !scalars)
    return std::string();
  int dims[3];
  image->GetDimensions(dims);
  const size_t bytes = static_cast<size_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize();
  return toporoot::sampleFingerprint(
    scalars->GetVoidPointer(0), bytes, dims, image->GetSpacing(), scalars->GetDataTypeAsString());
}
} // namespace

std::string vtkRootAnalysis::GetSampleFingerprint(vtkImageData* image, const char* arrayName)
{
  if (!image)
    return std::string();
  vtkDataArray* scalars =
    arrayName ? image->GetPointData()->GetArray(arrayName) : image->GetPointData()->GetScalars();
  return fingerprintOf(image, scalars);
}

int vtkRootAnalysis::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Filled in place (below) only when nothing else sees the scan again; asked
  // before the global flag is turned off here.
  const bool scanReleased =
    this->DownsampleFactor <= 1 && vtkTopoRootRequest::IsReleasedAfterUse(inputVector[0]->GetInformationObject(0));
  // The chain inside reads its steps' outputs after their consumers ran:
  // it runs with vtkDataObject's global release flag off, restored on return.
  struct GlobalReleaseOff
  {
    const int Was = vtkDataObject::GetGlobalReleaseDataFlag();
    GlobalReleaseOff() { vtkDataObject::SetGlobalReleaseDataFlag(0); }
    ~GlobalReleaseOff() { vtkDataObject::SetGlobalReleaseDataFlag(this->Was); }
    GlobalReleaseOff(const GlobalReleaseOff&) = delete;
    GlobalReleaseOff& operator=(const GlobalReleaseOff&) = delete;
  } globalReleaseOff;
  return vtkTopoRootRequest::Run(this, [&] {
    vtkImageData* input = vtkImageData::GetData(inputVector[0]);
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
    {
      const vtkTopoRootImageInput check(input, scalars, association, this->Connectivity);
      if (!check.IsValid())
      {
        vtkErrorMacro(<< check.GetError());
        return 0;
      }
      scalars = check.GetScalars();
    }
    if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      vtkErrorMacro("The analysis works on point data; array '"
        << (scalars && scalars->GetName() ? scalars->GetName() : "") << "' is on the cells.");
      return 0;
    }
    const bool integerScan = this->DownsampleFactor == 1 && scalars->GetDataType() != VTK_FLOAT &&
      scalars->GetDataType() != VTK_DOUBLE;
    if (!std::isfinite(this->Resolution))
    {
      vtkErrorMacro("Resolution must be a finite length (0: the voxel size); it is " << this->Resolution << ".");
      return 0;
    }
    // The sample's name for edits files; edits made on another sample are
    // refused before any work.
    const std::string fingerprint = fingerprintOf(input, scalars);
    if (!this->Edits.empty())
    {
      std::string refusal;
      try
      {
        refusal = vtkRootHierarchyEdits::CheckSample(this->Edits, fingerprint);
      }
      catch (const std::invalid_argument& e)
      {
        refusal = std::string("The edits are not an edits file: ") + e.what() + ".";
      }
      if (!refusal.empty())
      {
        vtkErrorMacro(<< refusal);
        return 0;
      }
    }
    vtkNew<vtkTable> steps;
    vtkNew<vtkStringArray> stepNames;
    stepNames->SetName("step");
    vtkNew<vtkDoubleArray> stepSeconds, stepMemory;
    stepSeconds->SetName("seconds");
    stepMemory->SetName("peak_memory_mb");
    auto logStep = [&](const char* name, double seconds) {
      stepNames->InsertNextValue(name);
      stepSeconds->InsertNextValue(seconds);
      stepMemory->InsertNextValue(toporoot::peakMemoryMB());
    };

    // The image the chain works on: the input's selected array as the active
    // scalars of a shallow copy, or its downsampled mean.
    vtkSmartPointer<vtkImageData> image;
    if (this->DownsampleFactor > 1)
    {
      int dims[3];
      input->GetDimensions(dims);
      if (dims[0] / this->DownsampleFactor < 3 || dims[1] / this->DownsampleFactor < 3 ||
        dims[2] / this->DownsampleFactor < 3)
      {
        vtkErrorMacro("Downsampling " << dims[0] << " x " << dims[1] << " x " << dims[2] << " voxels by "
                                      << this->DownsampleFactor
                                      << " leaves fewer than 3 voxels along an axis; choose a smaller factor.");
        return 0;
      }
      const auto start = std::chrono::steady_clock::now();
      image = downsample(input, scalars, this->DownsampleFactor);
      logStep("downsample", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    else
    {
      image = vtkSmartPointer<vtkImageData>::New();
      image->CopyStructure(input);
      image->GetPointData()->SetScalars(scalars);
    }
    this->UpdateProgress(0.02);

    double s = this->ShapeThreshold;
    if (this->AutomaticShapeThreshold)
    {
      const auto start = std::chrono::steady_clock::now();
      const vtkTopoRootImageInput view(image, image->GetPointData()->GetScalars(), association, this->Connectivity);
      std::vector<float> converted;
      s = toporoot::autoShapeThreshold(
        toporoot::Histogram(view.Field(converted), view.GetDims().voxelCount()));
      logStep("shape threshold", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    if (!this->AutomaticNeighbourhoodThreshold && this->NeighbourhoodThreshold > s)
    {
      vtkErrorMacro("The thresholds must satisfy N <= S; N = " << this->NeighbourhoodThreshold << " is above S = "
                                                               << s << ".");
      return 0;
    }
    if (!this->AutomaticKernelThreshold && this->KernelThreshold < s)
    {
      vtkErrorMacro("The thresholds must satisfy S <= K; K = " << this->KernelThreshold << " is below S = " << s
                                                               << ".");
      return 0;
    }

    StepRunner runner(this);
    auto fail = [&](const char* step) {
      vtkErrorMacro(<< runner.message() << (runner.message().empty() ? "" : " ") << "(step: " << step << ")");
      return 0;
    };
    vtkNew<vtkHollowStemFill> hollow;
    vtkNew<vtkTopologicalSimplification> simplify;
    simplify->SetShapeThreshold(s);
    simplify->SetConnectivity(this->Connectivity);
    simplify->SetBridgeRounds(this->BridgeRounds);
    simplify->GenerateCandidateMapOff(); // the analysis reads the segmentation only
    simplify->GenerateEditOff();         // made below, once the skeleton is done
    simplify->SetTimeLimit(this->TimeLimit);
    simplify->SetAutomaticNeighbourhoodThreshold(this->AutomaticNeighbourhoodThreshold);
    simplify->SetNeighbourhoodThreshold(this->NeighbourhoodThreshold);
    simplify->SetAutomaticKernelThreshold(this->AutomaticKernelThreshold);
    simplify->SetKernelThreshold(this->KernelThreshold);
    if (this->FillHollow)
    {
      hollow->SetInputData(image);
      // An input released after the analysis (its producer's ReleaseDataFlag,
      // as toporoot analyze sets it) is filled in place and let go once the
      // fill holds it: the scan is not held twice.
      if (scanReleased)
        hollow->GetInputAlgorithm()->ReleaseDataFlagOn();
      hollow->SetShapeThreshold(s);
      hollow->SetConnectivity(this->Connectivity);
      hollow->SetAutomaticNeighbourhoodThreshold(this->AutomaticNeighbourhoodThreshold);
      hollow->SetNeighbourhoodThreshold(this->NeighbourhoodThreshold);
      if (!runner.run(hollow, "hollow-stem filling", 0.02, 0.15))
        return fail("hollow fill");
      logStep("hollow fill", runner.Seconds);
      // One N for both steps: the fill's, from the histogram of the scan.
      vtkDataArray* n = hollow->GetOutput()->GetFieldData()->GetArray("NeighbourhoodThreshold");
      if (n)
      {
        simplify->AutomaticNeighbourhoodThresholdOff();
        simplify->SetNeighbourhoodThreshold(n->GetComponent(0, 0));
      }
      vtkNew<vtkImageData> filled;
      filled->ShallowCopy(hollow->GetOutput());
      simplify->SetInputData(filled);
      if (scanReleased)
        input->ReleaseData(); // what the executive does after the analysis anyway
    }
    else
    {
      simplify->SetInputData(image);
    }
    image = nullptr;
    if (!runner.run(simplify, "topological simplification", 0.15, 0.65))
      return fail("topological simplification");
    logStep("simplification", runner.Seconds);
    // The unmodified shape {I >= S} of what was simplified (the filled scan),
    // in bits: the Edit array is made from it and the label at the end, so
    // that the skeleton runs a byte per voxel lighter.
    vtkImageData* simplified = vtkImageData::SafeDownCast(simplify->GetInput());
    toporoot::VoxelBits unmodified(static_cast<int64_t>(simplified->GetNumberOfPoints()));
    {
      const vtkTopoRootImageInput view(
        simplified, simplified->GetPointData()->GetScalars(), association, this->Connectivity);
      std::vector<float> converted;
      view.Field(converted).visit([&](const auto* values) {
        for (vtkIdType i = 0; i < simplified->GetNumberOfPoints(); ++i)
          if (static_cast<float>(values[i]) >= s)
            unmodified.set(i, true);
      });
    }
    hollow->SetInputData(nullptr);
    hollow->GetOutput()->Initialize(); // the filled image is no longer needed

    vtkNew<vtkImageData> segmentation;
    segmentation->ShallowCopy(simplify->GetOutput(0));
    simplify->SetInputData(nullptr);
    simplify->GetOutput(0)->Initialize();
    simplify->GetOutputDataObject(1)->Initialize();
    segmentation->GetPointData()->SetActiveScalars("Label");

    vtkNew<vtkRootSkeleton> skeleton;
    skeleton->SetInputData(segmentation);
    skeleton->SetPruneRatio(this->PruneRatio);
    skeleton->SetMinimumLength(this->MinimumLength);
    skeleton->SetNoiseVoxels(this->NoiseVoxels);
    skeleton->SetMinimumAspectRatio(this->MinimumAspectRatio);
    skeleton->SetResolution(this->Resolution);
    skeleton->SetConnectivity(this->Connectivity);
    if (!runner.run(skeleton, "skeleton", 0.65, 0.85))
      return fail("skeleton");
    logStep("skeleton", runner.Seconds);

    vtkNew<vtkRootCycleBreaking> breaking;
    breaking->SetInputConnection(skeleton->GetOutputPort());
    breaking->SetLambda(this->Lambda);
    breaking->SetStemLowerFraction(this->StemLowerFraction);
    breaking->SetStemUpperFraction(this->StemUpperFraction);
    breaking->SetStemRegionFactor(this->StemRegionFactor);
    breaking->SetMultipleTillers(this->MultipleTillers);
    breaking->SetTaproot(this->Taproot);
    breaking->SetStemEnd(this->StemEnd);
    breaking->SetMinimumAspectRatio(this->MinimumAspectRatio);
    breaking->SetResolution(this->Resolution);
    if (!runner.run(breaking, "cycle breaking", 0.85, 0.9))
      return fail("cycle breaking");
    logStep("cycle breaking", runner.Seconds);

    vtkNew<vtkRootHierarchy> hierarchy;
    hierarchy->SetInputConnection(breaking->GetOutputPort());
    hierarchy->SetStemLowerFraction(this->StemLowerFraction);
    hierarchy->SetStemUpperFraction(this->StemUpperFraction);
    hierarchy->SetStemRegionFactor(this->StemRegionFactor);
    hierarchy->SetTaproot(this->Taproot);
    hierarchy->SetMultipleTillers(this->MultipleTillers);
    hierarchy->SetContinuation(this->Continuation);
    hierarchy->SetStemEnd(this->StemEnd);
    hierarchy->SetGrowthDirection(this->GrowthDirection);
    if (!runner.run(hierarchy, "hierarchy", 0.9, 0.95))
      return fail("hierarchy");
    logStep("hierarchy", runner.Seconds);

    vtkTopoRootFieldData::SetString(hierarchy->GetOutput()->GetFieldData(), "SampleFingerprint", fingerprint);
    vtkNew<vtkRootHierarchyEdits> edits;
    vtkAlgorithm* corrected = hierarchy;
    if (!this->Edits.empty())
    {
      vtkNew<vtkPolyData> found;
      found->ShallowCopy(hierarchy->GetOutput());
      edits->SetInputData(found);
      edits->SetEdits(this->Edits.c_str());
      if (!runner.run(edits, "hierarchy edits", 0.95, 0.95))
        return fail("hierarchy edits");
      logStep("hierarchy edits", runner.Seconds);
      corrected = edits;
    }

    vtkNew<vtkRootWhorls> whorls;
    whorls->SetInputConnection(corrected->GetOutputPort());
    whorls->SetBandwidthFactor(this->WhorlBandwidthFactor);
    whorls->SetClustering(this->WhorlClustering);
    whorls->SetSoilPlane(this->SoilPlane);
    whorls->SetUseGivenSoilPlane(this->UseGivenSoilPlane);
    if (!runner.run(whorls, "whorls", 0.95, 0.96))
      return fail("whorls");
    logStep("whorls", runner.Seconds);

    vtkNew<vtkRootTraits> traits;
    traits->SetInputConnection(whorls->GetOutputPort(0));
    traits->SetInputData(1, segmentation);
    if (!runner.run(traits, "traits", 0.96, 1.0))
      return fail("traits");
    logStep("traits", runner.Seconds);

    vtkImageData* segmentationOut = vtkImageData::GetData(outputVector, SEGMENTATION);
    segmentationOut->ShallowCopy(segmentation);
    {
      // +1 filled, -1 cut, 0 unchanged, as vtkTopologicalSimplification's own.
      vtkUnsignedCharArray* label =
        vtkUnsignedCharArray::SafeDownCast(segmentation->GetPointData()->GetArray("Label"));
      vtkNew<vtkSignedCharArray> edit;
      edit->SetName("Edit");
      edit->SetNumberOfValues(label->GetNumberOfValues());
      const unsigned char* labels = label->GetPointer(0);
      signed char* edits = edit->GetPointer(0);
      for (vtkIdType i = 0; i < label->GetNumberOfValues(); ++i)
        edits[i] = static_cast<signed char>(labels[i] - (unmodified.test(i) ? 1 : 0));
      vtkTopoRootArrayRange::Store(edit);
      segmentationOut->GetPointData()->AddArray(edit);
    }
    vtkPolyData::GetData(outputVector, SKELETON)->ShallowCopy(skeleton->GetOutput());
    vtkPolyData* tree = vtkPolyData::GetData(outputVector, HIERARCHY);
    tree->ShallowCopy(whorls->GetOutput(0));
    vtkTable::GetData(outputVector, WHORLS)->ShallowCopy(whorls->GetOutputDataObject(1));
    vtkTable::GetData(outputVector, LEVEL_TRAITS)->ShallowCopy(traits->GetOutput(0));
    vtkTable::GetData(outputVector, ROOT_TRAITS)->ShallowCopy(traits->GetOutputDataObject(1));
    vtkTable::GetData(outputVector, SYSTEM_TRAITS)->ShallowCopy(traits->GetOutputDataObject(2));
    steps->AddColumn(stepNames);
    steps->AddColumn(stepSeconds);
    steps->AddColumn(stepMemory);
    vtkTable::GetData(outputVector, STEPS)->ShallowCopy(steps);

    // The segmentation records S, N and K; the hierarchy records the chain's
    // own parameters too, so hierarchy.vtp on disk says how it was made.
    using F = vtkTopoRootFieldData;
    vtkFieldData* fd = tree->GetFieldData();
    F::SetNumber(fd, "ShapeThreshold", s);
    F::SetNumber(fd, "AutomaticShapeThreshold", this->AutomaticShapeThreshold ? 1 : 0);
    F::SetNumber(fd, "DownsampleFactor", this->DownsampleFactor);
    F::SetNumber(fd, "FillHollow", this->FillHollow ? 1 : 0);
    F::SetVersion(fd);
    F::SetNumber(vtkImageData::GetData(outputVector, SEGMENTATION)->GetFieldData(), "AutomaticShapeThreshold",
      this->AutomaticShapeThreshold ? 1 : 0);

    // What makes the result doubtful, each with what to try.
    toporoot::AnalysisFigures figures;
    auto value = [](vtkDataObject* o, const char* name, int component = 0) {
      vtkDataArray* a = vtkDataArray::SafeDownCast(o->GetFieldData()->GetAbstractArray(name));
      return a && a->GetNumberOfTuples() > 0 && component < a->GetNumberOfComponents() * a->GetNumberOfTuples()
        ? a->GetComponent(component / a->GetNumberOfComponents(), component % a->GetNumberOfComponents())
        : 0.0;
    };
    for (int k = 0; k < 3; ++k)
      figures.bettiAfter[static_cast<size_t>(k)] = static_cast<int64_t>(value(segmentation, "BettiAfter", k));
    figures.timeLimitReached = value(segmentation, "TimeLimitReached") != 0;
    figures.timeLimit = this->TimeLimit;
    figures.shapeThreshold = s;
    figures.neighbourhoodThreshold = value(segmentation, "NeighbourhoodThreshold");
    figures.kernelThreshold = value(segmentation, "KernelThreshold");
    figures.integerScan = integerScan;
    figures.automaticNeighbourhood = this->AutomaticNeighbourhoodThreshold;
    figures.automaticKernel = this->AutomaticKernelThreshold;
    figures.componentsDropped = static_cast<int64_t>(value(breaking->GetOutput(), "ComponentsDropped"));
    figures.lengthDropped = value(breaking->GetOutput(), "LengthDropped");
    figures.lengthKept = value(breaking->GetOutput(), "LengthKept");
    figures.taproot = this->Taproot;
    for (int k = 0; k < 3; ++k)
      figures.growth[static_cast<size_t>(k)] = value(tree, "GrowthDirection", k);
    figures.growthGiven = value(tree, "GrowthFromSkeleton") == 0;
    if (vtkTable* system = vtkTable::GetData(outputVector, SYSTEM_TRAITS))
      if (system->GetNumberOfRows() > 0 && system->GetColumnByName("root_count"))
        figures.roots = system->GetValueByName(0, "root_count").ToLongLong();
    // The stem's (primary root's) top: the first point of the first polyline.
    if (tree->GetNumberOfLines() > 0 && tree->GetPointData()->GetArray("Radius"))
    {
      vtkIdType count = 0;
      const vtkIdType* ids = nullptr;
      tree->GetLines()->InitTraversal();
      if (tree->GetLines()->GetNextCell(count, ids) && count > 0)
      {
        double top[3], bounds[6];
        tree->GetPoint(ids[0], top);
        segmentation->GetBounds(bounds);
        const double r = tree->GetPointData()->GetArray("Radius")->GetComponent(ids[0], 0);
        double margin = r;
        for (int a = 0; a < 3; ++a)
          margin = std::max(margin, r + segmentation->GetSpacing()[a]);
        for (int a = 0; a < 3; ++a)
          figures.stemTopAtBorder = figures.stemTopAtBorder || top[a] - bounds[2 * a] <= margin ||
            bounds[2 * a + 1] - top[a] <= margin;
      }
    }
    vtkNew<vtkStringArray> warnings;
    warnings->SetName("Warnings");
    for (const std::string& w : toporoot::analysisWarnings(figures))
      warnings->InsertNextValue(w);
    fd->AddArray(warnings);
    return 1;
  });
}

/**
 * @class   vtkRootAnalysis
 * @brief   The whole TopoRoot chain in one filter: grayscale image in, root architecture and traits out.
 *
 * Runs, on the selected scalar array of the input image: optional
 * downsampling by an integer factor (mean of each d x d x d block), hollow
 * stem filling (vtkHollowStemFill), topological simplification
 * (vtkTopologicalSimplification), the curve skeleton (vtkRootSkeleton),
 * cycle breaking (vtkRootCycleBreaking), the hierarchy (vtkRootHierarchy)
 * and the traits (vtkRootTraits, with the segmentation for volume and area).
 * Each step's parameters are properties here, with the step's defaults;
 * ShapeThreshold S is Otsu's threshold unless set, N and K come from the
 * histogram unless set, and with hollow filling on (the default) the
 * automatic N is the fill's, used by both steps. Progress covers the whole
 * chain and abort stops it at the running step.
 *
 * Outputs: 0 the segmentation (vtkImageData, arrays Label and Edit), 1 the
 * skeleton, 2 the hierarchy (polydata, coloured by level), 3 the per-level
 * traits, 4 the per-root traits, 5 the whole-system traits (vtkTable each,
 * as vtkRootTraits documents), 6 the steps: one row per step with columns
 * step, seconds, peak_memory_mb (the process's peak resident memory at the
 * end of the step; -1 where the system does not say). The hierarchy's field
 * data Warnings (strings) says what makes the result doubtful, each with
 * what to try (AnalysisWarnings.h): handles or cavities left, the time
 * limit reached, a margin of one grey level, much of the skeleton left out,
 * a stem cut by the image's border, a plant lying sideways, no roots.
 * 7 the whorls (vtkRootWhorls' table).
 *
 * With Edits, the hierarchy is corrected by hand (vtkRootHierarchyEdits)
 * before whorls and traits: its field data then has EditsApplied,
 * EditsNotApplied and EditsReport, and cell data Edited. The hierarchy's
 * field data SampleFingerprint names the input image (GetSampleFingerprint).
 */
#ifndef vtkRootAnalysis_h
#define vtkRootAnalysis_h

#include "TopoRootFiltersAnalysisModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string>

class vtkImageData;
class vtkPolyData;
class vtkTable;

class TOPOROOTFILTERSANALYSIS_EXPORT vtkRootAnalysis : public vtkImageAlgorithm
{
public:
  static vtkRootAnalysis* New();
  vtkTypeMacro(vtkRootAnalysis, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutputPorts
  {
    SEGMENTATION = 0,
    SKELETON,
    HIERARCHY,
    LEVEL_TRAITS,
    ROOT_TRAITS,
    SYSTEM_TRAITS,
    STEPS,
    WHORLS,
    NUMBER_OF_OUTPUTS
  };

  ///@{
  /// Integer downsampling factor (the original tool's --d). Default 1 (none).
  vtkSetClampMacro(DownsampleFactor, int, 1, 64);
  vtkGetMacro(DownsampleFactor, int);
  ///@}

  ///@{
  /// Segmentation thresholds S, N <= S and K >= S, each automatic unless its
  /// Automatic... flag is turned off.
  vtkSetMacro(ShapeThreshold, double);
  vtkGetMacro(ShapeThreshold, double);
  vtkSetMacro(AutomaticShapeThreshold, bool);
  vtkGetMacro(AutomaticShapeThreshold, bool);
  vtkBooleanMacro(AutomaticShapeThreshold, bool);
  vtkSetMacro(NeighbourhoodThreshold, double);
  vtkGetMacro(NeighbourhoodThreshold, double);
  vtkSetMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkGetMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkBooleanMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkSetMacro(KernelThreshold, double);
  vtkGetMacro(KernelThreshold, double);
  vtkSetMacro(AutomaticKernelThreshold, bool);
  vtkGetMacro(AutomaticKernelThreshold, bool);
  vtkBooleanMacro(AutomaticKernelThreshold, bool);
  ///@}

  ///@{
  /// Hollow stem filling before the simplification. Default on.
  vtkSetMacro(FillHollow, bool);
  vtkGetMacro(FillHollow, bool);
  vtkBooleanMacro(FillHollow, bool);
  ///@}

  ///@{
  /// The simplification: bridge rounds (default 2) and time limit of the
  /// solve in seconds (default 60); 26 (default) or 6 connectivity.
  vtkSetClampMacro(BridgeRounds, int, 0, 10);
  vtkGetMacro(BridgeRounds, int);
  vtkSetMacro(TimeLimit, double);
  vtkGetMacro(TimeLimit, double);
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  ///@}

  ///@{
  /// The skeleton's pruning (vtkRootSkeleton): PruneRatio (default 0.75),
  /// MinimumLength (world units, default 0), NoiseVoxels (default 3),
  /// MinimumAspectRatio (protrusion over own radius, default 5; also the
  /// cycle breaking's limit for the pieces detaching leaves hanging).
  vtkSetClampMacro(PruneRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(PruneRatio, double);
  vtkSetClampMacro(MinimumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumLength, double);
  vtkSetClampMacro(NoiseVoxels, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(NoiseVoxels, double);
  vtkSetClampMacro(MinimumAspectRatio, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumAspectRatio, double);
  /// The smallest detail the scan resolves (world units; 0, the default:
  /// the voxel size), for the skeleton's noise and aspect rules and the
  /// cycle breaking's (vtkRootSkeleton::SetResolution).
  vtkSetClampMacro(Resolution, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Resolution, double);
  ///@}

  ///@{
  /// Cycle breaking and hierarchy: Lambda (default 1), stem thickness
  /// fractions (0.2, 0.9), stem region factor (1.6), taproot and tillers
  /// modes (off), growth direction ((0, 0, 0): from the stem).
  vtkSetClampMacro(Lambda, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Lambda, double);
  vtkSetClampMacro(StemLowerFraction, double, 0.0, 1.0);
  vtkGetMacro(StemLowerFraction, double);
  vtkSetClampMacro(StemUpperFraction, double, 0.0, 1.0);
  vtkGetMacro(StemUpperFraction, double);
  vtkSetClampMacro(StemRegionFactor, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(StemRegionFactor, double);
  vtkSetMacro(Taproot, bool);
  vtkGetMacro(Taproot, bool);
  vtkBooleanMacro(Taproot, bool);
  vtkSetMacro(MultipleTillers, bool);
  vtkGetMacro(MultipleTillers, bool);
  vtkBooleanMacro(MultipleTillers, bool);
  vtkSetVector3Macro(GrowthDirection, double);
  vtkGetVector3Macro(GrowthDirection, double);
  ///@}

  ///@{
  /// Which child continues a root at a junction: vtkRootHierarchy::Geometry
  /// (0, default) or vtkRootHierarchy::Reach (1, the thesis' rule).
  vtkSetClampMacro(Continuation, int, 0, 1);
  vtkGetMacro(Continuation, int);
  /// Where the stem ends: vtkRootHierarchy::Profile (0, default) or
  /// vtkRootHierarchy::Threshold (1, the thesis' stem).
  vtkSetClampMacro(StemEnd, int, 0, 1);
  vtkGetMacro(StemEnd, int);
  ///@}

  ///@{
  /// Whorls (vtkRootWhorls): the width of the kernel over the nodes, in stem
  /// radii. Default 0.1.
  vtkSetClampMacro(WhorlBandwidthFactor, double, 1e-3, 100.0);
  vtkGetMacro(WhorlBandwidthFactor, double);
  /// vtkRootWhorls::Modes (0, the default) or vtkRootWhorls::Mixture (1).
  vtkSetClampMacro(WhorlClustering, int, 0, 1);
  vtkGetMacro(WhorlClustering, int);
  /// A soil plane given by hand (point, normal), used when UseGivenSoilPlane is on.
  vtkSetVector6Macro(SoilPlane, double);
  vtkGetVector6Macro(SoilPlane, double);
  vtkSetMacro(UseGivenSoilPlane, bool);
  vtkGetMacro(UseGivenSoilPlane, bool);
  vtkBooleanMacro(UseGivenSoilPlane, bool);
  ///@}

  ///@{
  /// Corrections by hand (vtkRootHierarchyEdits): the text of an edits file,
  /// applied to the hierarchy before the whorls and traits. Empty (the
  /// default): none. Edits made on another sample (another fingerprint) are
  /// an error before any work is done.
  vtkSetStdStringFromCharMacro(Edits);
  vtkGetCharFromStdStringMacro(Edits);
  ///@}

  /// The sample fingerprint of an image's active scalars (or of `arrayName`),
  /// as the hierarchy's field data SampleFingerprint records it: what an
  /// edits file is checked against. "" for an image without them.
  static std::string GetSampleFingerprint(vtkImageData* image, const char* arrayName = nullptr);

  vtkImageData* GetSegmentation();
  vtkPolyData* GetSkeleton();
  vtkPolyData* GetHierarchy();
  vtkTable* GetLevelTraits();
  vtkTable* GetRootTraits();
  vtkTable* GetSystemTraits();
  vtkTable* GetSteps();
  vtkTable* GetWhorls();

protected:
  vtkRootAnalysis();
  ~vtkRootAnalysis() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int DownsampleFactor = 1;
  double ShapeThreshold = 0.5;
  bool AutomaticShapeThreshold = true;
  double NeighbourhoodThreshold = 0.0;
  bool AutomaticNeighbourhoodThreshold = true;
  double KernelThreshold = 1.0;
  bool AutomaticKernelThreshold = true;
  bool FillHollow = true;
  int BridgeRounds = 2;
  double TimeLimit = 60;
  int Connectivity = 26;
  double PruneRatio = 0.75;
  double MinimumLength = 0;
  double NoiseVoxels = 3;
  double MinimumAspectRatio = 5;
  double Resolution = 0;
  double Lambda = 1;
  std::string Edits;
  double StemLowerFraction = 0.2;
  double StemUpperFraction = 0.9;
  double StemRegionFactor = 1.6;
  bool Taproot = false;
  bool MultipleTillers = false;
  int Continuation = 0;
  int StemEnd = 0;
  double GrowthDirection[3] = { 0, 0, 0 };
  double WhorlBandwidthFactor = 0.1;
  int WhorlClustering = 0;
  double SoilPlane[6] = { 0, 0, 0, 0, 0, 1 };
  bool UseGivenSoilPlane = false;

private:
  vtkRootAnalysis(const vtkRootAnalysis&) = delete;
  void operator=(const vtkRootAnalysis&) = delete;
};

#endif

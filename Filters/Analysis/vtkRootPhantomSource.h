/**
 * @class   vtkRootPhantomSource
 * @brief   Synthetic root images with a known architecture (thesis 3.5.1).
 *
 * Generates a maize root crown after the thesis' protocol (a 2 cm stem, 5-6
 * whorls of 31-69 nodal roots tapering from 0.3 to 0.1 cm, laterals of
 * 0.04 cm and fine laterals of 0.02 cm every 0.3-0.7 cm, bending down; world
 * units are cm, z up), a plant at its real size (Species Maize or Taproot:
 * PlantRootSystem.h; whole, or excavated at ExcavationDepth below the
 * seed), or takes the architecture of an RSML file
 * (RSMLFileName; its own units, roots without a diameter get DefaultRadius),
 * and renders it as a signed distance image: positive inside the roots,
 * negative outside, in world units, plus uniform per-voxel noise of
 * amplitude Noise (the thesis' e, 0 to 0.08 cm).
 *
 * Output 0: vtkImageData, cubic voxels of VoxelSize covering the roots plus
 * Margin, float point array SignedDistance; field data VoxelSize, Noise,
 * Seed, Roots. Output 1: the ground truth, a hierarchy polydata as
 * vtkRootHierarchy writes it (so vtkRootTraits and vtkRSMLWriter apply):
 * one polyline per root, base on its parent's axis, roots shorter than one
 * voxel left out as in the thesis.
 */
#ifndef vtkRootPhantomSource_h
#define vtkRootPhantomSource_h

#include "TopoRootFiltersAnalysisModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <limits>

#include <memory>
#include <string>

class vtkPolyData;

class TOPOROOTFILTERSANALYSIS_EXPORT vtkRootPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkRootPhantomSource* New();
  vtkTypeMacro(vtkRootPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The generator: seed, whorls and nodal roots (0 = drawn from the
  /// protocol's 5-6 and 31-69), highest level (1 nodal, 2 laterals, 3 fine
  /// laterals; default 3), stem diameter (default 2 cm).
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  vtkSetClampMacro(Whorls, int, 0, 20);
  vtkGetMacro(Whorls, int);
  vtkSetClampMacro(NodalRoots, int, 0, 1000);
  vtkGetMacro(NodalRoots, int);
  vtkSetClampMacro(MaximumLevel, int, 1, 3);
  vtkGetMacro(MaximumLevel, int);
  vtkSetMacro(StemDiameter, double);
  vtkGetMacro(StemDiameter, double);
  /// Range of nodal root lengths (cm; defaults 7 and 12: an excavated crown).
  vtkSetVector2Macro(NodalLengthRange, double);
  vtkGetVector2Macro(NodalLengthRange, double);
  /// The soil surface (Protocol only), as a height above the stem's lower
  /// end (cm): nodal roots bear laterals only below it. NaN (the default)
  /// or negative: no soil. The truth's field data SoilLevel records it; its cell data
  /// Whorl gives each nodal root's whorl (1 = the top one, -1 for others).
  vtkSetMacro(SoilLevel, double);
  vtkGetMacro(SoilLevel, double);
  ///@}

  ///@{
  /// What to generate: Protocol (0, the default: the thesis' crowns, with
  /// the parameters above), Maize (1) or Taproot (2): plants at their real
  /// size whose sizes, counts and angles are drawn per seed (only Seed and
  /// MaximumLevel apply to them).
  enum SpeciesType
  {
    Protocol = 0,
    Maize = 1,
    Taproot = 2,
  };
  vtkSetClampMacro(Species, int, Protocol, Taproot);
  vtkGetMacro(Species, int);
  /// Levels of the truth: by the stem region (0, the default: a root whose
  /// base lies within 1.6 stem radii of the stem's axis is nodal, whatever
  /// the architecture nests it under; levels as the method means them, and
  /// as ../shared/notes/accuracy-matching.md judges them) or as generated
  /// (1: the architecture's own, as the thesis' protocol compares them).
  vtkSetClampMacro(TruthLevelsAsGenerated, bool, false, true);
  vtkGetMacro(TruthLevelsAsGenerated, bool);
  vtkBooleanMacro(TruthLevelsAsGenerated, bool);
  /// Maize and Taproot: an excavated crown, every root cut this far below
  /// the seed (cm); 0, the default, keeps the whole plant.
  vtkSetClampMacro(ExcavationDepth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ExcavationDepth, double);
  ///@}

  ///@{
  /// An RSML file to render instead of the generator (empty: generate).
  vtkSetStdStringFromCharMacro(RSMLFileName);
  vtkGetCharFromStdStringMacro(RSMLFileName);
  /// Radius of the RSML roots that have no diameter (0, the default: one voxel).
  vtkSetClampMacro(DefaultRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DefaultRadius, double);
  ///@}

  ///@{
  /// The image: voxel size (default 0.05 cm), margin around the roots
  /// (default 0.3), noise amplitude (default 0), and the width of the band
  /// around the roots where distances are exact (default 0.25; farther
  /// voxels are -Band, plus the noise). MaximumVoxels (default 2^31) guards
  /// against a voxel size that would not fit in memory.
  vtkSetClampMacro(VoxelSize, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(VoxelSize, double);
  vtkSetClampMacro(Margin, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Margin, double);
  vtkSetClampMacro(Noise, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Noise, double);
  vtkSetClampMacro(Band, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(Band, double);
  vtkSetClampMacro(MaximumVoxels, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumVoxels, double);
  ///@}

  /// The ground-truth hierarchy (output 1).
  vtkPolyData* GetTruth();

protected:
  vtkRootPhantomSource();
  ~vtkRootPhantomSource() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Seed = 1;
  int Whorls = 0;
  double SoilLevel = std::numeric_limits<double>::quiet_NaN();
  int NodalRoots = 0;
  int MaximumLevel = 3;
  double StemDiameter = 2.0;
  double NodalLengthRange[2] = { 7, 12 };
  int Species = Protocol;
  bool TruthLevelsAsGenerated = false;
  double ExcavationDepth = 0;
  std::string RSMLFileName;
  double DefaultRadius = 0;
  double VoxelSize = 0.05;
  double Margin = 0.3;
  double Noise = 0;
  double Band = 0.25;
  double MaximumVoxels = 2147483648.0;

private:
  vtkRootPhantomSource(const vtkRootPhantomSource&) = delete;
  void operator=(const vtkRootPhantomSource&) = delete;

  /// The architecture and grid, made in RequestInformation (the extent
  /// depends on them) and kept for RequestData.
  struct Architecture;
  std::unique_ptr<Architecture> Current;
  bool MakeArchitecture();
};

#endif

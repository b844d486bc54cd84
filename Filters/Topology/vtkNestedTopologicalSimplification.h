/**
 * @class   vtkNestedTopologicalSimplification
 * @brief   Simplifies the topology of every shape of a nested sequence
 *          T1 ⊆ T2 ⊆ ... ⊆ Tn (growing roots over time, tissue layers, level
 *          sets) with the least geometric change, keeping the results nested
 *          (Zeng's thesis, ch. 4).
 *
 * Input, by InputMode:
 * - LEVEL_SETS (default): a grayscale image and Levels; shape i is
 *   {I >= level}, levels in any order (shape 1 is the highest level).
 * - NESTING_INDEX: an integer image, per voxel the first shape that holds it
 *   (1..n, 0 none), as this filter writes.
 * - MASKS: one binary mask (nonzero = in) per input connection, innermost
 *   first; they must be nested (the first voxel that is not is reported).
 * The kernel K (never removed; default one voxel of shape 1, the brightest for
 * level sets, else the deepest) and the neighbourhood N (never exceeded;
 * default the whole grid) can be given as point arrays of the first input
 * (KernelArrayName, NeighbourhoodArrayName) or, for level sets, as
 * thresholds (UseKernelThreshold, UseNeighbourhoodThreshold).
 *
 * Candidate cuts and fills are nesting-aware (per-shape kernels grow forward,
 * neighbourhoods shrink backward); each shape's labelling problem is the one
 * vtkTopologicalSimplification solves (with bridges), and a conflict-free
 * labelling of all shapes is searched by Strategy: BEAM search (BeamWidth
 * states), PROPAGATION from every shape, or the OPTIMAL state-space search;
 * TimeLimit bounds the search (the best conflict-free labelling found is kept).
 *
 * Output 0: the simplified sequence as point scalars NestingIndex (uint16);
 * field data: totals, search statistics, parameters. Output 1: a table, one
 * row per shape and a total row: Betti numbers before, after and of the
 * labelling that ignores nesting, geometric cost, voxels cut and filled,
 * candidates. Every shape's topology is recomputed from the output voxels,
 * and nesting is checked voxel by voxel.
 */
#ifndef vtkNestedTopologicalSimplification_h
#define vtkNestedTopologicalSimplification_h

#include "TopoRootFiltersTopologyModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string>
#include <vector>

class vtkTable;

class TOPOROOTFILTERSTOPOLOGY_EXPORT vtkNestedTopologicalSimplification : public vtkImageAlgorithm
{
public:
  static vtkNestedTopologicalSimplification* New();
  vtkTypeMacro(vtkNestedTopologicalSimplification, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InputModes
  {
    LEVEL_SETS = 0,
    NESTING_INDEX = 1,
    MASKS = 2
  };
  enum Strategies
  {
    BEAM = 0,
    PROPAGATION = 1,
    OPTIMAL = 2
  };
  enum GeometricCosts
  {
    UNIT_COST = 0,
    INTENSITY_COST = 1,
    GRADIENT_COST = 2,
    AUTOMATIC_COST = 3 // gradient for level sets (4.6.1), unit otherwise (4.6.2)
  };

  ///@{
  /// LEVEL_SETS (default), NESTING_INDEX or MASKS.
  vtkSetClampMacro(InputMode, int, LEVEL_SETS, MASKS);
  vtkGetMacro(InputMode, int);
  ///@}

  ///@{
  /// The levels of LEVEL_SETS, in any order.
  void SetLevel(int i, double value);
  double GetLevel(int i) const;
  void SetNumberOfLevels(int n);
  int GetNumberOfLevels() const { return static_cast<int>(this->Levels.size()); }
  ///@}

  ///@{
  /// Kernel and neighbourhood as point arrays of the first input (nonzero =
  /// in); empty (default) for none.
  vtkSetStdStringFromCharMacro(KernelArrayName);
  vtkGetCharFromStdStringMacro(KernelArrayName);
  vtkSetStdStringFromCharMacro(NeighbourhoodArrayName);
  vtkGetCharFromStdStringMacro(NeighbourhoodArrayName);
  ///@}

  ///@{
  /// LEVEL_SETS only: the kernel {I >= KernelThreshold} (at least the highest
  /// level) and the neighbourhood {I >= NeighbourhoodThreshold} (at most the
  /// lowest level), when the Use flags are on (default off).
  vtkSetMacro(KernelThreshold, double);
  vtkGetMacro(KernelThreshold, double);
  vtkSetMacro(UseKernelThreshold, bool);
  vtkGetMacro(UseKernelThreshold, bool);
  vtkBooleanMacro(UseKernelThreshold, bool);
  vtkSetMacro(NeighbourhoodThreshold, double);
  vtkGetMacro(NeighbourhoodThreshold, double);
  vtkSetMacro(UseNeighbourhoodThreshold, bool);
  vtkGetMacro(UseNeighbourhoodThreshold, bool);
  vtkBooleanMacro(UseNeighbourhoodThreshold, bool);
  ///@}

  ///@{
  /// BEAM (default), PROPAGATION or OPTIMAL; BeamWidth B (default 1);
  /// TimeLimit: seconds for the search (default 600).
  vtkSetClampMacro(Strategy, int, BEAM, OPTIMAL);
  vtkGetMacro(Strategy, int);
  vtkSetClampMacro(BeamWidth, int, 1, 1000000);
  vtkGetMacro(BeamWidth, int);
  vtkSetMacro(TimeLimit, double);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /// The conflict a search state is split on (thesis 4.5.2): 0 (default) the
  /// one whose two resolutions differ most in label flips, 1 the one where
  /// they differ least (the thesis' text and rationale disagree; see
  /// NestedSearch.h). Changes the search order only.
  vtkSetClampMacro(ConflictChoice, int, 0, 1);
  vtkGetMacro(ConflictChoice, int);
  ///@}

  ///@{
  /// Cost of changing a voxel of a shape: AUTOMATIC_COST (default),
  /// UNIT_COST, INTENSITY_COST (|I - level|; signed distance for masks) or
  /// GRADIENT_COST (|grad I|).
  vtkSetClampMacro(GeometricCost, int, UNIT_COST, AUTOMATIC_COST);
  vtkGetMacro(GeometricCost, int);
  ///@}

  ///@{
  /// As in vtkTopologicalSimplification: 26 (default) or 6; pieces solved
  /// exactly (default 20); bridge rounds of each shape (default 2).
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  vtkSetClampMacro(ExactLimit, int, 0, 30);
  vtkGetMacro(ExactLimit, int);
  vtkSetClampMacro(BridgeRounds, int, 0, 10);
  vtkGetMacro(BridgeRounds, int);
  ///@}

protected:
  vtkNestedTopologicalSimplification();
  ~vtkNestedTopologicalSimplification() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int InputMode = LEVEL_SETS;
  std::vector<double> Levels;
  std::string KernelArrayName;
  std::string NeighbourhoodArrayName;
  double KernelThreshold = 0.0;
  bool UseKernelThreshold = false;
  double NeighbourhoodThreshold = 0.0;
  bool UseNeighbourhoodThreshold = false;
  int Strategy = BEAM;
  int BeamWidth = 1;
  double TimeLimit = 600.0;
  int ConflictChoice = 0;
  int GeometricCost = AUTOMATIC_COST;
  int Connectivity = 26;
  int ExactLimit = 20;
  int BridgeRounds = 2;

private:
  vtkNestedTopologicalSimplification(const vtkNestedTopologicalSimplification&) = delete;
  void operator=(const vtkNestedTopologicalSimplification&) = delete;
};

#endif

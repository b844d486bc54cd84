/**
 * @class   vtkTopologicalSimplification
 * @brief   Removes islands, handles and cavities of a thresholded image with
 *          the least geometric change, choosing globally among candidate cuts
 *          and fills (Zeng's thesis, ch. 2).
 *
 * The shape is {I >= ShapeThreshold} (S). Candidates come from
 * - Thresholds (default): the kernel {I >= K} grows inside the shape and the
 *   neighbourhood {I >= N} shrinks towards it, both keeping their topology;
 *   what the kernel cannot absorb are cuts, what the neighbourhood cannot
 *   give up are fills. N and K are chosen from the histogram unless set.
 * - Masks: the kernel seed and neighbourhood are point arrays of the input
 *   (KernelArrayName, NeighbourhoodArrayName; nonzero = in).
 * - Morphological: cuts = shape minus its opening, fills = closing minus the
 *   shape, with a ball of MorphologicalRadius (world units); unit costs.
 * A labelling of the candidates minimising (b0 + b1 + b2, geometric cost)
 * lexicographically is then found (Mode: Global, or the CutOnly, FillOnly and
 * Greedy baselines), refined by bridges (BridgeRounds). The topology reported
 * is recomputed from the output voxels.
 *
 * Output 0: the segmentation, point arrays Label (uint8, 1 = shape) and Edit
 * (int8: +1 filled, -1 cut, 0 unchanged); field data BettiBefore, BettiAfter,
 * GeometricCost, node and candidate counts, solver statistics, seconds per
 * phase and the parameters used. Output 1: the candidate map, point arrays
 * Candidate (0 background, 1 kernel, 2 cut kept, 3 cut removed, 4 fill added,
 * 5 fill rejected) and NodeId; with GenerateCandidateMap off it holds only
 * the field data (5 bytes per voxel fewer: a pipeline that only wants the
 * segmentation, such as vtkRootAnalysis, turns it off).
 */
#ifndef vtkTopologicalSimplification_h
#define vtkTopologicalSimplification_h

#include "TopoRootFiltersTopologyModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string>

class TOPOROOTFILTERSTOPOLOGY_EXPORT vtkTopologicalSimplification : public vtkImageAlgorithm
{
public:
  static vtkTopologicalSimplification* New();
  vtkTypeMacro(vtkTopologicalSimplification, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CandidateMethods
  {
    THRESHOLDS = 0,
    MASKS = 1,
    MORPHOLOGICAL = 2
  };
  enum Modes
  {
    GLOBAL = 0,
    CUT_ONLY = 1,
    FILL_ONLY = 2,
    GREEDY = 3
  };
  enum GeometricCosts
  {
    UNIT_COST = 0,
    INTENSITY_COST = 1,
    GRADIENT_COST = 2
  };

  ///@{
  /// S: voxels with a value >= S form the shape. Default 0.5.
  vtkSetMacro(ShapeThreshold, double);
  vtkGetMacro(ShapeThreshold, double);
  ///@}

  ///@{
  /// N <= S: the neighbourhood {I >= N} bounds what may be filled. Used when
  /// AutomaticNeighbourhoodThreshold is off.
  vtkSetMacro(NeighbourhoodThreshold, double);
  vtkGetMacro(NeighbourhoodThreshold, double);
  vtkSetMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkGetMacro(AutomaticNeighbourhoodThreshold, bool);
  vtkBooleanMacro(AutomaticNeighbourhoodThreshold, bool);
  ///@}

  ///@{
  /// K >= S: the kernel {I >= K} is never cut. Used when
  /// AutomaticKernelThreshold is off.
  vtkSetMacro(KernelThreshold, double);
  vtkGetMacro(KernelThreshold, double);
  vtkSetMacro(AutomaticKernelThreshold, bool);
  vtkGetMacro(AutomaticKernelThreshold, bool);
  vtkBooleanMacro(AutomaticKernelThreshold, bool);
  ///@}

  ///@{
  /// How candidates are made: THRESHOLDS (default), MASKS or MORPHOLOGICAL.
  vtkSetClampMacro(CandidateMethod, int, THRESHOLDS, MORPHOLOGICAL);
  vtkGetMacro(CandidateMethod, int);
  vtkSetStdStringFromCharMacro(KernelArrayName);
  vtkGetCharFromStdStringMacro(KernelArrayName);
  vtkSetStdStringFromCharMacro(NeighbourhoodArrayName);
  vtkGetCharFromStdStringMacro(NeighbourhoodArrayName);
  vtkSetMacro(MorphologicalRadius, double);
  vtkGetMacro(MorphologicalRadius, double);
  ///@}

  ///@{
  /// GLOBAL (default), CUT_ONLY, FILL_ONLY or GREEDY.
  vtkSetClampMacro(Mode, int, GLOBAL, GREEDY);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// Cost of flipping a voxel: UNIT_COST, INTENSITY_COST (|I - S|, default)
  /// or GRADIENT_COST (|grad I|).
  vtkSetClampMacro(GeometricCost, int, UNIT_COST, GRADIENT_COST);
  vtkGetMacro(GeometricCost, int);
  ///@}

  ///@{
  /// 26 (default) or 6.
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  ///@}

  ///@{
  /// Pieces of the labelling problem with at most this many cuts and fills
  /// are solved exactly (default 20, at most 30); larger ones by local search.
  /// TimeLimit (seconds, default 60; inf: none) bounds the whole solve: past it, pieces
  /// of more than 12 free nodes get the local search too (TimeLimitReached).
  vtkSetClampMacro(ExactLimit, int, 0, 30);
  vtkGetMacro(ExactLimit, int);
  vtkSetMacro(TimeLimit, double);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /// Rounds of bridge refinement (default 2, 0 disables): a rejected fill that
  /// touches two components of the result gives up its cheapest path between
  /// them as a node of its own, and the labelling is solved again.
  vtkSetClampMacro(BridgeRounds, int, 0, 10);
  vtkGetMacro(BridgeRounds, int);
  ///@}

  ///@{
  /// Local search in large pieces re-optimises this many free nodes at a
  /// time, exactly (default 12, 1 to 20; larger is slower and better).
  vtkSetClampMacro(WindowSize, int, 1, 20);
  vtkGetMacro(WindowSize, int);
  ///@}

  ///@{
  /// Whether output 0 holds the Edit array (default on; vtkRootAnalysis adds
  /// its own once the skeleton is made, when less else is held).
  vtkSetMacro(GenerateEdit, bool);
  vtkGetMacro(GenerateEdit, bool);
  vtkBooleanMacro(GenerateEdit, bool);
  ///@}

  ///@{
  /// Whether output 1 holds the Candidate and NodeId arrays (default on).
  vtkSetMacro(GenerateCandidateMap, bool);
  vtkGetMacro(GenerateCandidateMap, bool);
  vtkBooleanMacro(GenerateCandidateMap, bool);
  ///@}

protected:
  vtkTopologicalSimplification();
  ~vtkTopologicalSimplification() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double ShapeThreshold = 0.5;
  double NeighbourhoodThreshold = 0.0;
  bool AutomaticNeighbourhoodThreshold = true;
  double KernelThreshold = 1.0;
  bool AutomaticKernelThreshold = true;
  int CandidateMethod = THRESHOLDS;
  std::string KernelArrayName;
  std::string NeighbourhoodArrayName;
  double MorphologicalRadius = 1.0;
  int Mode = GLOBAL;
  int GeometricCost = INTENSITY_COST;
  int Connectivity = 26;
  int ExactLimit = 20;
  double TimeLimit = 60.0;
  int WindowSize = 12;
  int BridgeRounds = 2;
  bool GenerateCandidateMap = true;
  bool GenerateEdit = true;

private:
  vtkTopologicalSimplification(const vtkTopologicalSimplification&) = delete;
  void operator=(const vtkTopologicalSimplification&) = delete;
};

#endif

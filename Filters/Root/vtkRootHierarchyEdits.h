/**
 * @class   vtkRootHierarchyEdits
 * @brief   Corrections by hand to a root hierarchy, replayed from a list of edits.
 *
 * Input: a hierarchy (vtkRootHierarchy, vtkRootAnalysis, vtkRSMLReader).
 * Edits: the text of an edits file (docs/formats.md, "Edits"; core
 * HierarchyEditsFile.h): mark a root nodal or lateral, attach it to another
 * root, delete it with its laterals, or join two pieces into one root. Each
 * names its roots by their tips, within the file's tolerance (0: twice the
 * skeleton's spacing), so the same file applies again to a re-analysis of the
 * same sample. Levels and ids are recomputed (HierarchyEdits.h says how each
 * edit changes the polylines); vtkRootWhorls and vtkRootTraits after this
 * filter recompute everything below the hierarchy.
 *
 * An edit that no longer applies (its root is gone) changes nothing and is
 * reported: a warning, a row of output 1 and a sentence of field data
 * EditsReport. The file's fingerprint, when it has one and the input's field
 * data has SampleFingerprint (vtkRootAnalysis records it), must be the
 * input's: edits made on another sample are an error.
 *
 * Output 0: the hierarchy as vtkRootHierarchy writes it, the input's other
 * field data kept, with cell data Edited (1 on a root an edit changed) and
 * field data EditsApplied, EditsNotApplied, EditsTolerance, EditsReport
 * ("edit 2: attach: ..." or "edit 3 does not apply: delete: ...", one per edit).
 * Output 1: a table, one row per edit: edit (from 1), action, applied (0/1),
 * message.
 */
#ifndef vtkRootHierarchyEdits_h
#define vtkRootHierarchyEdits_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class vtkFieldData;

class TOPOROOTFILTERSROOT_EXPORT vtkRootHierarchyEdits : public vtkPolyDataAlgorithm
{
public:
  static vtkRootHierarchyEdits* New();
  vtkTypeMacro(vtkRootHierarchyEdits, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The edits file's text (JSON). Empty (the default): no edits.
  vtkSetStdStringFromCharMacro(Edits);
  vtkGetCharFromStdStringMacro(Edits);
  ///@}

  /// Checks `edits` (an edits file's text) against a sample's fingerprint:
  /// "" when they may be applied (no fingerprint on either side, or the
  /// same), else the sentence that refuses them. Throws
  /// std::invalid_argument for text that is not an edits file.
  static std::string CheckSample(const std::string& edits, const std::string& fingerprint);

protected:
  vtkRootHierarchyEdits();
  ~vtkRootHierarchyEdits() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string Edits;

private:
  vtkRootHierarchyEdits(const vtkRootHierarchyEdits&) = delete;
  void operator=(const vtkRootHierarchyEdits&) = delete;
};

#endif

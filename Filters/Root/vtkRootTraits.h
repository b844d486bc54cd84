/**
 * @class   vtkRootTraits
 * @brief   Traits of a root hierarchy per root, per level and for the whole system (thesis 3.4.4).
 *
 * Input 0: a hierarchy (vtkRootHierarchy or vtkRSMLReader). Input 1
 * (optional): the segmentation, an image whose selected array is a binary
 * mask (Label), for the system's volume and surface area.
 *
 * Output 0: one row per group: stem, each level by name (nodal, lateral 1 ..
 * lateral L-1), laterals (levels >= 2), all roots (levels >= 1); columns
 * group, level (-1 for laterals and all roots), count, total_length,
 * average_length, average_radius, average_diameter, average_tortuosity,
 * average_emergence_angle, average_midpoint_angle, average_tip_angle,
 * average_children. Output 1: one row per root: root_id, parent_id (-1 for a
 * stem), level, level_name, length, radius, diameter, tortuosity,
 * emergence_angle, midpoint_angle, tip_angle, children, base_x, base_y,
 * base_z, tip_x, tip_y, tip_z. Output 2: one row of whole-system traits:
 * stem_length, stem_radius, stem_diameter, total_length, root_count,
 * average_length, depth, width, convex_hull_volume, volume, surface_area,
 * growth_x, growth_y, growth_z. A value without meaning is NaN: a stem's
 * angles, averages over an empty group, volume and surface area without a
 * segmentation (the CLI writes these as empty cells, and -1 ids and levels
 * too).
 * World units and degrees; angles are between the growth direction and the
 * chord from a root's base to its point at EmergenceFraction /
 * MidpointFraction of its length / its tip.
 */
#ifndef vtkRootTraits_h
#define vtkRootTraits_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkTableAlgorithm.h"

class TOPOROOTFILTERSROOT_EXPORT vtkRootTraits : public vtkTableAlgorithm
{
public:
  static vtkRootTraits* New();
  vtkTypeMacro(vtkRootTraits, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Where along a root (fraction of its length) the emergence and midpoint
  /// angles are measured. Defaults 0.1 and 0.5.
  vtkSetClampMacro(EmergenceFraction, double, 0.001, 1.0);
  vtkGetMacro(EmergenceFraction, double);
  vtkSetClampMacro(MidpointFraction, double, 0.001, 1.0);
  vtkGetMacro(MidpointFraction, double);
  ///@}

  /// The segmentation (optional second input).
  void SetSegmentationConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkRootTraits();
  ~vtkRootTraits() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double EmergenceFraction = 0.1;
  double MidpointFraction = 0.5;

private:
  vtkRootTraits(const vtkRootTraits&) = delete;
  void operator=(const vtkRootTraits&) = delete;
};

#endif

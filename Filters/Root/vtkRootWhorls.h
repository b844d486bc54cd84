/**
 * @class   vtkRootWhorls
 * @brief   Whorls of nodal roots and the soil plane of a root hierarchy (thesis 3.6, 5).
 *
 * Input: a hierarchy (vtkRootHierarchy, vtkRSMLReader). Nodal roots are
 * clustered along their stem on their nodes, the line of their first stem
 * radius followed back to the stem's axis: whorls are the modes of the
 * nodes' density, a kernel BandwidthFactor stem radii wide (RootWhorls.h), or
 * with Clustering Mixture a Gaussian mixture whose number of whorls comes from
 * the nodes (BIC). With
 * UseInputWhorls and a cell array Whorl on the input (a ground truth), that
 * assignment is described instead. The soil plane is where first-order
 * laterals start to leave their parents in numbers along the growth
 * direction (SoilPlane.h), or the plane given by SetSoilPlane.
 *
 * Output 0: the input with cell data Whorl (1 = the top whorl; -1 for a
 * root that is not nodal and for the stem region) and AboveSoil (1 above
 * the plane, 0 below, -1 without a plane or for a root that is not nodal),
 * and field data WhorlCount, SoilPlane (point and unit normal along the
 * growth, NaN when not found), SoilPlaneGiven, SoilPlaneLaterals.
 * Output 1: a table, one row per whorl: whorl, stem_id, centroid_x/y/z (of
 * its roots' emergence points), height and node_height (along the stem from
 * its top), nodal_roots, mean_emergence_angle, distance_to_next (NaN for a
 * stem's last), above_soil (of its node, on the stem; -1 without a plane).
 * A nodal root is above or below the soil by where it leaves the stem.
 * Output 2: the whorls' centroids as vertices with point data Whorl,
 * NodalRoots, Height, AboveSoil: shown as glyphs.
 * Output 3: the soil plane as a square across the root system (empty
 * without a plane).
 */
#ifndef vtkRootWhorls_h
#define vtkRootWhorls_h

#include "TopoRootFiltersRootModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TOPOROOTFILTERSROOT_EXPORT vtkRootWhorls : public vtkPolyDataAlgorithm
{
public:
  static vtkRootWhorls* New();
  vtkTypeMacro(vtkRootWhorls, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The width of the kernel over the nodes, in stem radii. Default 0.1.
  vtkSetClampMacro(BandwidthFactor, double, 1e-3, 100.0);
  vtkGetMacro(BandwidthFactor, double);
  ///@}

  ///@{
  /// How nodes are grouped: Modes (0, the default: of their density, a
  /// kernel BandwidthFactor wide) or Mixture (1: a Gaussian mixture whose
  /// number of whorls and spread come from the nodes, by BIC).
  enum Clusterings
  {
    Modes = 0,
    Mixture = 1,
  };
  vtkSetClampMacro(Clustering, int, Modes, Mixture);
  vtkGetMacro(Clustering, int);
  ///@}

  ///@{
  /// Describe the input's own cell array Whorl instead of clustering. Default off.
  vtkSetMacro(UseInputWhorls, bool);
  vtkGetMacro(UseInputWhorls, bool);
  vtkBooleanMacro(UseInputWhorls, bool);
  ///@}

  ///@{
  /// A soil plane given by hand (point x, y, z and normal nx, ny, nz), used
  /// when UseGivenSoilPlane is on. Default off.
  vtkSetVector6Macro(SoilPlane, double);
  vtkGetVector6Macro(SoilPlane, double);
  vtkSetMacro(UseGivenSoilPlane, bool);
  vtkGetMacro(UseGivenSoilPlane, bool);
  vtkBooleanMacro(UseGivenSoilPlane, bool);
  ///@}

  ///@{
  /// Look for the soil plane when none is given. Default on; off: no plane
  /// (a ground truth without soil).
  vtkSetMacro(FindSoilPlane, bool);
  vtkGetMacro(FindSoilPlane, bool);
  vtkBooleanMacro(FindSoilPlane, bool);
  ///@}

  ///@{
  /// The soil line's smoothing, in stem radii. Default 0.5.
  vtkSetClampMacro(SoilBandwidthFactor, double, 1e-3, 100.0);
  vtkGetMacro(SoilBandwidthFactor, double);
  ///@}

protected:
  vtkRootWhorls();
  ~vtkRootWhorls() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double BandwidthFactor = 0.1;
  int Clustering = Modes;
  bool UseInputWhorls = false;
  double SoilPlane[6] = { 0, 0, 0, 0, 0, 1 };
  bool UseGivenSoilPlane = false;
  bool FindSoilPlane = true;
  double SoilBandwidthFactor = 0.5;

private:
  vtkRootWhorls(const vtkRootWhorls&) = delete;
  void operator=(const vtkRootWhorls&) = delete;
};

#endif

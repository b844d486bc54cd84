/**
 * @class   vtkRSMLReader
 * @brief   Reads RSML (Root System Markup Language) files into a root hierarchy.
 *
 * Lenient: real files often break the schema (no metadata, undeclared
 * attributes, sample values as text), and 2D files have no z (read as 0).
 * Every <root> becomes one polyline (points base to tip), with cell data
 * Level, RootId (document order), ParentRootId (the enclosing root, -1 for
 * the plant's own), StemRegion (0), and point data Radius (half the
 * "diameter" function, 0 without one), Level and RootId. Level is the
 * root's "level" property when present (as vtkRSMLWriter writes it), else
 * its nesting depth (1 for a plant's roots). With "whorl" or "above-soil"
 * properties on any root (vtkRSMLWriter writes them for nodal roots), cell
 * data Whorl and AboveSoil too (-1 where a root has none), as vtkRootWhorls
 * makes them. Coordinates and radii are in
 * the file's <unit>: RSML stores pixels, and <resolution> is pixels per unit
 * (SmartRoot writes inch and 300 for a 300 dpi scan), so each is divided by
 * the resolution (1 when absent). Field data: Unit, Resolution, Software
 * (from the metadata when present), Plants, Roots, and GrowthDirection from
 * the plant's "growth-direction" property (vtkRSMLWriter writes it), so that
 * the traits of a file read back are those it was written with. Output is the
 * same hierarchy polydata as vtkRootHierarchy's, so vtkRootTraits applies.
 * A file that is not XML, or has no <rsml> root with roots, is an error.
 */
#ifndef vtkRSMLReader_h
#define vtkRSMLReader_h

#include "TopoRootIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class TOPOROOTIO_EXPORT vtkRSMLReader : public vtkPolyDataAlgorithm
{
public:
  static vtkRSMLReader* New();
  vtkTypeMacro(vtkRSMLReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  static bool CanReadFile(const char* path);

protected:
  vtkRSMLReader();
  ~vtkRSMLReader() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string FileName;

private:
  vtkRSMLReader(const vtkRSMLReader&) = delete;
  void operator=(const vtkRSMLReader&) = delete;
};

#endif

/**
 * @class   vtkTopoRootPLYReader
 * @brief   Reads the skeleton written by the original TopoRoot tool (ASCII PLY) and its annotations.
 *
 * The PLY holds vertices (properties such as bt2, level, radius, x, y, z) and
 * edges (vertex1, vertex2). The output is polydata with one 2-point line per
 * edge (so it feeds vtkRootCycleBreaking and vtkRootHierarchy directly) and
 * point data Radius (from radius), OriginalLevel (the file's level: 0 stem
 * path, 1 stem region, 2 nodal roots, 3 first-order laterals, ...), and every
 * other vertex property under its own name. When the annotation file
 * (name-annotations.txt beside name.ply) is present, point data StemPath and
 * StemRegion (1 on the annotated points) and field data
 * AnnotatedRootsPerLevel (index = the annotation's level: 1 nodal, ...).
 * A file that is not an ASCII TopoRoot PLY, or whose body does not hold what
 * its header declares, is an error naming the file.
 */
#ifndef vtkTopoRootPLYReader_h
#define vtkTopoRootPLYReader_h

#include "TopoRootIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class TOPOROOTIO_EXPORT vtkTopoRootPLYReader : public vtkPolyDataAlgorithm
{
public:
  static vtkTopoRootPLYReader* New();
  vtkTypeMacro(vtkTopoRootPLYReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  ///@{
  /// Read the annotation file when present. Default on.
  vtkSetMacro(ReadAnnotations, bool);
  vtkGetMacro(ReadAnnotations, bool);
  vtkBooleanMacro(ReadAnnotations, bool);
  ///@}

  static bool CanReadFile(const char* path);

protected:
  vtkTopoRootPLYReader();
  ~vtkTopoRootPLYReader() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string FileName;
  bool ReadAnnotations = true;

private:
  vtkTopoRootPLYReader(const vtkTopoRootPLYReader&) = delete;
  void operator=(const vtkTopoRootPLYReader&) = delete;
};

#endif

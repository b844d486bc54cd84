/**
 * @class   vtkRSMLWriter
 * @brief   Writes a root hierarchy as RSML 1 (valid against the RSML schema).
 *
 * The input is a hierarchy (vtkRootHierarchy, vtkRSMLReader). One <plant>;
 * every root becomes a <root> nested in its parent's (stems, or the primary
 * root in taproot mode, in the plant), with its polyline from base to tip, a
 * "diameter" function (twice the Radius at every point) and a "level"
 * property (0 stem, 1 nodal, ...; declared in the metadata), and the plant
 * has a "growth-direction" property (the hierarchy's GrowthDirection, which
 * the angles are measured against). The stem
 * region off the stem path is not a root and is left out. The file is
 * written to a temporary name and renamed, so a failed write leaves no
 * half-written file.
 *
 * Units, as RSML has them: geometry and diameters are in pixels, <unit> names
 * the physical unit and <resolution> is pixels per unit (SmartRoot writes
 * inch and 300 for a 300 dpi scan). The input is in world units (Unit), so
 * each coordinate is written times Resolution; at the default 1 a pixel is
 * one Unit, which every reader scales right whichever way it reads the
 * resolution.
 */
#ifndef vtkRSMLWriter_h
#define vtkRSMLWriter_h

#include "TopoRootIOModule.h" // for export macro
#include "vtkWriter.h"

#include <string>

class TOPOROOTIO_EXPORT vtkRSMLWriter : public vtkWriter
{
public:
  static vtkRSMLWriter* New();
  vtkTypeMacro(vtkRSMLWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  ///@{
  /// The physical unit of the input's coordinates (RSML <unit>). Default "pixel".
  vtkSetStdStringFromCharMacro(Unit);
  vtkGetCharFromStdStringMacro(Unit);
  ///@}

  ///@{
  /// RSML <resolution>: pixels per Unit; coordinates are written times it. Default 1.
  vtkSetMacro(Resolution, double);
  vtkGetMacro(Resolution, double);
  ///@}

  /// Whether the last Write() succeeded.
  bool GetSucceeded() const { return this->Succeeded; }

protected:
  vtkRSMLWriter() = default;
  ~vtkRSMLWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;
  std::string Unit = "pixel";
  double Resolution = 1.0;
  bool Succeeded = false;

private:
  vtkRSMLWriter(const vtkRSMLWriter&) = delete;
  void operator=(const vtkRSMLWriter&) = delete;
};

#endif

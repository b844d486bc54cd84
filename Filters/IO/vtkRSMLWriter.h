/**
 * @class   vtkRSMLWriter
 * @brief   Writes a root hierarchy as RSML 1 (valid against the RSML schema).
 *
 * The input is a hierarchy (vtkRootHierarchy, vtkRSMLReader). One <plant>;
 * every root becomes a <root> nested in its parent's (stems, or the primary
 * root in taproot mode, in the plant), with its polyline from base to tip in
 * world units (Unit, default "pixel", and Resolution in the metadata), a
 * "diameter" function (twice the Radius at every point) and a "level"
 * property (0 stem, 1 nodal, ...; declared in the metadata). The stem
 * region off the stem path is not a root and is left out. The file is
 * written to a temporary name and renamed, so a failed write leaves no
 * half-written file.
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
  /// The unit of the coordinates (RSML metadata). Default "pixel".
  vtkSetStdStringFromCharMacro(Unit);
  vtkGetCharFromStdStringMacro(Unit);
  ///@}

  ///@{
  /// RSML resolution (units per pixel of the image). Default 1.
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

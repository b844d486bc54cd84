/**
 * @class   vtkImageStackReader
 * @brief   Reads a 3D image from a stack of 2D slices or from one 3D file.
 *
 * FileName may be
 * - a directory: every PNG or TIFF file in it is a slice, in natural order
 *   (slice2 before slice10);
 * - a wildcard pattern such as "scan/img_*.tif";
 * - one 3D file: MetaImage (.mha/.mhd), NRRD (.nrrd/.nhdr), NIfTI (.nii,
 *   .nii.gz), multi-page TIFF, VTK XML image (.vti) or legacy VTK structured
 *   points (.vtk). NRRD headers that ITK rejects as off-specification are
 *   read with VTK's NRRD reader instead.
 *
 * Slices and files are read with ITK (8- and 16-bit integers, 32-bit integers
 * and floats, single component). The pixel type is kept; the output has one
 * point-data array "Intensity". Spacing and origin come from the file; for a
 * slice stack the spacing along z is SliceSpacing (default 1), and rows are
 * flipped so that y grows upwards, as with ParaView's own PNG and TIFF readers.
 * VoxelSize, when set, replaces the spacing of any input.
 *
 * SpatialUnit names the unit of the spacing where the file carries it:
 * "mm" for MetaImage, NRRD and NIfTI (ITK reads them in millimetres and
 * converts NIfTI's own units), a .vti's "SpatialUnit" field (TopoRoot's
 * phantoms write one); "" for slices, TIFF and other VTK files, which say
 * nothing. A non-empty unit is also put in the output's field data.
 *
 * A missing directory, an empty stack, slices of mixed sizes or pixel types,
 * colour images and unreadable files are reported with vtkErrorMacro.
 */
#ifndef vtkImageStackReader_h
#define vtkImageStackReader_h

#include "TopoRootIOModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class TOPOROOTIO_EXPORT vtkImageStackReader : public vtkImageAlgorithm
{
public:
  static vtkImageStackReader* New();
  vtkTypeMacro(vtkImageStackReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Directory, wildcard pattern or 3D image file.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Distance between slices of a 2D stack (ignored for 3D files). Default 1.
  vtkSetMacro(SliceSpacing, double);
  vtkGetMacro(SliceSpacing, double);
  ///@}

  ///@{
  /// Voxel size (x, y, z, world units) replacing the file's spacing; 0 0 0
  /// (default) keeps the file's.
  vtkSetVector3Macro(VoxelSize, double);
  vtkGetVector3Macro(VoxelSize, double);
  ///@}

  /// The unit of the spacing where the file states it (see above), else ""
  /// (after an update).
  const char* GetSpatialUnit() const { return this->SpatialUnit.c_str(); }

  ///@{
  /// When set and a VTK XML image (.vti) holds a point array of this name,
  /// only that array is read (as the active scalars); the file's other
  /// arrays are skipped, e.g. a segmentation's Edit array when only its
  /// Label is used. Empty (default), or no such array: every array is read.
  vtkSetStdStringFromCharMacro(PointArrayName);
  vtkGetCharFromStdStringMacro(PointArrayName);
  ///@}

  /// Number of slice files found for the current FileName (1 for a 3D file,
  /// 0 before the first update).
  int GetNumberOfFiles() const { return static_cast<int>(this->Files.size()); }

  /// True when the file is a format this reader handles (used by ParaView).
  static bool CanReadFile(const char* path);

protected:
  vtkImageStackReader();
  ~vtkImageStackReader() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string FileName;
  double SliceSpacing = 1.0;
  double VoxelSize[3] = { 0, 0, 0 };
  std::string PointArrayName;
  std::string SpatialUnit;

private:
  vtkImageStackReader(const vtkImageStackReader&) = delete;
  void operator=(const vtkImageStackReader&) = delete;

  struct Header
  {
    int Dims[3] = { 0, 0, 0 };
    double Spacing[3] = { 1, 1, 1 };
    double Origin[3] = { 0, 0, 0 };
    int VTKType = 0;
  };

  bool ResolveFiles(std::string& error);
  bool ReadStack(vtkImageData* output, std::string& error);
  bool ReadVTKFile(std::string& error);
  void AddSpatialUnit(vtkImageData* output) const;

  std::vector<std::string> Files;
  bool IsStack = false;  // one slice per file
  bool FlipRows = false; // 2D formats store the top row first
  Header Info;
  vtkSmartPointer<vtkImageData> VTKImage; // content of files read by VTK readers
  bool ReadByVTK = false;                  // the file is one of those
};

#endif

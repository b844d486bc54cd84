// Our own strict reading of image headers, before a file reaches the ITK,
// VTK or libpng readers we call: those trust declared sizes (a MetaImage
// whose raw file is short is read as a padded image; a header of 1e15
// voxels aborts), abort inside libpng on a bad chunk, or crash or hang on
// malformed NRRD and NIfTI headers. Each check returns "" when the file may
// be handed on, else one sentence naming the file and the problem.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace toporoot
{

/// Physical memory of this machine in bytes (0 when the system does not say).
double physicalMemoryBytes();

/// "" when an image of nx x ny x nz voxels of `bytesPerVoxel` fits in this
/// machine's memory, else "not enough memory for a ... image (... voxels,
/// about ... GB; this machine has ... GB)".
std::string checkImageFitsMemory(double nx, double ny, double nz, double bytesPerVoxel);

/// MetaImage (.mha, .mhd): NDims, DimSize, ElementType, spacing and the
/// data's size (a separate raw file, or after the header) against what the
/// header declares, for binary data (compressed data is inflated to count).
std::string checkMetaImageHeader(const std::string& path);

/// NIfTI-1 (.nii, .nii.gz, .hdr/.img pairs): sizes, data type, finite
/// spacing and orientation, data size (a .nii.gz is inflated to count it).
std::string checkNiftiHeader(const std::string& path);

/// NRRD (.nrrd, .nhdr): the magic, a complete header (ended by a blank line
/// when the data is attached), dimension, sizes, type, encoding, and the size
/// of raw or gzip data (inflated to count).
std::string checkNrrdHeader(const std::string& path);

/// What a NRRD header declares, as checkNrrdHeader reads it.
struct NrrdDeclaration
{
  std::vector<int64_t> sizes;
  int elementBytes = 0;
  std::string encoding;
  bool endian = false; // an "endian" field is given
  /// The unit of the spatial axes ("space units", or "units" of the axes
  /// with a spacing), one for all: "mm", "cm", "um" (for "microns", "µm"),
  /// another name as written; empty when the header says none.
  std::string spaceUnit;
};

/// checkNrrdHeader, which also gives what the header declares (when it
/// returns "").
std::string checkNrrdHeader(const std::string& path, NrrdDeclaration& declared);

/// PNG: the signature, every chunk whole with its CRC, an IHDR of a sane
/// size first and an IEND last.
std::string checkPngFile(const std::string& path);

/// VTK XML (.vti, .vtp): the element nesting (at most 64), every DataArray's
/// type, component and tuple counts against the file's size (compressed
/// data included) and memory, and an image's
/// extent, spacing and origin (finite numbers). Only the XML part is read:
/// the scan ends at <AppendedData>.
std::string checkVtkXmlFile(const std::string& path);

/// Legacy VTK (.vtk) structured points: the header lines, DIMENSIONS,
/// SPACING and ORIGIN (finite), POINT_DATA against the dimensions, the
/// SCALARS type and components, and the data's size against the file's
/// (binary values, or at least two bytes per ASCII value). A FIELD block is
/// left to VTK, past its count of arrays (0 to 1000).
std::string checkLegacyVtkFile(const std::string& path);

/// The image formats we read, by their file names: the one place that knows
/// which extensions a format has (the checks below and the reader's match of
/// a file's name to the reader ITK picks by content both go by it).
enum class ImageFormat
{
  Unknown,
  MetaImage, // .mha .mhd
  Nifti,     // .nii .nii.gz, and Analyze's .hdr (header) / .img (data)
  Nrrd,      // .nrrd .nhdr
  Png,       // .png
  Tiff,      // .tif .tiff
  VtkXml,    // .vti .vtp
  VtkLegacy  // .vtk
};
ImageFormat imageFormatOf(const std::string& path);
/// "MetaImage", "NIfTI", ...; its first extension (".mha", ".nii", ...).
const char* imageFormatName(ImageFormat format);
const char* imageFormatExtension(ImageFormat format);

/// The check for `path` by its extension ("" for formats not checked here).
std::string checkImageFile(const std::string& path);

} // namespace toporoot

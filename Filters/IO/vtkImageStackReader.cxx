#include "vtkImageStackReader.h"

#include "Excerpt.h"
#include "vtkTopoRootFieldData.h"
#include "FileSeries.h"
#include "VolumeFileChecks.h"
#include "vtkTopoRootArrayRange.h"
#include "vtkTopoRootRequest.h"

#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkStructuredPoints.h"
#include "vtkStructuredPointsReader.h"
#include "vtkXMLImageDataReader.h"

#include "itkImageIOBase.h"
#include "itkImageIOFactory.h"
#include "itkMetaImageIOFactory.h"
#include "itkNiftiImageIOFactory.h"
#include "itkNrrdImageIOFactory.h"
#include "itkPNGImageIOFactory.h"
#include "itkTIFFImageIOFactory.h"

#include <algorithm>
#include <climits>
#include <cstdarg>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>

vtkStandardNewMacro(vtkImageStackReader);

// ITK's own copy of libtiff (symbols prefixed itk_), whose header ITK does
// not install: its handlers of warnings and errors.
extern "C"
{
  using ItkTiffHandler = void (*)(const char*, const char*, va_list);
  ItkTiffHandler itk_TIFFSetWarningHandler(ItkTiffHandler);
  ItkTiffHandler itk_TIFFSetErrorHandler(ItkTiffHandler);
}

namespace
{
const std::vector<std::string> kSliceExtensions = { ".png", ".tif", ".tiff" };
const std::vector<std::string> kITKVolumeExtensions = { ".mha", ".mhd", ".nrrd", ".nhdr", ".nii",
  ".nii.gz" };

// The application does not go through ITK's CMake factory registration, so
// the IO classes we support are registered explicitly, once.
void registerImageIOFactories()
{
  static std::once_flag once;
  std::call_once(once, [] {
    // ITK's warnings (an Analyze file "is deprecated", ...) are not ours to
    // print: our own checks and errors say what matters, in one sentence.
    itk::Object::GlobalWarningDisplayOff();
    // Nor are those of the libtiff inside ITK, which prints them to the
    // terminal itself ("Unknown field with tag 512"); ITK turns its failures
    // into exceptions, which we report.
    itk_TIFFSetWarningHandler(nullptr);
    itk_TIFFSetErrorHandler(nullptr);
    itk::PNGImageIOFactory::RegisterOneFactory();
    itk::TIFFImageIOFactory::RegisterOneFactory();
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
  });
}

int vtkTypeOf(itk::IOComponentEnum component)
{
  switch (component)
  {
    case itk::IOComponentEnum::UCHAR:
      return VTK_UNSIGNED_CHAR;
    case itk::IOComponentEnum::CHAR:
      return VTK_SIGNED_CHAR;
    case itk::IOComponentEnum::USHORT:
      return VTK_UNSIGNED_SHORT;
    case itk::IOComponentEnum::SHORT:
      return VTK_SHORT;
    case itk::IOComponentEnum::UINT:
      return VTK_UNSIGNED_INT;
    case itk::IOComponentEnum::INT:
      return VTK_INT;
    case itk::IOComponentEnum::FLOAT:
      return VTK_FLOAT;
    case itk::IOComponentEnum::DOUBLE:
      return VTK_DOUBLE;
    default:
      return 0;
  }
}

// MetaIO (inside ITK) prints its complaints to std::cerr ("MetaImage: Read:
// cannot construct file") before ITK throws; ITK's exception is what we
// report, in one sentence, so what it prints while reading is held back.
class QuietStandardError
{
public:
  QuietStandardError()
    : Saved(std::cerr.rdbuf(this->Held.rdbuf()))
  {
  }
  ~QuietStandardError() { std::cerr.rdbuf(this->Saved); }
  QuietStandardError(const QuietStandardError&) = delete;
  QuietStandardError& operator=(const QuietStandardError&) = delete;

private:
  std::ostringstream Held;
  std::streambuf* Saved;
};

// An ITK exception as one clause: its first line without the object's
// address ("ITK ERROR: MetaImageIO(0x55807c8a3280): File cannot be read" ->
// "File cannot be read"). NRRD's first line only says "Error reading f:"; the
// cause is the last line of teem's stack ("[nrrd] _nrrdHeaderCheck: type
// (short) and encoding (raw) require endian info").
std::string describe(const itk::ExceptionObject& e)
{
  std::vector<std::string> lines;
  std::istringstream in(e.GetDescription());
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      lines.push_back(line);
  if (lines.empty())
    return "the reader gave no reason";
  std::string d = lines.front();
  for (const char* prefix : { "ITK ERROR: ", "itk::ERROR: " })
  {
    const size_t object = d.find("): ");
    if (d.rfind(prefix, 0) == 0 && object != std::string::npos)
      d = d.substr(object + 3);
  }
  if (d.rfind("ReadImageInformation: ", 0) == 0)
    d = d.substr(22);
  const std::string& last = lines.back();
  if (!d.empty() && d.back() == ':' && lines.size() > 1 && last.rfind("[", 0) == 0)
  {
    const size_t function = last.find(": ");
    d = function == std::string::npos ? last : last.substr(function + 2);
  }
  while (!d.empty() && (d.back() == '\r' || d.back() == ' '))
    d.pop_back();
  return d.empty() || d.back() == '.' ? d : d + ".";
}

// 2D image files store the top row first; VTK (and ParaView's own PNG/TIFF
// readers) put row 0 at the bottom. Flipping keeps slices read here aligned
// with the same files opened by ParaView.
void flipRows(char* slice, size_t rowBytes, int rows)
{
  std::vector<char> tmp(rowBytes);
  for (int top = 0, bottom = rows - 1; top < bottom; ++top, --bottom)
  {
    char* a = slice + top * rowBytes;
    char* b = slice + bottom * rowBytes;
    std::copy(a, a + rowBytes, tmp.data());
    std::copy(b, b + rowBytes, a);
    std::copy(tmp.data(), tmp.data() + rowBytes, b);
  }
}

bool contains(const std::vector<std::string>& list, const std::string& s)
{
  return std::find(list.begin(), list.end(), s) != list.end();
}

// Our own header check of `file` before ITK, VTK or libpng sees it; false
// with `error` set (one sentence) when it must not be handed on.
bool passesOwnChecks(const std::string& file, std::string& error)
{
  std::string problem = toporoot::checkImageFile(file);
  if (problem.empty())
    return true;
  problem[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(problem[0])));
  error = problem + ".";
  return false;
}

itk::ImageIOBase::Pointer openImageIO(const std::string& file, std::string& error)
{
  if (!passesOwnChecks(file, error))
    return nullptr;
  registerImageIOFactories();
  itk::ImageIOBase::Pointer io =
    itk::ImageIOFactory::CreateImageIO(file.c_str(), itk::IOFileModeEnum::ReadMode);
  if (!io)
  {
    error = "'" + file + "' is not an image that can be read (PNG, TIFF, MetaImage, NRRD, NIfTI).";
    return nullptr;
  }
  // ITK picks its reader by content; our checks go by the name. A PNG named
  // .vtp aborted inside libpng, unchecked: the name must match the content.
  using toporoot::ImageFormat;
  static const std::pair<const char*, ImageFormat> kReaders[] = { { "PNGImageIO", ImageFormat::Png },
    { "TIFFImageIO", ImageFormat::Tiff }, { "NiftiImageIO", ImageFormat::Nifti },
    { "MetaImageIO", ImageFormat::MetaImage }, { "NrrdImageIO", ImageFormat::Nrrd } };
  for (const auto& [reader, format] : kReaders)
    if (std::string(reader) == io->GetNameOfClass() && toporoot::imageFormatOf(file) != format)
    {
      error = "'" + file + "' holds a " + toporoot::imageFormatName(format) + " image but is not named " +
        toporoot::imageFormatExtension(format) + ": name a file by its format.";
      return nullptr;
    }
  io->SetFileName(file);
  return io;
}

// Opens `file` and reads its header: size, spacing, origin, VTK scalar type.
// Returns the ImageIO, ready to read pixels, or null with `error` set.
itk::ImageIOBase::Pointer readImageInformation(const std::string& file, int dims[3],
  double spacing[3], double origin[3], int& vtkType, std::string& error)
{
  itk::ImageIOBase::Pointer io = openImageIO(file, error);
  if (!io)
    return nullptr;
  try
  {
    const QuietStandardError quiet;
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& e)
  {
    error = "Cannot read '" + file + "': " + describe(e);
    return nullptr;
  }
  if (io->GetNumberOfComponents() != 1)
  {
    std::ostringstream s;
    s << "'" << file << "' has " << io->GetNumberOfComponents() << " components per pixel ("
      << itk::ImageIOBase::GetPixelTypeAsString(io->GetPixelType())
      << "); a single-component grayscale image is needed.";
    error = s.str();
    return nullptr;
  }
  vtkType = vtkTypeOf(io->GetComponentType());
  if (vtkType == 0)
  {
    error = "'" + file + "' has pixel type " +
      itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()) +
      ", which is not supported (8/16/32-bit integers, float, double).";
    return nullptr;
  }
  const unsigned int n = io->GetNumberOfDimensions();
  for (unsigned int d = 3; d < n; ++d)
  {
    if (io->GetDimensions(d) > 1)
    {
      error = "'" + file + "' has more than three dimensions.";
      return nullptr;
    }
  }
  for (unsigned int d = 0; d < n && d < 3; ++d)
    if (io->GetDimensions(d) > static_cast<itk::SizeValueType>(INT_MAX))
    {
      error = "'" + file + "' is " + std::to_string(io->GetDimensions(d)) + " voxels along axis " +
        std::to_string(d) + ", more than this reader indexes.";
      return nullptr;
    }
  for (unsigned int d = 0; d < 3; ++d)
  {
    dims[d] = d < n ? static_cast<int>(io->GetDimensions(d)) : 1;
    spacing[d] = d < n ? io->GetSpacing(d) : 1.0;
    origin[d] = d < n ? io->GetOrigin(d) : 0.0;
  }
  return io;
}
} // namespace

vtkImageStackReader::vtkImageStackReader()
{
  this->SetNumberOfInputPorts(0);
}

void vtkImageStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SliceSpacing: " << this->SliceSpacing << "\n";
  os << indent << "VoxelSize: " << this->VoxelSize[0] << " " << this->VoxelSize[1] << " " << this->VoxelSize[2]
     << "\n";
  os << indent << "SpatialUnit: " << this->SpatialUnit << "\n";
  os << indent << "PointArrayName: " << this->PointArrayName << "\n";
  os << indent << "NumberOfFiles: " << this->Files.size() << "\n";
}

bool vtkImageStackReader::CanReadFile(const char* path)
{
  if (!path)
    return false;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec) || toporoot::isWildcardPattern(path))
    return true;
  const std::string ext = toporoot::fileExtension(path);
  return contains(kSliceExtensions, ext) || contains(kITKVolumeExtensions, ext) ||
    ext == ".vti" || ext == ".vtk";
}

bool vtkImageStackReader::ResolveFiles(std::string& error)
{
  this->Files.clear();
  this->IsStack = false;
  if (this->FileName.empty())
  {
    error = "No file name was given.";
    return false;
  }
  std::error_code ec;
  const bool isDirectory = std::filesystem::is_directory(this->FileName, ec);
  if (isDirectory || toporoot::isWildcardPattern(this->FileName))
  {
    try
    {
      this->Files = toporoot::listSeries(this->FileName, kSliceExtensions);
    }
    catch (const std::exception& e)
    {
      error = e.what();
      return false;
    }
    if (this->Files.empty())
    {
      error = "'" + this->FileName + "' holds no PNG or TIFF slices.";
      return false;
    }
    this->IsStack = true;
    return true;
  }
  if (!std::filesystem::exists(this->FileName, ec))
  {
    error = "File '" + this->FileName + "' does not exist.";
    return false;
  }
  this->Files = { this->FileName };
  // A single 2D file is a stack of one slice.
  this->IsStack = contains(kSliceExtensions, toporoot::fileExtension(this->FileName));
  return true;
}

bool vtkImageStackReader::ReadVTKFile(std::string& error)
{
  const std::string& file = this->Files.front();
  vtkSmartPointer<vtkImageData> image;
  if (!passesOwnChecks(file, error))
    return false;
  if (toporoot::fileExtension(file) == ".vti")
  {
    vtkNew<vtkXMLImageDataReader> reader;
    if (!reader->CanReadFile(file.c_str()))
    {
      error = "'" + file + "' is not a VTK XML image file.";
      return false;
    }
    reader->SetFileName(file.c_str());
    reader->UpdateInformation();
    vtkDataArraySelection* arrays = reader->GetPointDataArraySelection();
    const bool onlyOne = !this->PointArrayName.empty() && arrays->ArrayExists(this->PointArrayName.c_str());
    if (onlyOne)
    {
      arrays->DisableAllArrays();
      arrays->EnableArray(this->PointArrayName.c_str());
    }
    reader->Update();
    image = reader->GetOutput();
    if (onlyOne)
      image->GetPointData()->SetActiveScalars(this->PointArrayName.c_str());
  }
  else if (toporoot::fileExtension(file) == ".vtk")
  {
    vtkNew<vtkStructuredPointsReader> reader;
    reader->SetFileName(file.c_str());
    if (!reader->IsFileStructuredPoints())
    {
      error = "'" + file + "' is not a legacy VTK image (STRUCTURED_POINTS) file.";
      return false;
    }
    reader->Update();
    image = reader->GetOutput();
  }
  else
  {
    // VTK's NRRD reader is the fallback for headers ITK refuses (e.g. "space"
    // together with "spacings", as in VTK's own headsq data). It crashes on
    // some files and misreads others (a 2x2x2 volume as 2 components), so it
    // only gets a 3D scalar volume that our check passed, and what it reads
    // must be what the header declares.
    toporoot::NrrdDeclaration declared;
    const std::string problem = toporoot::checkNrrdHeader(file, declared);
    if (!problem.empty())
    {
      error = problem + ".";
      return false;
    }
    const bool text = declared.encoding == "txt" || declared.encoding == "text" || declared.encoding == "ascii";
    if (declared.sizes.size() != 3 || (declared.elementBytes > 1 && !text && !declared.endian))
    {
      error = "its NRRD header is off the specification";
      return false;
    }
    vtkNew<vtkNrrdReader> reader;
    if (!reader->CanReadFile(file.c_str()))
    {
      error = "'" + file + "' is not a NRRD file.";
      return false;
    }
    reader->SetFileName(file.c_str());
    reader->Update();
    image = reader->GetOutput();
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    int dims[3] = { 0, 0, 0 };
    if (image)
      image->GetDimensions(dims);
    if (!scalars || scalars->GetNumberOfComponents() != 1 || scalars->GetDataTypeSize() != declared.elementBytes ||
      dims[0] != declared.sizes[0] || dims[1] != declared.sizes[1] || dims[2] != declared.sizes[2])
    {
      error = "its NRRD header is off the specification, and VTK's reader reads another image than it declares";
      return false;
    }
  }
  if (!image || image->GetNumberOfPoints() == 0)
  {
    error = "'" + file + "' holds no image data.";
    return false;
  }
  this->VTKImage = image;
  return true;
}

int vtkImageStackReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  std::string error;
  this->VTKImage = nullptr;
  if (!this->ResolveFiles(error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::string ext = toporoot::fileExtension(this->Files.front());
  Header& h = this->Info;
  this->FlipRows = false;
  bool readByVTK = ext == ".vti" || ext == ".vtk";
  this->ReadByVTK = false;
  if (!readByVTK &&
    !readImageInformation(this->Files.front(), h.Dims, h.Spacing, h.Origin, h.VTKType, error))
  {
    // ITK follows the NRRD specification strictly; VTK's reader accepts
    // common deviations (e.g. "space" together with "spacings").
    const bool nrrd = ext == ".nrrd" || ext == ".nhdr";
    std::string vtkError;
    if (!nrrd || !this->ReadVTKFile(vtkError))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    readByVTK = true;
  }
  this->ReadByVTK = readByVTK;
  if (readByVTK)
  {
    if (!this->VTKImage && !this->ReadVTKFile(error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    this->VTKImage->GetDimensions(h.Dims);
    this->VTKImage->GetSpacing(h.Spacing);
    this->VTKImage->GetOrigin(h.Origin);
    vtkDataArray* scalars = this->VTKImage->GetPointData()->GetScalars();
    h.VTKType = scalars ? scalars->GetDataType() : VTK_DOUBLE;
  }
  else
  {
    this->FlipRows = contains(kSliceExtensions, ext);
    if (this->IsStack && h.Dims[2] != 1)
    {
      if (this->Files.size() > 1)
      {
        vtkErrorMacro(<< "'" << this->Files.front() << "' is a 3D image, not a 2D slice.");
        return 0;
      }
      this->IsStack = false; // one multi-page TIFF: a volume
    }
    else if (this->IsStack)
    {
      h.Dims[2] = static_cast<int>(this->Files.size());
      h.Spacing[2] = this->SliceSpacing;
      h.Origin[2] = 0.0;
    }
  }
  this->SpatialUnit.clear();
  const bool nrrd = ext == ".nrrd" || ext == ".nhdr";
  if (nrrd)
  {
    // The header's "space units" (or axis "units") where it gives them;
    // ITK and VTK keep the spacing's numbers as written either way.
    toporoot::NrrdDeclaration declared;
    if (toporoot::checkNrrdHeader(this->Files.front(), declared).empty())
      this->SpatialUnit = declared.spaceUnit.empty() ? "mm" : toporoot::excerpt(declared.spaceUnit, 32);
  }
  else if (readByVTK)
  {
    this->SpatialUnit =
      toporoot::excerpt(vtkTopoRootFieldData::GetString(this->VTKImage->GetFieldData(), "SpatialUnit"), 32);
  }
  else if (!this->IsStack && !contains(kSliceExtensions, ext))
    this->SpatialUnit = "mm"; // ITK's unit (NIfTI's own units are converted to it)
  const double* v = this->VoxelSize;
  if (v[0] != 0 || v[1] != 0 || v[2] != 0)
  {
    if (!(v[0] > 0 && v[1] > 0 && v[2] > 0) || !std::isfinite(v[0] + v[1] + v[2]))
    {
      vtkErrorMacro(<< "VoxelSize is " << v[0] << " " << v[1] << " " << v[2]
                    << "; each of the three must be a finite number above 0 (or all 0 for the file's spacing).");
      return 0;
    }
    std::copy(v, v + 3, h.Spacing);
  }
  if (!readByVTK)
  {
    const std::string memory =
      toporoot::checkImageFitsMemory(h.Dims[0], h.Dims[1], h.Dims[2], vtkAbstractArray::GetDataTypeSize(h.VTKType));
    if (!memory.empty())
    {
      vtkErrorMacro(<< "'" << this->FileName << "': " << memory << ".");
      return 0;
    }
  }
  const int extent[6] = { 0, h.Dims[0] - 1, 0, h.Dims[1] - 1, 0, h.Dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), h.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), h.Origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, h.VTKType, 1);
  return 1;
}

bool vtkImageStackReader::ReadStack(vtkImageData* output, std::string& error)
{
  const Header& h = this->Info;
  output->SetDimensions(h.Dims);
  output->SetSpacing(h.Spacing);
  output->SetOrigin(h.Origin);
  vtkSmartPointer<vtkDataArray> values =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(h.VTKType));
  values->SetName("Intensity");
  const vtkIdType sliceVoxels = static_cast<vtkIdType>(h.Dims[0]) * h.Dims[1];
  values->SetNumberOfTuples(sliceVoxels * h.Dims[2]);
  char* buffer = static_cast<char*>(values->GetVoidPointer(0));
  const vtkIdType sliceBytes = sliceVoxels * values->GetDataTypeSize();

  const size_t fileCount = this->Files.size();
  for (size_t k = 0; k < fileCount; ++k)
  {
    const std::string& file = this->Files[k];
    Header slice;
    itk::ImageIOBase::Pointer io =
      readImageInformation(file, slice.Dims, slice.Spacing, slice.Origin, slice.VTKType, error);
    if (!io)
      return false;
    try
    {
      const bool sameSize = slice.Dims[0] == h.Dims[0] && slice.Dims[1] == h.Dims[1] &&
        (this->IsStack ? slice.Dims[2] == 1 : slice.Dims[2] == h.Dims[2]);
      if (!sameSize || slice.VTKType != h.VTKType)
      {
        std::ostringstream s;
        s << "Slice '" << file << "' is " << slice.Dims[0] << "x" << slice.Dims[1] << " of type "
          << vtkImageScalarTypeNameMacro(slice.VTKType) << " but '" << this->Files.front()
          << "' is " << h.Dims[0] << "x" << h.Dims[1] << " of type "
          << vtkImageScalarTypeNameMacro(h.VTKType) << ": all slices must match.";
        error = s.str();
        return false;
      }
      const unsigned int dims = io->GetNumberOfDimensions();
      itk::ImageIORegion region(dims);
      for (unsigned int d = 0; d < dims; ++d)
      {
        region.SetIndex(d, 0);
        region.SetSize(d, io->GetDimensions(d));
      }
      io->SetIORegion(region);
      char* target = buffer + (this->IsStack ? k * sliceBytes : 0);
      {
        const QuietStandardError quiet;
        io->Read(target);
      }
      if (this->FlipRows)
      {
        const int pages = this->IsStack ? 1 : h.Dims[2];
        for (int page = 0; page < pages; ++page)
          flipRows(target + page * sliceBytes, h.Dims[0] * values->GetDataTypeSize(), h.Dims[1]);
      }
    }
    catch (const itk::ExceptionObject& e)
    {
      error = "Cannot read '" + file + "': " + describe(e);
      return false;
    }
    this->UpdateProgress(static_cast<double>(k + 1) / fileCount);
    if (this->CheckAbort())
      return true;
  }
  vtkTopoRootArrayRange::Store(values);
  output->GetPointData()->SetScalars(values);
  return true;
}

int vtkImageStackReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkImageData* output = vtkImageData::GetData(outputVector);
    if (this->ReadByVTK)
    {
      std::string error;
      if (!this->VTKImage && !this->ReadVTKFile(error)) // the cache went with a released output
      {
        vtkErrorMacro(<< error);
        return 0;
      }
      output->ShallowCopy(this->VTKImage);
      output->SetSpacing(this->Info.Spacing);
      this->AddSpatialUnit(output);
      // An output released after its consumers ran may be filled in place by
      // one of them (vtkHollowStemFill): the cache goes with it, so the scan
      // is held once and a later run reads the file again.
      if (vtkTopoRootRequest::IsReleasedAfterUse(outputVector->GetInformationObject(0)))
        this->VTKImage = nullptr;
      return 1;
    }
    if (this->Files.empty())
    {
      vtkErrorMacro(<< "No image to read: " << (this->FileName.empty() ? "no file name" : this->FileName));
      return 0;
    }
    std::string error;
    if (!this->ReadStack(output, error))
    {
      output->Initialize();
      vtkErrorMacro(<< error);
      return 0;
    }
    this->AddSpatialUnit(output);
    return 1;
  });
}

void vtkImageStackReader::AddSpatialUnit(vtkImageData* output) const
{
  if (!this->SpatialUnit.empty())
    vtkTopoRootFieldData::SetString(output->GetFieldData(), "SpatialUnit", this->SpatialUnit);
}

#include "VolumeFileChecks.h"

#include "Excerpt.h"
#include "FileSeries.h"
#include "InflatedSize.h"
#include "StrictNumbers.h"
#include "TiffFileCheck.h"
#include "XmlNesting.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace toporoot
{
namespace
{
namespace fs = std::filesystem;

double sizeOf(const std::string& path)
{
  std::error_code error;
  const auto size = fs::file_size(path, error);
  return error ? -1.0 : static_cast<double>(size);
}

// A byte or voxel count as text: whole up to 2^63, else in %g form (a
// header may declare 1e31 bytes, which no integer type holds).
std::string countText(double v)
{
  if (v >= 0 && v < 9.2e18)
    return std::to_string(static_cast<long long>(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s)
{
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> words(const std::string& s)
{
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

std::string dimensionsText(const std::vector<double>& dims)
{
  std::ostringstream s;
  for (size_t k = 0; k < dims.size(); ++k)
    s << (k ? "x" : "") << countText(dims[k]);
  return s.str();
}

// A data file named in a header, relative to the header's folder.
std::string beside(const std::string& header, const std::string& name)
{
  const fs::path p(name);
  return p.is_absolute() ? name : (fs::path(header).parent_path() / p).string();
}

// The sizes as whole numbers >= 1 (false on anything else).
bool positiveSizes(const std::vector<std::string>& given, std::vector<double>& sizes)
{
  sizes.clear();
  for (const std::string& w : given)
  {
    int64_t v = 0;
    if (!parseInteger(w, v) || v < 1)
      return false;
    sizes.push_back(static_cast<double>(v));
  }
  return true;
}

bool allFinite(const std::vector<std::string>& given)
{
  for (const std::string& w : given)
  {
    double v = 0;
    if (!parseFiniteDouble(w, v))
      return false;
  }
  return true;
}

std::string sizeMismatch(const std::string& header, const std::string& data, double available, double expected,
  const std::vector<double>& dims, const std::string& type)
{
  std::ostringstream s;
  s << quotedPath(data) << " holds " << countText(std::max(0.0, available)) << " bytes of image data but "
    << (data == header ? "its header" : quotedPath(header)) << " declares " << dimensionsText(dims) << " voxels of "
    << type << " (" << countText(expected) << " bytes)"
    << (available < expected ? ": the file is truncated" : ": the file is larger than declared");
  return s.str();
}

// zlib's deflate expands by at most 1032:1 (258-byte matches coded in about
// 2 bits), so a compressed stream of n bytes holds at most 1032 n bytes.
constexpr double kDeflateExpansion = 1032;

std::string beyondDeflate(const std::string& header, const std::string& data, double stored, double expected,
  const std::vector<double>& dims, const std::string& type)
{
  std::ostringstream s;
  s << (data == header ? quotedPath(header) + " holds " : quotedPath(data) + " (named by " + quotedPath(header) + ") holds ")
    << countText(std::max(0.0, stored)) << " compressed bytes, which zlib cannot expand to the "
    << dimensionsText(dims) << " voxels of " << type << " (" << countText(expected)
    << " bytes) declared: the file is truncated or its header is wrong";
  return s.str();
}

// What an inflated stream holds against what its header declares: "" when
// they agree (or the stream may hold more, `atLeast`).
std::string inflatedMismatch(const std::string& header, const std::string& data, double offset, double stored,
  double expected, bool atLeast, const std::vector<double>& dims, const std::string& type)
{
  const InflatedSize z = inflatedSize(data, offset, stored, expected);
  if (z.bytes >= expected && (atLeast || (z.bytes == expected && z.complete)))
    return "";
  std::ostringstream s;
  s << quotedPath(data) << " inflates to " << (z.bytes > expected ? "more than " : "")
    << countText(std::min(z.bytes, expected)) << " bytes of image data but "
    << (data == header ? "its header" : quotedPath(header)) << " declares " << dimensionsText(dims) << " voxels of "
    << type << " (" << countText(expected) << " bytes)";
  if (z.bytes > expected)
    s << ": the file is larger than declared";
  else
    s << ": the file is truncated" << (z.problem.empty() ? "" : " (zlib: " + excerpt(z.problem, 60) + ")");
  return s.str();
}

double product(const std::vector<double>& v)
{
  double p = 1;
  for (double x : v)
    p *= x;
  return p;
}

std::string memoryOrEmpty(const std::vector<double>& dims, double bytesPerVoxel)
{
  std::vector<double> d = dims;
  while (d.size() < 3)
    d.push_back(1);
  // Dimensions past the third must be 1 to be read at all; count them in.
  for (size_t k = 3; k < d.size(); ++k)
    d[2] *= d[k];
  return checkImageFitsMemory(d[0], d[1], d[2], bytesPerVoxel);
}
} // namespace

double physicalMemoryBytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0)
    return static_cast<double>(pages) * static_cast<double>(page);
#endif
  return 0;
}

std::string checkImageFitsMemory(double nx, double ny, double nz, double bytesPerVoxel)
{
  const double voxels = nx * ny * nz, bytes = voxels * bytesPerVoxel, memory = physicalMemoryBytes();
  // The image and one working copy of it must fit: every step makes one.
  if (memory <= 0 || 2 * bytes <= memory)
    return "";
  std::ostringstream s;
  s.precision(3);
  s << "not enough memory for a " << countText(nx) << "x" << countText(ny) << "x" << countText(nz) << " image (" << voxels << " voxels, about " << bytes / 1e9
    << " GB, twice that to analyse it; this machine has " << memory / 1e9 << " GB)";
  return s.str();
}

// A MetaImage file series ("ElementDataFile = slice%03d.raw 1 40 1"): one
// file per slice along the last axis. MetaIO read a malformed pattern, or a
// series with a file missing, as an image of whatever memory held.
std::string metaImageSeriesProblem(const std::string& path, const std::string& dataFile,
  const std::vector<double>& dims, double voxelBytes, const std::string& type)
{
  const std::vector<std::string> w = words(dataFile);
  int64_t first = 0, last = 0, step = 0;
  if (w.size() != 4 || !parseInteger(w[1], first) || !parseInteger(w[2], last) || !parseInteger(w[3], step) ||
    step < 1 || last < first)
    return quotedPath(path) + " has the file series '" + excerpt(dataFile, 60) +
      "'; a series is 'pattern first last step' with first <= last and step >= 1";
  // One conversion, %d with an optional zero flag and width: nothing else
  // of the file's text is used as a format.
  const std::string& pattern = w[0];
  const size_t at = pattern.find('%');
  size_t k = at + 1;
  const bool zero = k < pattern.size() && pattern[k] == '0';
  k += zero ? 1 : 0;
  size_t width = 0;
  while (k < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[k])) && width < 20)
    width = width * 10 + static_cast<size_t>(pattern[k++] - '0');
  if (k >= pattern.size() || pattern[k] != 'd' || pattern.find('%', k) != std::string::npos)
    return quotedPath(path) + " has the file series pattern '" + excerpt(pattern) + "', which is not one %d";
  const double count = double((last - first) / step + 1);
  if (count != dims.back())
    return quotedPath(path) + " names " + countText(count) + " files in its series for " + countText(dims.back()) +
      " slices";
  const double sliceBytes = product(dims) / dims.back() * voxelBytes;
  for (int64_t i = first; i <= last; i += step)
  {
    std::string number = std::to_string(i);
    if (number.size() < width)
      number.insert(0, width - number.size(), zero ? '0' : ' ');
    const std::string file = beside(path, pattern.substr(0, at) + number + pattern.substr(k + 1));
    const double size = sizeOf(file);
    if (size < 0)
      return "the file " + quotedPath(file) + " of the series of " + quotedPath(path) + " cannot be read";
    if (size < sliceBytes)
      return sizeMismatch(path, file, size, sliceBytes, std::vector<double>(dims.begin(), dims.end() - 1), type);
  }
  return "";
}

std::string checkMetaImageHeader(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "cannot open " + quotedPath(path);
  int64_t ndims = -1, channels = 1, headerSize = 0, compressedSize = -1;
  std::vector<double> dims;
  std::string type, dataFile;
  bool compressed = false, binary = true, sawDimSize = false;
  double dataOffset = 0;
  std::set<std::string> seenKeys;
  std::string line;
  for (int count = 0; std::getline(in, line); ++count)
  {
    if (count > 10000)
      return quotedPath(path) + " has no ElementDataFile line in its first 10000 lines: it is not a MetaImage header";
    const size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      if (trim(line).empty())
        continue;
      return quotedPath(path) + " has a header line without '=' ('" + excerpt(trim(line), 60) +
        "'): it is not a MetaImage header";
    }
    const std::string key = lower(trim(line.substr(0, eq)));
    const std::string value = trim(line.substr(eq + 1));
    const std::vector<std::string> w = words(value);
    // MetaIO reads a field's first line, our check would read its last, and
    // MetaIO prints its own complaints: a header is plain text, each field once.
    for (char c : key == "elementdatafile" ? std::string() : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || static_cast<unsigned char>(c) >= 0x7f)
        return quotedPath(path) + " has a header line that is not plain text ('" + excerpt(line, 60) + "')";
    if (!seenKeys.insert(key).second)
      return quotedPath(path) + " has " + excerpt(trim(line.substr(0, eq))) + " twice in its header";
    if (key == "ndims")
    {
      if (!parseInteger(value, ndims) || ndims < 1 || ndims > 16)
        return quotedPath(path) + " has NDims = " + excerpt(value, 40) + "; a MetaImage has 1 to 16 dimensions";
    }
    else if (key == "dimsize")
    {
      sawDimSize = true;
      if (!positiveSizes(w, dims))
        return quotedPath(path) + " has DimSize = " + excerpt(value, 60) + "; sizes are whole numbers of at least 1";
    }
    else if (key == "elementtype")
      type = value;
    else if (key == "elementnumberofchannels")
    {
      if (!parseInteger(value, channels) || channels < 1 || channels > 1024)
        return quotedPath(path) + " has ElementNumberOfChannels = " + excerpt(value, 40);
    }
    else if (key == "compresseddata")
      compressed = lower(value) == "true";
    else if (key == "compresseddatasize")
    {
      if (!parseInteger(value, compressedSize) || compressedSize < 0)
        return quotedPath(path) + " has CompressedDataSize = " + excerpt(value, 40);
    }
    else if (key == "binarydata")
      binary = lower(value) != "false";
    else if (key == "headersize")
    {
      if (!parseInteger(value, headerSize) || headerSize < -1)
        return quotedPath(path) + " has HeaderSize = " + excerpt(value, 40);
    }
    else if (key == "elementspacing" || key == "elementsize")
    {
      for (const std::string& x : w)
      {
        double v = 0;
        if (!parseFiniteDouble(x, v) || !(v > 0))
          return quotedPath(path) + " has " + excerpt(trim(line.substr(0, eq))) + " = " + excerpt(value, 60) +
            "; spacings are finite numbers above 0";
      }
    }
    else if (key == "offset" || key == "position" || key == "origin" || key == "transformmatrix" ||
      key == "rotation" || key == "orientation" || key == "centerofrotation")
    {
      if (!allFinite(w))
        return quotedPath(path) + " has " + excerpt(trim(line.substr(0, eq))) + " = " + excerpt(value, 60) +
          ", which is not a list of finite numbers";
    }
    else if (key == "elementdatafile")
    {
      dataFile = value;
      dataOffset = static_cast<double>(in.tellg());
      break;
    }
  }
  if (dataFile.empty())
    return quotedPath(path) + " has no ElementDataFile line: it is not a complete MetaImage header";
  if (ndims < 1)
    return quotedPath(path) + " has no NDims line";
  if (!sawDimSize || static_cast<int64_t>(dims.size()) != ndims)
    return quotedPath(path) + " has " + std::to_string(dims.size()) + " sizes in DimSize for NDims = " +
      std::to_string(ndims);
  static const std::array<std::pair<const char*, int>, 12> kSizes = { { { "MET_UCHAR", 1 }, { "MET_CHAR", 1 },
    { "MET_USHORT", 2 }, { "MET_SHORT", 2 }, { "MET_UINT", 4 }, { "MET_INT", 4 }, { "MET_ULONG", 8 },
    { "MET_LONG", 8 }, { "MET_ULONG_LONG", 8 }, { "MET_LONG_LONG", 8 }, { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 } } };
  int elementBytes = 0;
  for (const auto& [name, bytes] : kSizes)
    if (type == name)
      elementBytes = bytes;
  if (elementBytes == 0)
    return quotedPath(path) + (type.empty() ? std::string(" has no ElementType")
                                       : " has ElementType " + excerpt(type) + ", not a MetaImage scalar type");
  const double voxelBytes = double(elementBytes) * double(channels);
  if (const std::string memory = memoryOrEmpty(dims, voxelBytes); !memory.empty())
    return quotedPath(path) + ": " + memory;
  const std::string lowered = lower(dataFile);
  if (binary && !compressed && dataFile.find('%') != std::string::npos)
    return metaImageSeriesProblem(path, dataFile, dims, voxelBytes, type);
  if (!binary || lowered.rfind("list", 0) == 0)
    return ""; // text, or a list of files: ITK's to check
  const bool local = lowered == "local";
  const std::string data = local ? path : beside(path, dataFile);
  const double size = sizeOf(data);
  if (size < 0)
    return "the data file " + quotedPath(data) + " named by " + quotedPath(path) + " cannot be read";
  const double expected = product(dims) * voxelBytes;
  const double offset = local ? dataOffset : (headerSize > 0 ? double(headerSize) : 0.0);
  const double available = size - offset;
  // Compressed: ITK allocates the declared image before it inflates, and
  // leaves what the stream does not fill as zeros.
  if (compressed)
  {
    if (expected > kDeflateExpansion * std::max(0.0, available) + 1024)
      return beyondDeflate(path, data, available, expected, dims, type);
    const double stored = compressedSize >= 0 ? std::min(double(compressedSize), available) : available;
    return inflatedMismatch(path, data, offset, stored, expected, false, dims, type);
  }
  // HeaderSize = -1 reads the data from the file's end: it only has to hold it.
  const bool fromEnd = !local && headerSize == -1;
  if (available < expected || (!fromEnd && available > expected + (local ? 2 : 0)))
    return sizeMismatch(path, data, available, expected, dims, type);
  return "";
}

std::string checkNiftiHeader(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "cannot open " + quotedPath(path);
  std::array<unsigned char, 348> h{};
  in.read(reinterpret_cast<char*>(h.data()), h.size());
  std::streamsize got = in.gcount();
  if (got < 4)
    return quotedPath(path) + " is too short to be a NIfTI file";
  // .nii.gz: the header is the first inflated bytes.
  const bool gzip = h[0] == 0x1f && h[1] == 0x8b;
  if (gzip)
  {
    const InflatedSize z = inflatedSize(path, 0, -1, 1e300, h.size());
    if (z.head.size() < 4)
      return quotedPath(path) + " is a gzip file without a NIfTI header inside" +
        (z.problem.empty() ? std::string() : " (zlib: " + excerpt(z.problem, 60) + ")");
    h.fill(0);
    std::copy(z.head.begin(), z.head.end(), h.begin());
    got = static_cast<std::streamsize>(z.head.size());
  }
  int32_t sizeofHeader = 0;
  std::memcpy(&sizeofHeader, h.data(), 4);
  const bool swapped = sizeofHeader != 348 && sizeofHeader != 540;
  auto swap = [&](unsigned char* p, size_t n) {
    if (swapped)
      std::reverse(p, p + n);
  };
  if (swapped)
  {
    swap(reinterpret_cast<unsigned char*>(&sizeofHeader), 4);
    if (sizeofHeader != 348 && sizeofHeader != 540)
      return quotedPath(path) + " is not a NIfTI file (its header size field is neither 348 nor 540)";
  }
  if (sizeofHeader == 540)
    return ""; // NIfTI-2: ITK's to check
  if (got < 348)
    return quotedPath(path) + " ends inside its NIfTI header (" + std::to_string(got) + " of 348 bytes)";
  auto i16 = [&](size_t at) {
    unsigned char b[2] = { h[at], h[at + 1] };
    swap(b, 2);
    int16_t v;
    std::memcpy(&v, b, 2);
    return v;
  };
  auto f32 = [&](size_t at) {
    unsigned char b[4] = { h[at], h[at + 1], h[at + 2], h[at + 3] };
    swap(b, 4);
    float v;
    std::memcpy(&v, b, 4);
    return static_cast<double>(v);
  };
  const int16_t ndim = i16(40);
  if (ndim < 1 || ndim > 7)
    return quotedPath(path) + " declares " + std::to_string(ndim) + " dimensions; a NIfTI image has 1 to 7";
  std::vector<double> dims;
  for (int k = 1; k <= ndim; ++k)
  {
    const int16_t d = i16(40 + 2 * k);
    if (d < 1)
      return quotedPath(path) + " declares size " + std::to_string(d) + " along dimension " + std::to_string(k);
    dims.push_back(d);
  }
  const int16_t bitpix = i16(72);
  if (bitpix <= 0 || bitpix % 8 != 0 || bitpix > 256)
    return quotedPath(path) + " declares " + std::to_string(bitpix) + " bits per voxel";
  // The data type codes of NIfTI-1 with their sizes; the NIfTI library
  // prints its own error to the terminal on any other.
  static const std::array<std::pair<int16_t, int16_t>, 16> kDataTypes = { { { 2, 8 }, { 4, 16 }, { 8, 32 },
    { 16, 32 }, { 32, 64 }, { 64, 64 }, { 128, 24 }, { 256, 8 }, { 512, 16 }, { 768, 32 }, { 1024, 64 },
    { 1280, 64 }, { 1536, 128 }, { 1792, 128 }, { 2048, 256 }, { 2304, 32 } } };
  const int16_t datatype = i16(70);
  bool knownType = false;
  for (const auto& [code, bits] : kDataTypes)
    knownType = knownType || (code == datatype && bits == bitpix);
  if (!knownType)
    return quotedPath(path) + " declares data type " + std::to_string(datatype) + " with " + std::to_string(bitpix) +
      " bits per voxel, which is no NIfTI-1 type";
  for (int k = 1; k <= ndim; ++k)
    if (!std::isfinite(f32(76 + 4 * k)))
      return quotedPath(path) + " has a non-finite voxel spacing (pixdim[" + std::to_string(k) + "])";
  // scl_slope, scl_inter, the quaternion, its offsets and the sform rows.
  for (size_t at : { 112u, 116u })
    if (!std::isfinite(f32(at)))
      return quotedPath(path) + " has a non-finite intensity scaling";
  for (size_t at = 256; at < 344; at += 4)
    if (!std::isfinite(f32(at)))
      return quotedPath(path) + " has a non-finite orientation (qform or sform)";
  const double voxOffset = f32(108);
  if (!std::isfinite(voxOffset) || voxOffset < 0)
    return quotedPath(path) + " has a data offset (vox_offset) that is not a number of at least 0";
  if (const std::string memory = memoryOrEmpty(dims, bitpix / 8.0); !memory.empty())
    return quotedPath(path) + ": " + memory;
  const std::string magic(reinterpret_cast<const char*>(h.data()) + 344, 3);
  std::string data = path;
  const double expected = product(dims) * (bitpix / 8.0);
  if (gzip)
  {
    if (magic != "n+1")
      return ""; // a gzipped header of a pair, or Analyze 7.5: ITK's to check
    const double needed = std::floor(voxOffset) + expected;
    if (needed > kDeflateExpansion * sizeOf(path) + 1024)
      return beyondDeflate(path, path, sizeOf(path), needed, dims, std::to_string(bitpix) + "-bit values");
    return inflatedMismatch(path, path, 0, -1, needed, true, dims, std::to_string(bitpix) + "-bit values");
  }
  if (magic == "ni1")
  {
    data = fs::path(path).replace_extension(".img").string();
    if (sizeOf(data) < 0)
      return "the data file " + quotedPath(data) + " of the NIfTI header " + quotedPath(path) + " cannot be read";
  }
  else if (magic != "n+1")
  {
    // Analyze 7.5 (no NIfTI magic): its data is the .img beside a .hdr. A
    // .nii without the magic was read as 122 M voxels from 799 bytes.
    if (lower(fs::path(path).extension().string()) != ".hdr")
      return quotedPath(path) + " has no NIfTI-1 magic ('n+1' in a .nii file; an Analyze header is a .hdr beside its .img)";
    data = fs::path(path).replace_extension(".img").string();
    if (sizeOf(data) < 0)
      return "the data file " + quotedPath(data) + " of the Analyze header " + quotedPath(path) + " cannot be read";
  }
  const double available = sizeOf(data) - std::floor(voxOffset);
  if (available < expected)
    return sizeMismatch(path, data, available, expected, dims, std::to_string(bitpix) + "-bit values");
  return "";
}

namespace
{
// The quoted strings of a NRRD field ("mm" "mm" "mm"); false for text that
// is not a list of them.
bool quotedStrings(const std::string& value, std::vector<std::string>& out)
{
  out.clear();
  size_t k = 0;
  while (true)
  {
    while (k < value.size() && (value[k] == ' ' || value[k] == '\t'))
      ++k;
    if (k == value.size())
      return true;
    if (value[k] != '"')
      return false;
    const size_t end = value.find('"', k + 1);
    if (end == std::string::npos)
      return false;
    out.push_back(value.substr(k + 1, end - k - 1));
    k = end + 1;
  }
}

// One unit name for the spatial axes: their units, the empty ("???" or "")
// ones left out. Microns have several spellings.
std::string commonUnit(const std::vector<std::string>& units, std::string& unit)
{
  unit.clear();
  for (std::string u : units)
  {
    u = lower(trim(u));
    if (u.empty() || u == "???" || u == "none")
      continue;
    if (u == "micron" || u == "microns" || u == "micrometer" || u == "micrometers" || u == "\xc2\xb5m" ||
      u == "\xb5m" || u == "\xce\xbcm")
      u = "um";
    else if (u == "millimeter" || u == "millimeters" || u == "millimetre" || u == "millimetres")
      u = "mm";
    else if (u == "centimeter" || u == "centimeters" || u == "centimetre" || u == "centimetres")
      u = "cm";
    if (!unit.empty() && u != unit)
      return "axes in different units (" + excerpt(unit, 20) + " and " + excerpt(u, 20) +
        "): TopoRoot needs one unit for all three";
    unit = u;
  }
  return "";
}
} // namespace

std::string checkNrrdHeader(const std::string& path)
{
  NrrdDeclaration declared;
  return checkNrrdHeader(path, declared);
}

std::string checkNrrdHeader(const std::string& path, NrrdDeclaration& declared)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "cannot open " + quotedPath(path);
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0 || line.size() < 8 ||
    !std::isdigit(static_cast<unsigned char>(line[7])))
    return quotedPath(path) + " does not start with a NRRD magic line (NRRD0001 to NRRD0005)";
  int64_t dimension = -1, byteSkip = 0, lineSkip = 0;
  std::vector<std::string> sizeWords;
  std::string type, encoding, dataFile, unitsFrom;
  declared.spaceUnit.clear();
  bool ended = false, endian = false;
  for (int count = 0; std::getline(in, line); ++count)
  {
    if (count > 10000)
      return quotedPath(path) + " has no end to its NRRD header in 10000 lines";
    // A last line without its newline is read, but ends no header.
    const bool last = in.eof();
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty())
    {
      ended = !last;
      break;
    }
    // A NRRD header is text: VTK's reader hung on a NUL inside "spacings".
    for (char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        return quotedPath(path) + " has a control character in its NRRD header ('" + excerpt(line, 60) + "')";
    if (line[0] == '#')
    {
      if (last)
        break;
      continue;
    }
    const size_t colon = line.find(':');
    if (colon == std::string::npos)
      return quotedPath(path) + " has a NRRD header line without a field name ('" + excerpt(line, 60) + "')";
    if (colon + 1 < line.size() && line[colon + 1] == '=')
    {
      if (last)
        break;
      continue; // a key/value pair
    }
    const std::string key = lower(trim(line.substr(0, colon)));
    const std::string value = trim(line.substr(colon + 1));
    if (key == "dimension")
    {
      if (!parseInteger(value, dimension) || dimension < 1 || dimension > 16)
        return quotedPath(path) + " has dimension " + excerpt(value, 40) + "; a NRRD has 1 to 16";
    }
    else if (key == "sizes")
      sizeWords = words(value);
    else if (key == "type")
      type = lower(value);
    else if (key == "encoding")
      encoding = lower(value);
    else if (key == "data file" || key == "datafile")
      dataFile = value;
    else if (key == "endian")
      endian = true;
    else if (key == "spacings" || key == "thicknesses" || key == "axis mins" || key == "axismins" ||
      key == "axis maxs" || key == "axismaxs")
    {
      // One number per axis; "nan" marks a non-spatial axis.
      for (const std::string& w : words(value))
      {
        double v = 0;
        if (lower(w) != "nan" && !parseFiniteDouble(w, v))
          return quotedPath(path) + " has " + key + " '" + excerpt(value, 60) + "', which is not a list of numbers";
      }
    }
    else if (key == "space units" || key == "units")
    {
      std::vector<std::string> units;
      if (!quotedStrings(value, units))
        return quotedPath(path) + " has " + key + " '" + excerpt(value, 60) + "', which is not a list of quoted names";
      // "units" are per axis, non-spatial ones too; "space units" win.
      if (key == "space units" || unitsFrom.empty())
      {
        const std::string problem = commonUnit(units, declared.spaceUnit);
        if (!problem.empty())
          return quotedPath(path) + " has " + problem;
        unitsFrom = key;
      }
    }
    else if (key == "byte skip" || key == "byteskip")
    {
      if (!parseInteger(value, byteSkip) || byteSkip < -1)
        return quotedPath(path) + " has byte skip " + excerpt(value, 40);
    }
    else if (key == "line skip" || key == "lineskip")
    {
      if (!parseInteger(value, lineSkip) || lineSkip < 0)
        return quotedPath(path) + " has line skip " + excerpt(value, 40);
    }
    else
    {
      // The NRRD format's fields; VTK's reader misreads a file around any
      // other (a damaged "spacings" gave an image of 8 components).
      static const std::vector<std::string> kFields = { "content", "min", "max", "oldmin", "old min",
        "oldmax", "old max", "centers", "centerings", "labels", "kinds", "space", "space dimension", "space directions",
        "space origin", "measurement frame", "sample units", "sampleunits", "number", "block size",
        "blocksize" };
      if (std::find(kFields.begin(), kFields.end(), key) == kFields.end())
        return quotedPath(path) + " has an unknown NRRD field '" + excerpt(key) + "'";
    }
    if (last)
      break;
  }
  if (!ended && dataFile.empty())
    return quotedPath(path) + " ends inside its NRRD header (no blank line before the data, and no data file)";
  if (dimension < 1)
    return quotedPath(path) + " has no dimension field";
  std::vector<double> dims;
  if (!positiveSizes(sizeWords, dims) || static_cast<int64_t>(dims.size()) != dimension)
    return quotedPath(path) + " has sizes that are not " + std::to_string(dimension) + " whole numbers of at least 1";
  static const std::vector<std::pair<std::vector<std::string>, int>> kTypes = {
    { { "signed char", "int8", "int8_t", "uchar", "unsigned char", "uint8", "uint8_t" }, 1 },
    { { "short", "short int", "signed short", "signed short int", "int16", "int16_t", "ushort", "unsigned short",
        "unsigned short int", "uint16", "uint16_t" },
      2 },
    { { "int", "signed int", "int32", "int32_t", "uint", "unsigned int", "uint32", "uint32_t", "float" }, 4 },
    { { "longlong", "long long", "long long int", "signed long long", "signed long long int", "int64", "int64_t",
        "ulonglong", "unsigned long long", "unsigned long long int", "uint64", "uint64_t", "double" },
      8 },
  };
  int elementBytes = 0;
  for (const auto& [names, bytes] : kTypes)
    if (std::find(names.begin(), names.end(), type) != names.end())
      elementBytes = bytes;
  if (elementBytes == 0)
    return quotedPath(path) + " has type '" + excerpt(type, 40) + "', not a NRRD scalar type this reader takes";
  static const std::vector<std::string> kEncodings = { "raw", "txt", "text", "ascii", "hex", "gz", "gzip", "bz2",
    "bzip2" };
  if (std::find(kEncodings.begin(), kEncodings.end(), encoding) == kEncodings.end())
    return quotedPath(path) + " has encoding '" + excerpt(encoding, 40) + "', not a NRRD encoding";
  if (const std::string memory = memoryOrEmpty(dims, elementBytes); !memory.empty())
    return quotedPath(path) + ": " + memory;
  declared.sizes.clear();
  for (double d : dims)
    declared.sizes.push_back(static_cast<int64_t>(d));
  declared.elementBytes = elementBytes;
  declared.encoding = encoding;
  declared.endian = endian;
  const std::string lowered = lower(dataFile);
  const bool gzip = encoding == "gz" || encoding == "gzip";
  if ((encoding != "raw" && !gzip) || lineSkip > 0 || lowered.rfind("list", 0) == 0 ||
    dataFile.find('%') != std::string::npos || words(dataFile).size() > 1)
    return ""; // text, bzip2, skipped lines or several data files: ITK's to check
  const std::string data = dataFile.empty() ? path : beside(path, dataFile);
  const double size = sizeOf(data);
  if (size < 0)
    return "the data file " + quotedPath(data) + " named by " + quotedPath(path) + " cannot be read";
  const double offset = dataFile.empty() ? static_cast<double>(in.tellg()) : 0.0;
  const double expected = product(dims) * elementBytes;
  if (gzip)
  {
    // A byte skip of gzipped data skips inflated bytes.
    const double needed = expected + (byteSkip > 0 ? double(byteSkip) : 0.0);
    if (needed > kDeflateExpansion * (size - offset) + 1024)
      return beyondDeflate(path, data, size - offset, needed, dims, type);
    return inflatedMismatch(path, data, offset, -1, needed, true, dims, type);
  }
  const double available = size - offset - (byteSkip > 0 ? double(byteSkip) : 0.0);
  if (available < expected)
    return sizeMismatch(path, data, available, expected, dims, type);
  return "";
}

std::string checkPngFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "cannot open " + quotedPath(path);
  static const unsigned char kSignature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  unsigned char signature[8] = {};
  in.read(reinterpret_cast<char*>(signature), 8);
  if (in.gcount() < 8 || std::memcmp(signature, kSignature, 8) != 0)
    return quotedPath(path) + " is not a PNG file (its signature is wrong)";
  static const std::array<uint32_t, 256> kCrc = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n)
    {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  const double fileBytes = sizeOf(path);
  auto be32 = [](const unsigned char* p) {
    return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
  };
  std::vector<unsigned char> data;
  bool first = true, sawData = false;
  double at = 8;
  for (int chunk = 0;; ++chunk)
  {
    unsigned char head[8];
    in.read(reinterpret_cast<char*>(head), 8);
    if (in.gcount() < 8)
      return quotedPath(path) + " is cut short: it ends before its IEND chunk";
    const uint32_t length = be32(head);
    const std::string kind(reinterpret_cast<const char*>(head) + 4, 4);
    if (length > 0x7fffffffu || at + 12 + double(length) > fileBytes)
      return quotedPath(path) + " is cut short: chunk " + std::to_string(chunk) + " declares " +
        std::to_string(length) + " bytes the file does not hold";
    for (char c : kind)
      if (!std::isalpha(static_cast<unsigned char>(c)))
        return quotedPath(path) + " has a chunk whose type is not four letters: it is damaged";
    data.resize(length + 4);
    std::memcpy(data.data(), head + 4, 4);
    in.read(reinterpret_cast<char*>(data.data()) + 4, length);
    unsigned char crcBytes[4];
    in.read(reinterpret_cast<char*>(crcBytes), 4);
    if (!in)
      return quotedPath(path) + " is cut short inside its " + kind + " chunk";
    uint32_t crc = 0xffffffffu;
    for (unsigned char b : data)
      crc = kCrc[(crc ^ b) & 0xff] ^ (crc >> 8);
    if ((crc ^ 0xffffffffu) != be32(crcBytes))
      return quotedPath(path) + " has a damaged " + kind + " chunk (its CRC does not match)";
    at += 12 + double(length);
    if (first)
    {
      if (kind != "IHDR" || length != 13)
        return quotedPath(path) + " does not start with an IHDR chunk";
      const uint32_t width = be32(data.data() + 4), height = be32(data.data() + 8);
      const int depth = data[12], colour = data[13];
      if (width == 0 || height == 0 || width > 1000000 || height > 1000000)
        return quotedPath(path) + " declares a " + std::to_string(width) + "x" + std::to_string(height) +
          " image; PNG slices of 1 to 1000000 pixels a side are read";
      const bool depthOk = (colour == 0 && (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)) ||
        (colour == 3 && (depth == 1 || depth == 2 || depth == 4 || depth == 8)) ||
        ((colour == 2 || colour == 4 || colour == 6) && (depth == 8 || depth == 16));
      if (!depthOk || data[14] != 0 || data[15] != 0 || data[16] > 1)
        return quotedPath(path) + " has an IHDR chunk with an invalid bit depth, colour type, compression, filter "
                              "or interlace method";
      first = false;
    }
    sawData = sawData || kind == "IDAT";
    if (kind == "IEND")
      return sawData ? "" : quotedPath(path) + " has no image data (IDAT chunk)";
  }
}

namespace
{
// A start tag of a VTK XML file, its attributes read from their text.
struct XmlTag
{
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  int64_t end = 0; // where its content starts
  const std::string* attribute(const std::string& key) const
  {
    for (const auto& [k, v] : this->attributes)
      if (k == key)
        return &v;
    return nullptr;
  }
};

// The attributes key="value" (or 'value') of a start tag's text; reading
// stops at the first that is not one.
std::vector<std::pair<std::string, std::string>> attributesOf(const std::string& text)
{
  std::vector<std::pair<std::string, std::string>> out;
  auto blank = [&](size_t i) { return std::isspace(static_cast<unsigned char>(text[i])) != 0; };
  size_t i = 0;
  while (i < text.size())
  {
    while (i < text.size() && (blank(i) || text[i] == '/'))
      ++i;
    std::string key;
    while (i < text.size() && text[i] != '=' && !blank(i))
      key.push_back(text[i++]);
    while (i < text.size() && blank(i))
      ++i;
    if (i >= text.size() || text[i] != '=')
      break;
    ++i;
    while (i < text.size() && blank(i))
      ++i;
    if (i >= text.size() || (text[i] != '"' && text[i] != '\''))
      break;
    const char q = text[i++];
    const size_t end = text.find(q, i);
    if (end == std::string::npos)
      break;
    out.emplace_back(key, text.substr(i, end - i));
    i = end + 1;
  }
  return out;
}

// The start tags of a VTK XML file up to <AppendedData> (scanXmlNesting);
// false with `problem` set on an unreadable, too deep or oversized file.
bool vtkXmlTags(const std::string& path, std::vector<XmlTag>& tags, std::string& problem)
{
  const XmlNesting n = scanXmlNesting(path, 65, [&](const XmlStartTag& t) {
    tags.push_back({ t.name, attributesOf(t.attributes), t.end });
    return true;
  });
  if (!n.readable)
    problem = "cannot open " + quotedPath(path);
  else if (n.oversizedTag)
    problem = quotedPath(path) + " has a tag longer than 64 MB: it is not a VTK XML file";
  else if (n.exceeded)
    problem = quotedPath(path) + " nests its XML elements more than 64 deep; a VTK file does not";
  return problem.empty();
}
} // namespace

uint64_t littleEndian(const std::vector<unsigned char>& bytes, size_t at, size_t width)
{
  uint64_t v = 0;
  for (size_t k = 0; k < width && at + k < bytes.size(); ++k)
    v |= uint64_t(bytes[at + k]) << (8 * k);
  return v;
}

// The content of an inline binary array as VTK's reader decodes it: base64,
// in one or two segments (a compressed array's header is encoded apart).
struct InlineBinary
{
  std::vector<unsigned char> head; // the first decoded bytes (its header)
  double bytes = 0;                // all decoded bytes
  double nulsAfter = 0;            // NUL bytes after the first `skip` (strings)
  bool clean = true;               // only base64 characters and whitespace
};

// Keeps the first `keep` decoded bytes; with `blockCountWidth` (a compressed
// array), the block count is the first field, and the whole header it sizes
// is kept, in the same pass.
InlineBinary readInlineBinary(
  const std::string& path, int64_t from, size_t keep, size_t skip, size_t blockCountWidth = 0)
{
  InlineBinary r;
  std::ifstream in(path, std::ios::binary);
  in.seekg(from);
  auto value = [](int c) -> int {
    if (c >= 'A' && c <= 'Z')
      return c - 'A';
    if (c >= 'a' && c <= 'z')
      return c - 'a' + 26;
    if (c >= '0' && c <= '9')
      return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  uint32_t quantum = 0;
  int filled = 0;
  auto emit = [&](unsigned char byte) {
    if (r.head.size() < keep)
    {
      r.head.push_back(byte);
      if (blockCountWidth > 0 && r.head.size() == blockCountWidth)
      {
        const double blocks = static_cast<double>(littleEndian(r.head, 0, blockCountWidth));
        keep = static_cast<size_t>(std::min(64e6 + 1, static_cast<double>(blockCountWidth) * (3 + blocks)));
      }
    }
    if (r.bytes >= static_cast<double>(skip) && byte == 0)
      r.nulsAfter += 1;
    r.bytes += 1;
  };
  std::streambuf* b = in.rdbuf();
  for (int c = b->sbumpc(); c != std::char_traits<char>::eof() && c != '<'; c = b->sbumpc())
  {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
      continue;
    if (c == '=')
    {
      // The end of a segment: what its last quantum holds.
      if (filled == 2)
        emit(static_cast<unsigned char>(quantum >> 4));
      else if (filled == 3)
      {
        emit(static_cast<unsigned char>(quantum >> 10));
        emit(static_cast<unsigned char>(quantum >> 2));
      }
      quantum = 0;
      filled = 0;
      continue;
    }
    const int v = value(c);
    if (v < 0)
    {
      r.clean = false;
      break;
    }
    quantum = (quantum << 6) | static_cast<uint32_t>(v);
    if (++filled == 4)
    {
      emit(static_cast<unsigned char>(quantum >> 16));
      emit(static_cast<unsigned char>(quantum >> 8));
      emit(static_cast<unsigned char>(quantum));
      quantum = 0;
      filled = 0;
    }
  }
  return r;
}

// "" when an inline binary array holds what its header says (VTK's reader
// segfaulted on a String array whose header promised more bytes than there
// were, and read a short numeric one as if whole).
std::string inlineBinaryProblem(const std::string& path, const XmlTag& tag, const std::string& shown,
  bool compressed, size_t headerBytes, double neededBytes, bool strings, double stringsNeeded)
{
  const std::string where = quotedPath(path) + " has a binary data array" + shown;
  if (!compressed)
  {
    const InlineBinary r = readInlineBinary(path, tag.end, headerBytes, headerBytes);
    if (!r.clean || r.bytes < static_cast<double>(headerBytes))
      return where + " that is not base64 data with its size first";
    const double declared = static_cast<double>(littleEndian(r.head, 0, headerBytes));
    if (r.bytes - static_cast<double>(headerBytes) < declared)
      return where + " of " + countText(declared) + " bytes that holds " +
        countText(r.bytes - static_cast<double>(headerBytes)) + ": the file is truncated";
    if (declared < neededBytes)
      return where + " of " + countText(declared) + " bytes for " + countText(neededBytes) + " bytes of values";
    if (strings && r.nulsAfter < stringsNeeded)
      return where + " of " + countText(stringsNeeded) + " strings whose data ends " + countText(r.nulsAfter) +
        " of them";
    return "";
  }
  // Compressed: blocks, block size, last block's size, then each block's
  // compressed size; the blocks follow.
  const InlineBinary r = readInlineBinary(path, tag.end, headerBytes, 0, headerBytes);
  if (!r.clean || r.bytes < static_cast<double>(3 * headerBytes))
    return where + " that is not base64 data with its compression header first";
  const double blocks = static_cast<double>(littleEndian(r.head, 0, headerBytes));
  const double headerSize = static_cast<double>(headerBytes) * (3 + blocks);
  if (headerSize > r.bytes || headerSize > 64e6)
    return where + " whose compression header declares " + countText(blocks) + " blocks, more than it holds";
  double compressedBytes = 0;
  for (double k = 0; k < blocks; ++k)
    compressedBytes += static_cast<double>(littleEndian(r.head, static_cast<size_t>((3 + k) * headerBytes), headerBytes));
  if (r.bytes - headerSize < compressedBytes)
    return where + " of " + countText(compressedBytes) + " compressed bytes that holds " +
      countText(r.bytes - headerSize) + ": the file is truncated";
  const double blockSize = static_cast<double>(littleEndian(r.head, headerBytes, headerBytes));
  const double last = static_cast<double>(littleEndian(r.head, 2 * headerBytes, headerBytes));
  const double inflated = blocks == 0 ? 0 : (blocks - 1) * blockSize + (last > 0 ? last : blockSize);
  if (inflated < neededBytes)
    return where + " of " + countText(inflated) + " bytes for " + countText(neededBytes) + " bytes of values";
  return "";
}

std::string checkVtkXmlFile(const std::string& path)
{
  std::vector<XmlTag> tags;
  std::string problem;
  if (!vtkXmlTags(path, tags, problem))
    return problem;
  const double fileBytes = std::max(1.0, sizeOf(path));
  // zlib reaches about 1030:1 on constant data, LZ4 about 250:1.
  const double mostBytes = fileBytes * 1100 + 4096;
  static const std::vector<std::pair<std::string, int>> kTypes = { { "Int8", 1 }, { "UInt8", 1 }, { "Int16", 2 },
    { "UInt16", 2 }, { "Int32", 4 }, { "UInt32", 4 }, { "Int64", 8 }, { "UInt64", 8 }, { "Float32", 4 },
    { "Float64", 8 }, { "String", 1 }, { "Bit", 1 } };
  auto whole = [](const std::string* text, int64_t& value) { return text && parseInteger(*text, value); };
  // How inline binary arrays are framed: the size fields' width, compression.
  size_t headerBytes = 4;
  bool compressed = false;
  // The piece being read (points and cells; -1 unknown) and its section.
  double piecePoints = -1, pieceCells = -1;
  std::string section;
  for (const XmlTag& tag : tags)
    if (tag.name == "VTKFile")
    {
      const std::string* header = tag.attribute("header_type");
      headerBytes = header && *header == "UInt64" ? 8 : 4;
      const std::string* compressor = tag.attribute("compressor");
      compressed = compressor && !compressor->empty();
    }
  for (const XmlTag& tag : tags)
  {
    if (tag.name == "DataArray" || tag.name == "Array")
    {
      const std::string* type = tag.attribute("type");
      const std::string* name = tag.attribute("Name");
      const std::string shown = name ? " '" + excerpt(*name) + "'" : "";
      int bytes = 0;
      for (const auto& [t, b] : kTypes)
        if (type && *type == t)
          bytes = b;
      if (bytes == 0)
        return quotedPath(path) + " has a data array" + shown + " of type '" + (type ? excerpt(*type) : "") +
          "', which VTK files do not have";
      int64_t components = 1, tuples = 0;
      if (tag.attribute("NumberOfComponents") &&
        (!whole(tag.attribute("NumberOfComponents"), components) || components < 1 || components > 4096))
        return quotedPath(path) + " has a data array" + shown + " with " +
          excerpt(*tag.attribute("NumberOfComponents")) + " components (1 to 4096 are read)";
      if (tag.attribute("NumberOfTuples") && (!whole(tag.attribute("NumberOfTuples"), tuples) || tuples < 0))
        return quotedPath(path) + " has a data array" + shown + " with " + excerpt(*tag.attribute("NumberOfTuples")) +
          " tuples";
      const double declared = double(tuples) * double(components) * bytes;
      if (declared > mostBytes)
        return quotedPath(path) + " has a data array" + shown + " of " + std::to_string(tuples) + " tuples of " +
          std::to_string(components) + " components, more than its " + countText(fileBytes) +
          " bytes can hold, even compressed";
      // A point or cell array has one tuple per point or cell of its piece
      // (VTK's reader segfaulted on a String array of 2 tuples for 8 points).
      const double expectedTuples = section == "PointData" ? piecePoints : section == "CellData" ? pieceCells : -1;
      if (tag.attribute("NumberOfTuples") && expectedTuples >= 0 && double(tuples) != expectedTuples)
        return quotedPath(path) + " has a " + (section == "PointData" ? "point" : "cell") + " data array" + shown +
          " of " + std::to_string(tuples) + " tuples for " + countText(expectedTuples) +
          (section == "PointData" ? " points" : " cells");
      const std::string* format = tag.attribute("format");
      if (format && *format == "binary" && *type != "Bit")
      {
        const bool strings = *type == "String";
        const std::string problem = inlineBinaryProblem(path, tag, shown, compressed, headerBytes,
          strings ? 0.0 : declared, strings, double(tuples) * double(components));
        if (!problem.empty())
          return problem;
      }
    }
    else if (tag.name == "ImageData" || (tag.name == "Piece" && tag.attribute("Extent")))
    {
      for (const char* key : { "WholeExtent", "Extent" })
        if (const std::string* extent = tag.attribute(key))
        {
          const std::vector<std::string> w = words(*extent);
          std::vector<double> e;
          for (const std::string& x : w)
          {
            int64_t v = 0;
            if (!parseInteger(x, v) || v < -(int64_t(1) << 31) || v > (int64_t(1) << 31))
              break;
            e.push_back(double(v));
          }
          if (e.size() != 6 || e[1] < e[0] || e[3] < e[2] || e[5] < e[4])
            return quotedPath(path) + " has " + key + "=\"" + excerpt(*extent) + "\", not six whole numbers in order";
          const std::string memory = checkImageFitsMemory(e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1, 1);
          if (!memory.empty())
            return quotedPath(path) + ": " + memory;
          if (tag.name == "Piece")
          {
            piecePoints = (e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1);
            pieceCells = std::max(1.0, e[1] - e[0]) * std::max(1.0, e[3] - e[2]) * std::max(1.0, e[5] - e[4]);
          }
        }
      for (const char* key : { "Spacing", "Origin" })
        if (const std::string* given = tag.attribute(key))
        {
          const std::vector<std::string> w = words(*given);
          bool ok = w.size() == 3 && allFinite(w);
          if (ok && std::string(key) == "Spacing")
            for (const std::string& x : w)
            {
              double v = 0;
              ok = ok && parseFiniteDouble(x, v) && v > 0;
            }
          if (!ok)
            return quotedPath(path) + " has " + key + "=\"" + excerpt(*given) + "\", not three finite numbers" +
              (std::string(key) == "Spacing" ? " above 0" : "");
        }
    }
    else if (tag.name == "Piece")
    {
      piecePoints = 0;
      pieceCells = 0;
      for (const char* key : { "NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys" })
        if (const std::string* given = tag.attribute(key))
        {
          int64_t n = 0;
          if (!parseInteger(*given, n) || n < 0 || double(n) > mostBytes)
            return quotedPath(path) + " has " + key + "=\"" + excerpt(*given) + "\", more than the file can hold";
          (std::string(key) == "NumberOfPoints" ? piecePoints : pieceCells) += double(n);
        }
    }
    else
      section = tag.name; // PointData, CellData, Points, Lines, FieldData, ...
  }
  return "";
}

std::string checkLegacyVtkFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "cannot open " + quotedPath(path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("# vtk DataFile Version", 0) != 0)
    return quotedPath(path) + " does not start with '# vtk DataFile Version': it is not a legacy VTK file";
  std::getline(in, line); // the title
  std::string mode;
  // VTK's reader takes blank lines before the file type (files of VTK 1.0 have one).
  for (int blank = 0; blank < 100 && std::getline(in, mode) && trim(mode).empty(); ++blank)
  {
  }
  mode = lower(trim(mode));
  if (mode != "ascii" && mode != "binary")
    return quotedPath(path) + " says '" + excerpt(mode) + "' where ASCII or BINARY belongs";
  const bool binary = mode == "binary";
  static const std::vector<std::pair<std::string, int>> kTypes = { { "bit", 1 }, { "unsigned_char", 1 },
    { "char", 1 }, { "unsigned_short", 2 }, { "short", 2 }, { "unsigned_int", 4 }, { "int", 4 },
    { "unsigned_long", 8 }, { "long", 8 }, { "float", 4 }, { "double", 8 }, { "vtktypeint64", 8 },
    { "vtktypeuint64", 8 }, { "vtkidtype", 8 } };
  auto bytesOf = [&](const std::string& type) {
    for (const auto& [t, b] : kTypes)
      if (lower(type) == t)
        return b;
    return 0;
  };
  const double fileBytes = std::max(0.0, sizeOf(path));
  std::vector<double> dims;
  double points = -1;
  for (int count = 0; count < 100 && std::getline(in, line); ++count)
  {
    const std::vector<std::string> w = words(line);
    if (w.empty())
      continue;
    const std::string key = lower(w[0]);
    const std::vector<std::string> rest(w.begin() + 1, w.end());
    if (key == "dataset")
    {
      if (rest.empty() || lower(rest[0]) != "structured_points")
        return quotedPath(path) + " holds a " + (rest.empty() ? std::string("dataset") : excerpt(rest[0])) +
          ", not an image (STRUCTURED_POINTS)";
    }
    else if (key == "dimensions")
    {
      if (!positiveSizes(rest, dims) || dims.size() != 3)
        return quotedPath(path) + " has DIMENSIONS " + excerpt(trim(line.substr(10)), 60) +
          ", not three whole numbers of at least 1";
      if (const std::string memory = memoryOrEmpty(dims, 1); !memory.empty())
        return quotedPath(path) + ": " + memory;
    }
    else if (key == "spacing" || key == "aspect_ratio" || key == "origin")
    {
      bool ok = rest.size() == 3 && allFinite(rest);
      for (size_t k = 0; ok && key != "origin" && k < 3; ++k)
      {
        double v = 0;
        ok = parseFiniteDouble(rest[k], v) && v > 0;
      }
      if (!ok)
        return quotedPath(path) + " has " + excerpt(w[0]) + " " + excerpt(trim(line.substr(w[0].size())), 60) +
          ", not three finite numbers" + (key == "origin" ? "" : " above 0");
    }
    else if (key == "point_data")
    {
      int64_t n = 0;
      if (rest.size() != 1 || !parseInteger(rest[0], n) || n < 0)
        return quotedPath(path) + " has POINT_DATA " + excerpt(trim(line.substr(10))) + ", not a count";
      points = double(n);
      if (!dims.empty() && points != product(dims))
        return quotedPath(path) + " has POINT_DATA " + std::to_string(n) + " for DIMENSIONS " + dimensionsText(dims);
    }
    else if (key == "scalars")
    {
      int64_t components = 1;
      if (rest.size() < 2 || bytesOf(rest[1]) == 0 ||
        (rest.size() > 2 && (!parseInteger(rest[2], components) || components < 1 || components > 4)))
        return quotedPath(path) + " has SCALARS " + excerpt(trim(line.substr(7)), 60) +
          ", not a name, a VTK type and 1 to 4 components";
      if (points < 0)
        return quotedPath(path) + " has SCALARS before POINT_DATA";
      // The data follows, after a LOOKUP_TABLE line.
      std::streamoff dataStart = in.tellg();
      if (std::getline(in, line) && lower(trim(line)).rfind("lookup_table", 0) == 0)
        dataStart = in.tellg();
      const double available = in ? fileBytes - double(dataStart) : 0.0;
      const double needed = points * double(components) * (binary ? bytesOf(rest[1]) : 2.0) - (binary ? 0 : 1);
      if (needed > available)
        return quotedPath(path) + " declares " + countText(points * components) +
          " values of " + excerpt(rest[1]) + ", more than the " + countText(available) +
          " bytes after its header hold";
      return "";
    }
    else if (key == "field")
    {
      int64_t arrays = 0;
      if (rest.size() != 2 || !parseInteger(rest[1], arrays) || arrays < 0 || arrays > 1000)
        return quotedPath(path) + " has FIELD " + excerpt(trim(line.substr(5)), 60) + ", not a name and 0 to 1000 arrays";
      return ""; // arrays of a FIELD are VTK's to read; an image's scalars come first in ours
    }
  }
  if (dims.empty())
    return quotedPath(path) + " has no DIMENSIONS line";
  return "";
}

namespace
{
struct FormatNames
{
  ImageFormat format;
  const char* name;
  std::vector<const char*> extensions; // the first is the one a message suggests
};
const std::vector<FormatNames>& formatTable()
{
  static const std::vector<FormatNames> table = { { ImageFormat::MetaImage, "MetaImage", { ".mha", ".mhd" } },
    { ImageFormat::Nifti, "NIfTI", { ".nii", ".nii.gz", ".hdr", ".img" } },
    { ImageFormat::Nrrd, "NRRD", { ".nrrd", ".nhdr" } }, { ImageFormat::Png, "PNG", { ".png" } },
    { ImageFormat::Tiff, "TIFF", { ".tif", ".tiff" } }, { ImageFormat::VtkXml, "VTK XML", { ".vti", ".vtp" } },
    { ImageFormat::VtkLegacy, "legacy VTK", { ".vtk" } } };
  return table;
}
const FormatNames* namesOf(ImageFormat format)
{
  for (const FormatNames& f : formatTable())
    if (f.format == format)
      return &f;
  return nullptr;
}
} // namespace

ImageFormat imageFormatOf(const std::string& path)
{
  const std::string ext = lower(fileExtension(path));
  for (const FormatNames& f : formatTable())
    for (const char* e : f.extensions)
      if (ext == e)
        return f.format;
  return ImageFormat::Unknown;
}

const char* imageFormatName(ImageFormat format)
{
  const FormatNames* f = namesOf(format);
  return f ? f->name : "unknown";
}

const char* imageFormatExtension(ImageFormat format)
{
  const FormatNames* f = namesOf(format);
  return f ? f->extensions.front() : "";
}

std::string checkImageFile(const std::string& path)
{
  switch (imageFormatOf(path))
  {
    case ImageFormat::MetaImage:
      return checkMetaImageHeader(path);
    case ImageFormat::Nifti:
      // An Analyze .img is checked through its .hdr (ITK opens the pair).
      return lower(fileExtension(path)) == ".img" ? "" : checkNiftiHeader(path);
    case ImageFormat::Nrrd:
      return checkNrrdHeader(path);
    case ImageFormat::Png:
      return checkPngFile(path);
    case ImageFormat::Tiff:
      return checkTiffFile(path);
    case ImageFormat::VtkXml:
      return checkVtkXmlFile(path);
    case ImageFormat::VtkLegacy:
      return checkLegacyVtkFile(path);
    case ImageFormat::Unknown:
      break;
  }
  return "";
}

} // namespace toporoot

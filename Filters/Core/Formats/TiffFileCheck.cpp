#include "TiffFileCheck.h"

#include "Excerpt.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

namespace toporoot
{
namespace
{

// The file in memory is not needed: only its IFDs and their value arrays are
// read, through bounds-checked seeks.
class TiffFile
{
public:
  explicit TiffFile(const std::string& path)
    : In(path, std::ios::binary)
  {
    if (In)
    {
      In.seekg(0, std::ios::end);
      this->Size = static_cast<uint64_t>(In.tellg());
    }
  }
  bool Open() const { return static_cast<bool>(In); }
  uint64_t Size = 0;
  bool BigEndian = false;
  bool Big = false; // BigTIFF

  bool Read(uint64_t at, void* to, size_t bytes)
  {
    if (at > this->Size || bytes > this->Size - at)
      return false;
    In.clear();
    In.seekg(static_cast<std::streamoff>(at));
    In.read(static_cast<char*>(to), static_cast<std::streamsize>(bytes));
    return In.gcount() == static_cast<std::streamsize>(bytes);
  }
  // An unsigned integer of `bytes` (1, 2, 4 or 8) at `at`, in the file's order.
  bool Unsigned(uint64_t at, size_t bytes, uint64_t& value)
  {
    unsigned char b[8] = {};
    if (!this->Read(at, b, bytes))
      return false;
    value = 0;
    for (size_t k = 0; k < bytes; ++k)
      value |= uint64_t(b[this->BigEndian ? bytes - 1 - k : k]) << (8 * k);
    return true;
  }

private:
  std::ifstream In;
};

struct Entry
{
  uint16_t tag = 0, type = 0;
  uint64_t count = 0;
  uint64_t valueAt = 0; // where the values are: inline in the entry, or at the offset it holds
};

size_t typeBytes(uint16_t type)
{
  switch (type)
  {
    case 1: case 2: case 6: case 7: return 1; // BYTE, ASCII, SBYTE, UNDEFINED
    case 3: case 8: return 2;                  // SHORT, SSHORT
    case 4: case 9: case 11: case 13: return 4; // LONG, SLONG, FLOAT, IFD
    case 5: case 10: case 12: case 16: case 17: case 18: return 8; // RATIONAL, SRATIONAL, DOUBLE, LONG8, SLONG8, IFD8
    default: return 0;
  }
}

struct Page
{
  uint64_t width = 0, height = 0, samples = 1, compression = 1, photometric = 99, planar = 1, format = 1;
  std::vector<uint64_t> bits = { 1 }, offsets, byteCounts;
  bool tiled = false;
};

} // namespace

std::string checkTiffFile(const std::string& path)
{
  TiffFile f(path);
  if (!f.Open())
    return "cannot open " + quotedPath(path);
  unsigned char head[4] = {};
  if (!f.Read(0, head, 4) || !((head[0] == 'I' && head[1] == 'I') || (head[0] == 'M' && head[1] == 'M')))
    return quotedPath(path) + " is not a TIFF file (its byte-order mark is wrong)";
  f.BigEndian = head[0] == 'M';
  uint64_t magic = 0, next = 0;
  f.Unsigned(2, 2, magic);
  if (magic == 43)
  {
    uint64_t offsetBytes = 0;
    f.Big = true;
    if (!f.Unsigned(4, 2, offsetBytes) || offsetBytes != 8 || !f.Unsigned(8, 8, next))
      return quotedPath(path) + " has a damaged BigTIFF header";
  }
  else if (magic != 42 || !f.Unsigned(4, 4, next))
    return quotedPath(path) + " is not a TIFF file (its magic number is " + std::to_string(magic) + ", not 42)";

  const size_t countBytes = f.Big ? 8 : 2, entryBytes = f.Big ? 20 : 12, inlineBytes = f.Big ? 8 : 4;
  std::set<uint64_t> seen;
  Page first;
  for (int page = 1; next != 0; ++page)
  {
    const std::string where = quotedPath(path) + (page > 1 ? " (page " + std::to_string(page) + ")" : std::string());
    if (page > 1000000)
      return quotedPath(path) + " has more than a million pages";
    if (!seen.insert(next).second)
      return where + " is a page seen before: its pages form a loop";
    uint64_t entries = 0;
    if (!f.Unsigned(next, countBytes, entries) || entries == 0 || entries > 4096)
      return where + " has a directory outside the file or with no entries";
    Page p;
    for (uint64_t k = 0; k < entries; ++k)
    {
      const uint64_t at = next + countBytes + k * entryBytes;
      uint64_t tag = 0, type = 0;
      Entry e;
      if (!f.Unsigned(at, 2, tag) || !f.Unsigned(at + 2, 2, type) || !f.Unsigned(at + 4, f.Big ? 8 : 4, e.count))
        return where + " has a directory that runs past the end of the file";
      e.tag = static_cast<uint16_t>(tag);
      e.type = static_cast<uint16_t>(type);
      const size_t bytes = typeBytes(e.type);
      if (bytes == 0)
        continue; // unknown types are skipped, as libtiff does
      e.valueAt = at + 4 + (f.Big ? 8 : 4);
      if (e.count > f.Size || e.count * bytes > inlineBytes)
      {
        if (e.count > f.Size / bytes + 1 || !f.Unsigned(e.valueAt, inlineBytes, e.valueAt) ||
          e.valueAt + e.count * bytes > f.Size)
        {
          // Only the fields read below must hold; others are libtiff's.
          if (e.tag == 258 || e.tag == 273 || e.tag == 279 || e.tag == 324 || e.tag == 325)
            return where + " has field " + std::to_string(e.tag) + " with values outside the file";
          continue;
        }
      }
      auto values = [&](std::vector<uint64_t>& out) {
        out.clear();
        if (e.type != 3 && e.type != 4 && e.type != 16 && e.type != 1)
          return false;
        for (uint64_t v = 0; v < e.count; ++v)
        {
          uint64_t x = 0;
          if (!f.Unsigned(e.valueAt + v * bytes, bytes, x))
            return false;
          out.push_back(x);
        }
        return true;
      };
      auto one = [&](uint64_t& out) {
        std::vector<uint64_t> v;
        if (e.count != 1 || !values(v))
          return false;
        out = v[0];
        return true;
      };
      bool ok = true;
      switch (e.tag)
      {
        case 256: ok = one(p.width); break;
        case 257: ok = one(p.height); break;
        case 258: ok = values(p.bits) && !p.bits.empty(); break;
        case 259: ok = one(p.compression); break;
        case 262: ok = one(p.photometric); break;
        case 277: ok = one(p.samples); break;
        case 284: ok = one(p.planar); break;
        case 339: { std::vector<uint64_t> v; ok = values(v) && !v.empty(); if (ok) p.format = v[0]; break; }
        case 273: case 324: ok = e.count <= 10000000 && values(p.offsets); p.tiled = e.tag == 324; break;
        case 279: case 325: ok = e.count <= 10000000 && values(p.byteCounts); break;
        default: break;
      }
      if (!ok)
        return where + " has a malformed field " + std::to_string(e.tag);
    }
    if (p.width < 1 || p.height < 1 || p.width > (uint64_t(1) << 31) || p.height > (uint64_t(1) << 31))
      return where + " is " + std::to_string(p.width) + " x " + std::to_string(p.height) + " pixels";
    if (p.samples != 1)
      return where + " has " + std::to_string(p.samples) +
        " samples per pixel; a single-component grayscale image is needed";
    if (p.bits.size() != 1 || (p.bits[0] != 8 && p.bits[0] != 16 && p.bits[0] != 32 && p.bits[0] != 64))
      return where + " has " + std::to_string(p.bits.empty() ? 0 : p.bits[0]) +
        " bits per sample (8, 16, 32 or 64 are read)";
    if (p.photometric != 0 && p.photometric != 1)
      return where + (p.photometric == 99 ? std::string(" has no photometric interpretation")
                                          : " has photometric interpretation " + std::to_string(p.photometric) +
                                            "; a grayscale image (0 or 1) is needed");
    if (p.offsets.empty() || p.offsets.size() != p.byteCounts.size())
      return where + " has " + std::to_string(p.offsets.size()) + " strip or tile offsets and " +
        std::to_string(p.byteCounts.size()) + " byte counts";
    uint64_t stored = 0;
    for (size_t s = 0; s < p.offsets.size(); ++s)
    {
      if (p.offsets[s] > f.Size || p.byteCounts[s] > f.Size - p.offsets[s])
        return where + " has image data outside the file (a strip or tile at " + std::to_string(p.offsets[s]) +
          " of " + std::to_string(p.byteCounts[s]) + " bytes in a file of " + std::to_string(f.Size) + ")";
      stored += p.byteCounts[s];
    }
    const double needed = double(p.width) * double(p.height) * double(p.bits[0] / 8);
    if (p.compression == 1 && !p.tiled && double(stored) < needed)
      return where + " holds " + std::to_string(stored) + " bytes of uncompressed image data for " +
        std::to_string(p.width) + " x " + std::to_string(p.height) + " pixels of " + std::to_string(p.bits[0]) +
        " bits (" + std::to_string(static_cast<long long>(needed)) + " bytes): the file is truncated";
    if (page == 1)
      first = p;
    else if (p.width != first.width || p.height != first.height || p.bits != first.bits ||
      p.format != first.format)
      return where + " is " + std::to_string(p.width) + " x " + std::to_string(p.height) + " pixels of " +
        std::to_string(p.bits[0]) + " bits, unlike the first page (" + std::to_string(first.width) + " x " +
        std::to_string(first.height) + " of " + std::to_string(first.bits[0]) + "): a volume's pages must match";
    if (!f.Unsigned(next + countBytes + entries * entryBytes, f.Big ? 8 : 4, next))
      return where + " has a directory that runs past the end of the file";
  }
  if (seen.empty())
    return quotedPath(path) + " has no image (its first directory offset is 0)";
  return "";
}

} // namespace toporoot

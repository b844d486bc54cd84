#include "InflatedSize.h"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <vector>

namespace toporoot
{

InflatedSize inflatedSize(const std::string& path, double offset, double stored, double limit, size_t head)
{
  InflatedSize result;
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    result.problem = "the file cannot be opened";
    return result;
  }
  in.seekg(static_cast<std::streamoff>(std::max(0.0, offset)));
  z_stream z{};
  // 15 + 32: a zlib or a gzip header, whichever the stream has.
  if (inflateInit2(&z, 15 + 32) != Z_OK)
  {
    result.problem = "zlib could not start";
    return result;
  }
  std::vector<unsigned char> input(1 << 16), output(1 << 16);
  double left = stored < 0 ? -1.0 : stored;
  const bool wantHead = head > 0;
  // Reads more of the stream into `input` once zlib has taken what it had.
  auto refill = [&]() {
    size_t ask = input.size();
    if (left >= 0)
      ask = static_cast<size_t>(std::min<double>(static_cast<double>(ask), left));
    if (ask == 0)
      return false;
    in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(ask));
    const size_t got = static_cast<size_t>(in.gcount());
    if (left >= 0)
      left -= static_cast<double>(got);
    z.next_in = input.data();
    z.avail_in = static_cast<uInt>(got);
    return got > 0;
  };
  bool ended = false;
  while (true)
  {
    if (z.avail_in == 0 && !refill())
      break;
    z.next_out = output.data();
    z.avail_out = static_cast<uInt>(output.size());
    const int status = inflate(&z, Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
    {
      result.problem = z.msg ? z.msg : "the compressed data is damaged";
      break;
    }
    const size_t produced = output.size() - z.avail_out;
    if (wantHead && result.head.size() < head)
      result.head.append(reinterpret_cast<const char*>(output.data()), std::min(produced, head - result.head.size()));
    result.bytes += static_cast<double>(produced);
    if ((wantHead && result.head.size() >= head) || result.bytes > limit)
      break;
    if (status == Z_STREAM_END)
    {
      // gzip allows several members one after the other (cat a.gz b.gz).
      if (z.avail_in == 0)
        refill();
      if (z.avail_in >= 2 && z.next_in[0] == 0x1f && z.next_in[1] == 0x8b && inflateReset(&z) == Z_OK)
        continue;
      ended = true;
      break;
    }
  }
  result.complete = ended;
  if (!ended && result.problem.empty() && !(wantHead && result.head.size() >= head) && result.bytes <= limit)
    result.problem = "the compressed data ends early";
  inflateEnd(&z);
  return result;
}

} // namespace toporoot

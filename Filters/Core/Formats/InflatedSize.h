// How many bytes a zlib or gzip stream in a file inflates to, counted in a
// small buffer: the image checks compare it with what a header declares
// before ITK allocates the declared image and silently leaves whatever a
// short or truncated stream does not fill as zeros.
#pragma once

#include <cstdint>
#include <string>

namespace toporoot
{

struct InflatedSize
{
  /// Inflated bytes counted (at most `limit` + 1 of them).
  double bytes = 0;
  /// The stream ended properly (its end marker and checksum were read).
  bool complete = false;
  /// zlib's reason when the stream is damaged or ends early, else "".
  std::string problem;
  /// The first inflated bytes, up to the `head` asked for.
  std::string head;
};

/// Inflates the stream (zlib or gzip, told apart by its header) that starts
/// `offset` bytes into `path` and spans at most `stored` bytes (negative: to
/// the end of the file). Counting stops past `limit` inflated bytes;
/// `head` > 0 keeps that many first bytes and stops there.
InflatedSize inflatedSize(const std::string& path, double offset, double stored, double limit, size_t head = 0);

} // namespace toporoot

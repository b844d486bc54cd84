// A piece of a file's text as an error message may show it: at most `max`
// characters, control and non-ASCII bytes as '?', so that a malformed file
// cannot put NUL bytes, escape sequences or broken UTF-8 into a message.
#pragma once

#include <string>
#include <string_view>

namespace toporoot
{

inline std::string excerpt(std::string_view text, size_t max = 40)
{
  std::string out;
  for (size_t k = 0; k < text.size() && k < max; ++k)
  {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  return text.size() > max ? out + "..." : out;
}

} // namespace toporoot

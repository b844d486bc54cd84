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

/// Text from a file or a library made safe for a terminal, whole: tabs as
/// spaces, other control bytes as '?'; line ends kept (`keepLines`) or made
/// spaces (a message on one line).
inline std::string terminalText(std::string text, bool keepLines)
{
  for (char& c : text)
    if (c == '\t' || (!keepLines && (c == '\n' || c == '\r')))
      c = ' ';
    else if ((static_cast<unsigned char>(c) < 0x20 && !(keepLines && c == '\n')) || c == 0x7f)
      c = '?';
  return text;
}

/// A file's path as a message names it: in quotes, terminal-safe.
inline std::string quotedPath(const std::string& path)
{
  return "'" + terminalText(path, false) + "'";
}

} // namespace toporoot

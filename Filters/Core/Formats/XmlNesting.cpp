#include "XmlNesting.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

namespace toporoot
{

XmlNesting scanXmlNesting(const std::string& path, int64_t limit,
  const std::function<bool(const XmlStartTag&)>& onStartTag)
{
  // The XML part of a VTK file is small; a 64 MB tag is no XML we read.
  constexpr size_t kMaxTag = 64u << 20, kMaxName = 256;
  XmlNesting n;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return n;
  n.readable = true;
  int64_t open = 0;
  std::streambuf* b = in.rdbuf();
  using Traits = std::char_traits<char>;
  int64_t offset = 0; // of the next character
  auto get = [&]() {
    ++offset;
    return b->sbumpc();
  };
  // Skips up to and including `end` (a sequence such as "-->"); false at EOF.
  auto skipPast = [&](const std::string& end) {
    size_t matched = 0;
    for (int c = get(); c != Traits::eof(); c = get())
    {
      if (c == end[matched])
        ++matched;
      else if (!(matched == 2 && end[0] == end[1] && c == end[0])) // "]]]>" still ends at its last three
        matched = c == end[0] ? 1 : 0;
      if (matched == end.size())
        return true;
    }
    return false;
  };
  for (int c = get(); c != Traits::eof(); c = get())
  {
    if (c != '<')
      continue;
    const int next = b->sgetc();
    if (next == '?')
    {
      if (!skipPast("?>"))
        break;
      continue;
    }
    if (next == '!')
    {
      get();
      std::string head;
      for (int k = 0; k < 7 && b->sgetc() != Traits::eof(); ++k)
      {
        head.push_back(static_cast<char>(b->sgetc()));
        if (head == "--" || head == "[CDATA[")
          break;
        get();
      }
      if (head == "--")
      {
        get();
        if (!skipPast("-->"))
          break;
      }
      else if (head == "[CDATA[")
      {
        get();
        if (!skipPast("]]>"))
          break;
      }
      else if (!skipPast(">")) // <!DOCTYPE ...> (internal subsets are not nested elements)
        break;
      continue;
    }
    const bool closing = next == '/';
    // To the tag's end, outside quoted attribute values. A start tag's
    // text is kept only for a caller that reads it.
    int quote = 0, previous = 0;
    XmlStartTag tag;
    bool inName = !closing;
    int ch = get();
    for (; ch != Traits::eof(); previous = ch, ch = get())
    {
      if (quote)
        quote = ch == quote ? 0 : quote;
      else if (ch == '"' || ch == '\'')
        quote = ch;
      else if (ch == '>')
        break;
      if (inName && (std::isspace(ch) || ch == '/'))
        inName = false;
      if (closing)
        continue;
      if (inName)
      {
        if (tag.name.size() < kMaxName) // no element we look for has a longer name
          tag.name.push_back(static_cast<char>(ch));
      }
      else if (onStartTag)
      {
        if (tag.attributes.size() >= kMaxTag)
        {
          n.oversizedTag = true;
          return n;
        }
        tag.attributes.push_back(static_cast<char>(ch));
      }
    }
    if (ch == Traits::eof())
      break;
    if (closing)
    {
      open = open > 0 ? open - 1 : 0;
      continue;
    }
    ++n.elements;
    tag.selfClosing = previous == '/';
    tag.end = offset;
    // VTK XML files end with raw binary data, which is no markup.
    if (tag.name == "AppendedData")
    {
      n.depth = std::max(n.depth, open + 1);
      return n;
    }
    if (onStartTag && !onStartTag(tag))
    {
      n.stopped = true;
      return n;
    }
    if (tag.selfClosing)
    {
      n.depth = std::max(n.depth, open + 1);
      continue;
    }
    ++open;
    n.depth = std::max(n.depth, open);
    if (open >= limit)
    {
      n.exceeded = true;
      return n;
    }
  }
  return n;
}

} // namespace toporoot

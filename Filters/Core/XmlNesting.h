// How deep an XML file nests its elements, found by a streaming scan before
// any parser builds a tree of it: the parsers we call (VTK's, on expat)
// recurse per level when they build and free that tree, and a file nested
// tens of thousands deep overflows the stack.
#pragma once

#include <cstdint>
#include <string>

namespace toporoot
{

struct XmlNesting
{
  bool readable = false;  // the file could be opened
  int64_t depth = 0;      // the deepest element, 1 for the root element alone
  int64_t elements = 0;   // start tags (self-closing ones too)
  bool exceeded = false;  // the scan stopped at `limit` levels
};

/// Scans `path` for its element nesting, stopping once `limit` levels are
/// open. Comments, processing instructions, declarations and CDATA are
/// skipped; tags inside attribute values are not tags; the scan ends at a
/// VTK XML file's <AppendedData> (raw binary follows). Malformed XML is the
/// parser's to refuse: this only bounds what reaches it.
XmlNesting scanXmlNesting(const std::string& path, int64_t limit);

} // namespace toporoot

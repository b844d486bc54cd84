// A streaming scan of an XML file's tags, before any parser builds a tree of
// it: the parsers we call (VTK's, on expat) recurse per level when they build
// and free that tree, and a file nested tens of thousands deep overflows the
// stack. The scan bounds the nesting, and hands each start tag to a caller
// that checks what a parser would trust (the VTK XML check).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace toporoot
{

struct XmlNesting
{
  bool readable = false;      // the file could be opened
  int64_t depth = 0;          // the deepest element, 1 for the root element alone
  int64_t elements = 0;       // start tags (self-closing ones too)
  bool exceeded = false;      // the scan stopped at `limit` levels
  bool oversizedTag = false;  // the scan stopped at a tag of more than 64 MB
  bool stopped = false;       // the caller's onStartTag asked to stop
};

/// A start tag: its name, the text of its attributes (from the name to the
/// closing '>' or '/>'), and whether it closes itself.
struct XmlStartTag
{
  std::string name;
  std::string attributes;
  bool selfClosing = false;
  int64_t end = 0; // the byte offset just past its '>' (where its content starts)
};

/// Scans `path` for its element nesting, stopping once `limit` levels are
/// open. Comments, processing instructions, declarations and CDATA are
/// skipped; tags inside attribute values are not tags; the scan ends at a
/// VTK XML file's <AppendedData> (raw binary follows). Each start tag before
/// it goes to `onStartTag` when one is given; returning false stops the
/// scan. Malformed XML is the parser's to refuse: this only bounds what
/// reaches it.
XmlNesting scanXmlNesting(const std::string& path, int64_t limit,
  const std::function<bool(const XmlStartTag&)>& onStartTag = nullptr);

} // namespace toporoot

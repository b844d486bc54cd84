// The streaming nesting scan that bounds what reaches VTK's XML parser
// (RSML, .vti): any bytes, a depth no larger than the limit.
#include "XmlNesting.h"

#include "FuzzFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const toporoot::XmlNesting n = toporoot::scanXmlNesting(fuzzFile("file.xml", data, size), 64);
  if (n.depth > 64 || (n.exceeded && n.depth != 64) || n.elements < 0)
    __builtin_trap();
  return 0;
}

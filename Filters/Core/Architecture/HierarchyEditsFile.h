// The edits file: a small JSON document beside a sample that lists the
// corrections made to its hierarchy by hand, so that a re-run makes them
// again (docs/formats.md, "Edits").
//
//   { "format": "toporoot-edits", "version": 1,
//     "sample": "591-4.nrrd", "fingerprint": "9f3c...", "unit": "cm",
//     "tolerance": 0.05,
//     "edits": [ { "action": "mark_nodal", "tip": [x, y, z] },
//                { "action": "attach", "tip": [x, y, z], "to": [x, y, z] },
//                { "action": "join", "tip": [x, y, z], "with": [x, y, z] },
//                { "action": "mark_lateral", "tip": [...] }, { "action": "delete", "tip": [...] } ] }
#pragma once

#include "HierarchyEdits.h"

#include <string>
#include <vector>

namespace toporoot
{

struct EditsFile
{
  std::string sample;      // the sample's name, for people (not checked)
  std::string fingerprint; // sampleFingerprint of the image the edits were made on; "" to skip the check
  std::string unit;        // of the coordinates, for people
  double tolerance = 0;    // world units; 0: automatic (applyEdits)
  std::vector<HierarchyEdit> edits;
};

/// Throws std::invalid_argument with one sentence (without the file's name)
/// for text that is not an edits file: bad JSON, another format, an unknown
/// action, a point that is not three finite numbers.
EditsFile parseEditsFile(const std::string& text);

/// The document parseEditsFile reads back to the same edits.
std::string formatEditsFile(const EditsFile& file);

} // namespace toporoot

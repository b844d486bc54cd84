// The plugin's load-time hook: ParaView colours the array Level with the
// hierarchy's categorical colours by default.
#pragma once

#include <string>

/// The settings (vtkSMSettings JSON) giving every new colour map of an array
/// named Level the TopoRoot level colours, as categories with their names.
std::string TopoRootLevelColourSettings();

/// Adds those settings at a low priority (the user's and the site's settings
/// win), once per process. Called by ParaView when the plugin loads.
void TopoRootRegisterLevelColours();

#include "TopoRootLevelColours.h"

#include "vtkRootSkeletonData.h"
#include "vtkSMSettings.h"

#include <locale>
#include <sstream>

namespace
{
// Levels 0-9 are annotated (5 and deeper share dark red but keep their own
// names in the legend); a level beyond, and -1 (unassigned), show the grey
// NaN colour: maize hierarchies stop far earlier.
constexpr int AnnotatedLevels = 10;

// Below the site (1.0) and user (VTK_DOUBLE_MAX) settings files of
// vtkInitializationHelper: their choices win, and ParaView never saves this
// collection into the user's file.
constexpr double SettingsPriority = 0.1;
}

std::string TopoRootLevelColourSettings()
{
  // JSON wants '.' decimals whatever locale the application set.
  std::ostringstream annotations, colours, json;
  annotations.imbue(std::locale::classic());
  colours.imbue(std::locale::classic());
  json.imbue(std::locale::classic());
  for (int level = 0; level < AnnotatedLevels; ++level)
  {
    unsigned char rgb[3];
    vtkRootSkeletonData::GetLevelColour(level, rgb);
    annotations << (level ? ", " : "") << '"' << level << "\", \""
                << vtkRootSkeletonData::GetLevelName(level) << '"';
    for (int k = 0; k < 3; ++k)
      colours << (level || k ? ", " : "") << rgb[k] / 255.0;
  }
  unsigned char grey[3];
  vtkRootSkeletonData::GetLevelColour(-1, grey);
  json << "{ \"array_lookup_tables\": { \"Level\": { \"PVLookupTable\": {"
       << " \"IndexedLookup\": 1,"
       << " \"Annotations\": [" << annotations.str() << "],"
       << " \"IndexedColors\": [" << colours.str() << "],"
       << " \"NanColor\": [" << grey[0] / 255.0 << ", " << grey[1] / 255.0 << ", "
       << grey[2] / 255.0 << "] } } } }";
  return json.str();
}

void TopoRootRegisterLevelColours()
{
  static bool registered = false;
  if (registered)
    return;
  registered = vtkSMSettings::GetInstance()->AddCollectionFromString(
    TopoRootLevelColourSettings(), SettingsPriority);
}

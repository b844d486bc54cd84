#include "TopoRootLevelColours.h"

#include "vtkRootSkeletonData.h"
#include "vtkSMSettings.h"

#include <locale>
#include <sstream>

namespace
{
// Levels annotated in the colour map; deeper levels share the last colour but
// keep their own name, so the legend still tells them apart.
constexpr int AnnotatedLevels = 10;

// Below the site (0.5) and user (1.0) settings files: their choices win, and
// ParaView never saves this collection into the user's file.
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

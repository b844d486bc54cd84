#include "vtkRSMLReader.h"

#include "vtkTopoRootRequest.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include "Excerpt.h"
#include "RootTraits.h"
#include "StrictNumbers.h"
#include "XmlNesting.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <strings.h>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkRSMLReader);

vtkRSMLReader::vtkRSMLReader()
{
  this->SetNumberOfInputPorts(0);
}

void vtkRSMLReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

bool vtkRSMLReader::CanReadFile(const char* path)
{
  std::ifstream in(path ? path : "");
  std::string head(512, '\0');
  in.read(&head[0], 512);
  return in.gcount() > 0 && head.find("<rsml") != std::string::npos;
}

namespace
{
// The local name of an element ("rsml:root" -> "root").
std::string localName(vtkXMLDataElement* e)
{
  const char* name = e->GetName() ? e->GetName() : "";
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

vtkXMLDataElement* child(vtkXMLDataElement* e, const char* name)
{
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i)
    if (localName(e->GetNestedElement(i)) == name)
      return e->GetNestedElement(i);
  return nullptr;
}

std::string text(vtkXMLDataElement* e)
{
  std::string s = e && e->GetCharacterData() ? e->GetCharacterData() : "";
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// Beyond these, a file is not a root system (and would cost the traits a
// row per level, the parser a stack frame per nesting level).
constexpr int64_t kMaxLevel = toporoot::kMaxRootLevel;
constexpr int64_t kMaxNesting = 1000;

struct Reading
{
  vtkPoints* points;
  vtkCellArray* lines;
  vtkFloatArray* radius;
  vtkIntArray *pointLevel, *pointRoot, *level, *rootId, *parent;
  vtkUnsignedCharArray* region;
  vtkIntArray *whorl, *aboveSoil; // a nodal root's properties (vtkRSMLWriter writes them); -1 when absent
  bool whorls = false;
  int roots = 0;
  std::string error;
};

void readRoot(vtkXMLDataElement* root, int parentId, int depth, Reading& r)
{
  const int id = r.roots++;
  vtkXMLDataElement* geometry = child(root, "geometry");
  vtkXMLDataElement* polyline = geometry ? child(geometry, "polyline") : nullptr;
  std::vector<double> coordinates;
  if (polyline)
    for (int i = 0; i < polyline->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* p = polyline->GetNestedElement(i);
      if (localName(p) != "point")
        continue;
      const char* x = p->GetAttribute("x");
      const char* y = p->GetAttribute("y");
      const char* z = p->GetAttribute("z");
      if (!x || !y)
      {
        r.error = "a point of root " + std::to_string(id) + " lacks its x or y";
        return;
      }
      double c[3] = { 0, 0, 0 };
      const char* given[3] = { x, y, z };
      for (int a = 0; a < 3; ++a)
        if (given[a] && !toporoot::parseFiniteDouble(given[a], c[a]))
        {
          r.error = "point " + std::to_string(coordinates.size() / 3) + " of root " + std::to_string(id) + " has " +
            "xyz"[a] + "=\"" + toporoot::excerpt(given[a]) + "\", which is not a finite number";
          return;
        }
      coordinates.insert(coordinates.end(), { c[0], c[1], c[2] });
    }
  const vtkIdType count = static_cast<vtkIdType>(coordinates.size() / 3);
  // Level: the "level" property, else the nesting depth.
  int level = depth;
  if (vtkXMLDataElement* properties = child(root, "properties"))
    if (vtkXMLDataElement* l = child(properties, "level"))
    {
      const std::string value = text(l).empty() && l->GetAttribute("value") ? l->GetAttribute("value") : text(l);
      int64_t given = 0;
      if (!value.empty() && (!toporoot::parseInteger(value, given) || given < 0 || given > kMaxLevel))
      {
        r.error = "root " + std::to_string(id) + " has level \"" + toporoot::excerpt(value) +
          "\"; a level is a whole number from 0 to " + std::to_string(kMaxLevel);
        return;
      }
      if (!value.empty())
        level = static_cast<int>(given);
    }
  // A nodal root's whorl (1 = the top one) and above-soil (1 above, 0 below), as vtkRSMLWriter writes them.
  int whorlValue = -1, aboveValue = -1;
  if (vtkXMLDataElement* properties = child(root, "properties"))
    for (const auto& [name, value, most] :
      { std::tuple<const char*, int*, int64_t>{ "whorl", &whorlValue, 1000000 }, { "above-soil", &aboveValue, 1 } })
      if (vtkXMLDataElement* e = child(properties, name))
      {
        int64_t given = 0;
        if (!toporoot::parseInteger(text(e), given) || given < (most == 1 ? 0 : 1) || given > most)
        {
          r.error = "root " + std::to_string(id) + " has " + name + " \"" + toporoot::excerpt(text(e)) + "\"; " +
            (most == 1 ? "above-soil is 0 or 1" : "a whorl is a whole number from 1");
          return;
        }
        *value = static_cast<int>(given);
        r.whorls = true;
      }
  // Diameter samples, one per point.
  std::vector<double> diameter;
  if (vtkXMLDataElement* functions = child(root, "functions"))
    for (int i = 0; i < functions->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* f = functions->GetNestedElement(i);
      const char* name = f->GetAttribute("name");
      if (localName(f) != "function" || !name || (strcasecmp(name, "diameter") && strcasecmp(name, "diameters")))
        continue;
      for (int k = 0; k < f->GetNumberOfNestedElements(); ++k)
      {
        vtkXMLDataElement* sample = f->GetNestedElement(k);
        const char* value = sample->GetAttribute("value");
        const std::string given = value ? std::string(value) : text(sample);
        double d = 0;
        if (!toporoot::parseFiniteDouble(given, d) || d < 0)
        {
          r.error = "diameter sample " + std::to_string(k) + " of root " + std::to_string(id) + " is \"" +
            toporoot::excerpt(given) + "\", not a number of at least 0";
          return;
        }
        diameter.push_back(d);
      }
    }
  if (!diameter.empty() && diameter.size() != static_cast<size_t>(count))
  {
    r.error = "root " + std::to_string(id) + " has " + std::to_string(diameter.size()) + " diameter samples for " +
      std::to_string(count) + " points (one per point is read)";
    return;
  }
  if (count >= 2)
  {
    r.lines->InsertNextCell(count);
    for (vtkIdType k = 0; k < count; ++k)
    {
      const vtkIdType p = r.points->InsertNextPoint(&coordinates[3 * k]);
      r.lines->InsertCellPoint(p);
      r.radius->InsertNextValue(static_cast<float>(diameter.empty() ? 0.0 : 0.5 * diameter[k]));
      r.pointLevel->InsertNextValue(level);
      r.pointRoot->InsertNextValue(id);
    }
    r.level->InsertNextValue(level);
    r.rootId->InsertNextValue(id);
    r.parent->InsertNextValue(parentId);
    r.region->InsertNextValue(0);
    r.whorl->InsertNextValue(whorlValue);
    r.aboveSoil->InsertNextValue(aboveValue);
  }
  for (int i = 0; i < root->GetNumberOfNestedElements() && r.error.empty(); ++i)
    if (localName(root->GetNestedElement(i)) == "root")
      readRoot(root->GetNestedElement(i), count >= 2 ? id : parentId, depth + 1, r);
}
} // namespace

int vtkRSMLReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkPolyData* output = vtkPolyData::GetData(outputVector);
    if (this->FileName.empty())
    {
      vtkErrorMacro("No file name: set FileName to an .rsml file.");
      return 0;
    }
    if (!std::ifstream(this->FileName))
    {
      vtkErrorMacro("Cannot open '" << this->FileName << "'.");
      return 0;
    }
    const toporoot::XmlNesting nesting = toporoot::scanXmlNesting(this->FileName, kMaxNesting);
    if (nesting.exceeded)
    {
      vtkErrorMacro("'" << this->FileName << "' nests its XML elements more than " << kMaxNesting
                        << " deep; an RSML root system does not.");
      return 0;
    }
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(this->FileName.c_str());
    parser->SetIgnoreCharacterData(0);
    // The parser's own messages are collected, and reported as one sentence of ours.
    std::string parserMessage;
    vtkNew<vtkCallbackCommand> quiet;
    quiet->SetClientData(&parserMessage);
    quiet->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      auto* message = static_cast<std::string*>(clientData);
      if (!message->empty() || !callData)
        return;
      // "ERROR: In file, line N\nvtkXMLDataParser (0x..): Error parsing ...\n" -> "Error parsing ..."
      std::string text = static_cast<const char*>(callData);
      const size_t start = text.find("): ");
      text = start == std::string::npos ? text : text.substr(start + 3);
      *message = text.substr(0, text.find('\n'));
    });
    parser->AddObserver(vtkCommand::ErrorEvent, quiet);
    parser->AddObserver(vtkCommand::WarningEvent, quiet);
    vtkXMLDataElement* top = parser->Parse() ? parser->GetRootElement() : nullptr;
    if (!top)
    {
      vtkErrorMacro("'" << this->FileName << "' is not XML, so not RSML"
                        << (parserMessage.empty() ? "" : " (the XML parser says: ") << toporoot::excerpt(parserMessage, 200)
                        << (parserMessage.empty() ? "" : ")") << ".");
      return 0;
    }
    if (localName(top) != "rsml")
    {
      vtkErrorMacro("'" << this->FileName << "' is XML but not RSML (its root element is <" << localName(top)
                        << ">, not <rsml>).");
      return 0;
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkFloatArray> radius;
    radius->SetName("Radius");
    vtkNew<vtkIntArray> pointLevel, pointRoot, level, rootId, parent;
    pointLevel->SetName("Level");
    pointRoot->SetName("RootId");
    level->SetName("Level");
    rootId->SetName("RootId");
    parent->SetName("ParentRootId");
    vtkNew<vtkUnsignedCharArray> region;
    region->SetName("StemRegion");
    vtkNew<vtkIntArray> whorl, aboveSoil;
    whorl->SetName("Whorl");
    aboveSoil->SetName("AboveSoil");
    Reading r{ points, lines, radius, pointLevel, pointRoot, level, rootId, parent, region, whorl, aboveSoil };
    int plants = 0;
    std::vector<double> growth; // a plant's "growth-direction" property (vtkRSMLWriter writes it)
    if (vtkXMLDataElement* scene = child(top, "scene"))
      for (int i = 0; i < scene->GetNumberOfNestedElements() && r.error.empty(); ++i)
      {
        vtkXMLDataElement* plant = scene->GetNestedElement(i);
        if (localName(plant) != "plant")
          continue;
        ++plants;
        vtkXMLDataElement* properties = child(plant, "properties");
        if (vtkXMLDataElement* g = properties ? child(properties, "growth-direction") : nullptr)
        {
          double v[3];
          bool ok = true;
          for (int a = 0; a < 3; ++a)
          {
            const char name[2] = { "xyz"[a], 0 };
            const char* value = g->GetAttribute(name);
            ok = ok && value && toporoot::parseFiniteDouble(value, v[a]);
          }
          if (!ok || (v[0] == 0 && v[1] == 0 && v[2] == 0))
          {
            vtkErrorMacro("'" << this->FileName << "' has a growth-direction that is not three finite numbers x, y, z "
                              "(not all 0).");
            return 0;
          }
          if (plants == 1)
            growth.assign(v, v + 3);
        }
        for (int k = 0; k < plant->GetNumberOfNestedElements() && r.error.empty(); ++k)
          if (localName(plant->GetNestedElement(k)) == "root")
            readRoot(plant->GetNestedElement(k), -1, 1, r);
      }
    if (!r.error.empty())
    {
      vtkErrorMacro("'" << this->FileName << "': " << r.error << ".");
      return 0;
    }
    // RSML geometry and diameters are in pixels, <resolution> pixels per
    // <unit> (SmartRoot: inch and 300 for 300 dpi): the output is in the unit.
    vtkXMLDataElement* metadata = child(top, "metadata");
    double pixelsPerUnit = 1;
    if (vtkXMLDataElement* resolution = metadata ? child(metadata, "resolution") : nullptr)
      if (!text(resolution).empty() &&
        (!toporoot::parseFiniteDouble(text(resolution), pixelsPerUnit) || !(pixelsPerUnit > 0)))
      {
        vtkErrorMacro("'" << this->FileName << "' has resolution \"" << toporoot::excerpt(text(resolution))
                          << "\"; RSML's resolution is pixels per unit, a number above 0.");
        return 0;
      }
    if (pixelsPerUnit != 1)
    {
      for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
      {
        double x[3];
        points->GetPoint(p, x);
        points->SetPoint(p, x[0] / pixelsPerUnit, x[1] / pixelsPerUnit, x[2] / pixelsPerUnit);
      }
      for (vtkIdType p = 0; p < radius->GetNumberOfTuples(); ++p)
        radius->SetValue(p, static_cast<float>(radius->GetValue(p) / pixelsPerUnit));
    }
    if (lines->GetNumberOfCells() == 0)
    {
      vtkErrorMacro("'" << this->FileName << "' holds no root with a polyline of two points or more.");
      return 0;
    }
    output->SetPoints(points);
    output->SetLines(lines);
    output->GetPointData()->AddArray(radius);
    output->GetPointData()->AddArray(pointLevel);
    output->GetPointData()->AddArray(pointRoot);
    output->GetCellData()->AddArray(level);
    output->GetCellData()->AddArray(rootId);
    output->GetCellData()->AddArray(parent);
    output->GetCellData()->AddArray(region);
    if (r.whorls)
    {
      output->GetCellData()->AddArray(whorl);
      output->GetCellData()->AddArray(aboveSoil);
    }
    output->GetCellData()->SetActiveScalars("Level");
    vtkFieldData* fd = output->GetFieldData();
    if (!growth.empty() && plants == 1)
    {
      vtkNew<vtkDoubleArray> g;
      g->SetName("GrowthDirection");
      g->SetNumberOfComponents(3);
      g->InsertNextTuple(growth.data());
      fd->AddArray(g);
    }
    for (const char* name : { "unit", "resolution", "software" })
    {
      vtkNew<vtkStringArray> a;
      std::string label = name;
      label[0] = static_cast<char>(std::toupper(label[0]));
      a->SetName(label.c_str());
      a->InsertNextValue(metadata && child(metadata, name) ? text(child(metadata, name)) : "");
      fd->AddArray(a);
    }
    for (const auto& [name, value] : { std::make_pair("Plants", plants), std::make_pair("Roots", r.roots) })
    {
      vtkNew<vtkIntArray> a;
      a->SetName(name);
      a->InsertNextValue(value);
      fd->AddArray(a);
    }
    return 1;
  });
}

#include "vtkRSMLWriter.h"

#include "vtkRootSkeletonData.h"
#include "Version.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <unistd.h>

vtkStandardNewMacro(vtkRSMLWriter);

void vtkRSMLWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Unit: " << this->Unit << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}

int vtkRSMLWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
std::string escape(const std::string& s)
{
  std::string out;
  for (char c : s)
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

const char* levelLabel(int level)
{
  switch (level)
  {
    case 0:
      return "stem";
    case 1:
      return "nodal";
    default:
      return "lateral";
  }
}
} // namespace

void vtkRSMLWriter::WriteData()
{
  this->Succeeded = false;
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  if (this->FileName.empty())
  {
    vtkErrorMacro("No file name: set FileName to the .rsml file to write.");
    return;
  }
  toporoot::RootSkeleton skeleton;
  toporoot::HierarchyResult h;
  std::string error;
  if (!vtkRootSkeletonData::HierarchyToCore(input, skeleton, h, error))
  {
    vtkErrorMacro(<< error);
    return;
  }
  // Whorls and the soil (vtkRootWhorls upstream), written for nodal roots.
  vtkDataArray* whorlCells = input->GetCellData()->GetArray("Whorl");
  vtkDataArray* aboveCells = input->GetCellData()->GetArray("AboveSoil");
  const std::map<int32_t, vtkIdType> cellOf = vtkRootSkeletonData::GetRootCells(input);
  auto cellValue = [&](vtkDataArray* a, int32_t id) {
    const auto c = cellOf.find(id);
    return a && c != cellOf.end() ? static_cast<int>(a->GetComponent(c->second, 0)) : -1;
  };
  std::map<int32_t, std::vector<size_t>> children; // parent id -> roots
  std::map<int32_t, size_t> indexOf;
  for (size_t k = 0; k < h.roots.size(); ++k)
    indexOf[h.roots[k].id] = k;
  std::vector<size_t> top;
  for (size_t k = 0; k < h.roots.size(); ++k)
  {
    const int32_t parent = h.roots[k].parent;
    if (parent >= 0 && indexOf.count(parent))
      children[parent].push_back(k);
    else
      top.push_back(k);
  }

  if (!(this->Resolution > 0) || !std::isfinite(this->Resolution))
  {
    vtkErrorMacro("Resolution is " << this->Resolution << "; it is pixels per unit, a finite number above 0.");
    return;
  }
  // RSML geometry is in pixels: world coordinates times pixels per unit.
  const double scale = this->Resolution;
  std::ostringstream xml;
  // Fixed notation: xs:decimal has no exponents.
  xml.setf(std::ios::fixed);
  xml.precision(7);
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  const std::string key = this->FileName.substr(this->FileName.find_last_of('/') + 1);
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<rsml>\n  <metadata>\n"
      << "    <version>1</version>\n"
      << "    <unit>" << escape(this->Unit) << "</unit>\n"
      << "    <resolution>" << this->Resolution << "</resolution>\n"
      << "    <last-modified>" << stamp << "</last-modified>\n"
      << "    <software>TopoRoot " << toporoot::kVersion << "</software>\n"
      << "    <user>toporoot</user>\n"
      << "    <file-key>" << escape(key) << "</file-key>\n"
      << "    <property-definitions>\n"
      << "      <property-definition><label>level</label><type>integer</type></property-definition>\n"
      << "      <property-definition><label>diameter</label><type>float</type><unit>" << escape(this->Unit)
      << "</unit></property-definition>\n"
      << "      <property-definition><label>growth-direction</label><type>vector</type></property-definition>\n"
      << (whorlCells ? "      <property-definition><label>whorl</label><type>integer</type></property-definition>\n" : "")
      << (aboveCells ? "      <property-definition><label>above-soil</label><type>integer</type></property-definition>\n"
                     : "")
      << "    </property-definitions>\n  </metadata>\n  <scene>\n    <plant id=\"1\" label=\"root system\">\n"
      // The direction the angles are measured against, so that reading the
      // file back gives the same traits.
      << "      <properties><growth-direction x=\"" << h.growth[0] << "\" y=\"" << h.growth[1] << "\" z=\""
      << h.growth[2] << "\"/></properties>\n";
  std::function<void(size_t, int)> writeRoot = [&](size_t k, int depth) {
    const toporoot::HierarchyRoot& r = h.roots[k];
    // Indentation stops growing at 16 levels: deep nesting must not make
    // the file grow with the square of its depth.
    const std::string pad(static_cast<size_t>(6 + 2 * std::min(depth, 16)), ' ');
    xml << pad << "<root id=\"" << r.id << "\" label=\"" << levelLabel(r.level) << "\">\n"
        << pad << "  <properties><level>" << r.level << "</level>";
    // A nodal root's whorl (1 = the top one) and whether it leaves the stem above the soil (1) or below (0).
    if (const int whorl = cellValue(whorlCells, r.id); whorl >= 0)
      xml << "<whorl>" << whorl << "</whorl>";
    if (const int above = cellValue(aboveCells, r.id); above >= 0)
      xml << "<above-soil>" << above << "</above-soil>";
    xml << "</properties>\n"
        << pad << "  <geometry>\n" << pad << "    <polyline>\n";
    for (int32_t q : r.points)
    {
      const auto& p = skeleton.points[q];
      xml << pad << "      <point x=\"" << scale * p[0] << "\" y=\"" << scale * p[1] << "\" z=\"" << scale * p[2]
          << "\"/>\n";
    }
    xml << pad << "    </polyline>\n" << pad << "  </geometry>\n"
        << pad << "  <functions>\n" << pad << "    <function name=\"diameter\" domain=\"polyline\">\n";
    for (int32_t q : r.points)
      xml << pad << "      <sample value=\"" << scale * 2 * skeleton.radius[q] << "\"/>\n";
    xml << pad << "    </function>\n" << pad << "  </functions>\n";
    for (size_t c : children[r.id])
      writeRoot(c, depth + 1);
    xml << pad << "</root>\n";
  };
  for (size_t k : top)
    writeRoot(k, 0);
  xml << "    </plant>\n  </scene>\n</rsml>\n";

  // Atomically: a temporary file beside the target, then a rename.
  const std::string temporary = this->FileName + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    out << xml.str();
    out.close();
    if (!out)
    {
      std::remove(temporary.c_str());
      vtkErrorMacro("Cannot write '" << this->FileName << "'.");
      return;
    }
  }
  if (std::rename(temporary.c_str(), this->FileName.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    vtkErrorMacro("Cannot write '" << this->FileName << "'.");
    return;
  }
  this->Succeeded = true;
}

#include "TopoRootPly.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace toporoot
{

const std::vector<double>* TopoRootPly::property(const std::string& name) const
{
  for (size_t k = 0; k < this->vertexProperties.size() && k < this->vertexValues.size(); ++k)
    if (this->vertexProperties[k] == name)
      return &this->vertexValues[k];
  return nullptr;
}

TopoRootPly readTopoRootPly(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open '" + path + "'");
  auto fail = [&](const std::string& why) { throw std::runtime_error("'" + path + "' " + why); };
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply")
    fail("is not a PLY file (it does not start with 'ply')");
  TopoRootPly ply;
  std::string element;
  std::vector<std::string> edgeProperties;
  int64_t faces = 0;
  bool ascii = false, ended = false;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format")
    {
      std::string kind;
      words >> kind;
      ascii = kind == "ascii";
      if (!ascii)
        fail("is a binary PLY; only ASCII PLY (as the original TopoRoot writes) is read");
    }
    else if (word == "element")
    {
      int64_t count = -1;
      words >> element >> count;
      if (count < 0)
        fail("has an element without a count: '" + line + "'");
      if (element == "vertex")
        ply.declaredVertices = count;
      else if (element == "edge")
        ply.declaredEdges = count;
      else if (element == "face")
        faces = count;
    }
    else if (word == "property")
    {
      std::string type, name;
      words >> type >> name;
      if (type == "list")
      {
        std::string a, b;
        words >> a >> b;
        name = b;
      }
      if (element == "vertex")
        ply.vertexProperties.push_back(name);
      else if (element == "edge")
        edgeProperties.push_back(name);
    }
    else if (word == "end_header")
    {
      ended = true;
      break;
    }
  }
  if (!ended || !ascii)
    fail("has no complete PLY header (format ascii 1.0 ... end_header)");
  for (const char* axis : { "x", "y", "z" })
    if (std::find(ply.vertexProperties.begin(), ply.vertexProperties.end(), axis) == ply.vertexProperties.end())
      fail(std::string("has no vertex property ") + axis);
  if (edgeProperties.size() < 2 || edgeProperties[0] != "vertex1" || edgeProperties[1] != "vertex2")
    fail("has no edge element with properties vertex1 and vertex2");
  if (faces > 0)
    fail("holds faces; a TopoRoot skeleton PLY has vertices and edges only");
  ply.vertexValues.assign(ply.vertexProperties.size(), std::vector<double>(ply.declaredVertices));
  for (int64_t v = 0; v < ply.declaredVertices; ++v)
    for (size_t k = 0; k < ply.vertexProperties.size(); ++k)
      if (!(in >> ply.vertexValues[k][v]))
        fail("ends (or holds a non-number) in vertex " + std::to_string(v) + " of the " +
          std::to_string(ply.declaredVertices) + " its header declares");
  for (int64_t e = 0; e < ply.declaredEdges; ++e)
  {
    int64_t a, b;
    if (!(in >> a >> b))
      fail("ends (or holds a non-number) in edge " + std::to_string(e) + " of the " +
        std::to_string(ply.declaredEdges) + " its header declares");
    for (size_t extra = 2; extra < edgeProperties.size(); ++extra)
    {
      double ignored;
      in >> ignored;
    }
    if (a < 0 || b < 0 || a >= ply.declaredVertices || b >= ply.declaredVertices)
      fail("has edge " + std::to_string(e) + " to a vertex that does not exist");
    ply.edges.push_back({ static_cast<int32_t>(a), static_cast<int32_t>(b) });
  }
  return ply;
}

std::string annotationPathFor(const std::string& plyPath)
{
  const std::string stem =
    plyPath.size() > 4 && plyPath.substr(plyPath.size() - 4) == ".ply" ? plyPath.substr(0, plyPath.size() - 4) : plyPath;
  return stem + "-annotations.txt";
}

TopoRootAnnotations readTopoRootAnnotations(const std::string& path, int64_t vertices)
{
  TopoRootAnnotations a;
  std::ifstream in(path);
  if (!in)
    return a;
  a.present = true;
  auto fail = [&](const std::string& why) { throw std::runtime_error("'" + path + "' " + why); };
  auto ids = [&](const std::string& line) {
    std::istringstream words(line);
    std::vector<int32_t> out;
    int64_t id;
    while (words >> id)
    {
      if (id < 0 || id >= vertices)
        fail("refers to vertex " + std::to_string(id) + ", which the skeleton does not have");
      out.push_back(static_cast<int32_t>(id));
    }
    return out;
  };
  std::string line;
  if (!std::getline(in, line) || line.rfind("TopoRoot Annotation File", 0) != 0)
    fail("is not a TopoRoot annotation file");
  std::string section;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (!line.empty() && line.back() == ':')
    {
      section = line;
      continue;
    }
    if (line.rfind("Stem path:", 0) == 0 || line.rfind("Stem region:", 0) == 0 || line.rfind("Roots:", 0) == 0)
    {
      section = line.substr(0, line.find(':') + 1);
      continue;
    }
    if (section == "Stem path:")
      a.stemPath = ids(line);
    else if (section == "Stem region:")
      a.stemRegion = ids(line);
    else if (section == "Roots:")
    {
      std::istringstream words(line);
      int32_t level;
      if (!(words >> level))
        continue;
      std::string members;
      if (!std::getline(in, members))
        fail("ends inside its list of roots");
      a.roots.push_back({ level, ids(members) });
      ++a.rootsPerLevel[level];
    }
    else if (line.rfind("Whorls", 0) == 0 || line.rfind("Nodal roots", 0) == 0 || line.rfind("Plane", 0) == 0)
      section = line;
  }
  return a;
}

} // namespace toporoot

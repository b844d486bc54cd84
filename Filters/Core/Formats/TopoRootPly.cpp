#include "TopoRootPly.h"

#include "Excerpt.h"
#include "StrictNumbers.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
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
  bool ascii = false, ended = false, sawVertex = false;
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
      std::string countText, rest;
      words >> element >> countText;
      if (!parseInteger(countText, count) || count < 0 || (words >> rest))
        fail("has an element without a count: '" + excerpt(line, 60) + "'");
      if (element == "vertex")
        ply.declaredVertices = count;
      else if (element == "edge" && sawVertex)
        ply.declaredEdges = count;
      else if (element == "face")
        faces = count;
      else if (count > 0)
        fail("holds " + (element == "edge" ? std::string("edges before its vertices") : "a '" + excerpt(element) +
          "' element") + "; a TopoRoot skeleton PLY has vertices, then edges");
      sawVertex = sawVertex || element == "vertex";
    }
    else if (word == "property")
    {
      std::string type, name;
      words >> type >> name;
      if (type == "list" && element != "face")
        fail("has a list property in its " + excerpt(element) + " element ('" + excerpt(line, 60) +
          "'); a TopoRoot skeleton PLY has none");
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
  // Counts are checked against what the body can hold before anything is
  // allocated: each number takes at least two bytes (a digit, a blank).
  const std::streamoff bodyStart = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff bodyBytes = std::max<std::streamoff>(0, std::streamoff(in.tellg()) - bodyStart);
  in.seekg(bodyStart);
  if (ply.declaredVertices > std::numeric_limits<int32_t>::max())
    fail("declares " + std::to_string(ply.declaredVertices) + " vertices, more than TopoRoot indexes (2^31 - 1)");
  const double leastBytes = 2.0 * (double(ply.declaredVertices) * double(ply.vertexProperties.size()) +
    double(ply.declaredEdges) * double(edgeProperties.size()));
  if (leastBytes > double(bodyBytes) + 1)
    fail("declares " + std::to_string(ply.declaredVertices) + " vertices and " +
      std::to_string(ply.declaredEdges) + " edges, more than its " + std::to_string(bodyBytes) +
      " bytes after the header can hold");
  std::string token;
  auto next = [&](const char* what, int64_t index, int64_t of) -> const std::string& {
    if (!(in >> token))
      fail("ends in " + std::string(what) + " " + std::to_string(index) + " of the " + std::to_string(of) +
        " its header declares");
    return token;
  };
  ply.vertexValues.assign(ply.vertexProperties.size(), std::vector<double>(ply.declaredVertices));
  for (int64_t v = 0; v < ply.declaredVertices; ++v)
    for (size_t k = 0; k < ply.vertexProperties.size(); ++k)
      if (!parseFiniteDouble(next("vertex", v, ply.declaredVertices), ply.vertexValues[k][v]))
        fail("has '" + excerpt(token) + "' for " + excerpt(ply.vertexProperties[k]) + " of vertex " + std::to_string(v) +
          ", which is not a finite number");
  if (const std::vector<double>* levels = ply.property("level"))
    for (size_t v = 0; v < levels->size(); ++v)
    {
      const double l = (*levels)[v];
      if (l != std::floor(l) || l < -1 || l > std::numeric_limits<int32_t>::max())
      {
        std::ostringstream shown;
        shown << l;
        fail("has level " + shown.str() + " at vertex " + std::to_string(v) +
          "; a level is a whole number of at least -1");
      }
    }
  ply.edges.reserve(static_cast<size_t>(ply.declaredEdges));
  for (int64_t e = 0; e < ply.declaredEdges; ++e)
  {
    int64_t ends[2] = { 0, 0 };
    for (int64_t& end : ends)
      if (!parseInteger(next("edge", e, ply.declaredEdges), end))
        fail("has '" + excerpt(token) + "' for a vertex of edge " + std::to_string(e) + ", which is not a vertex index");
    for (size_t extra = 2; extra < edgeProperties.size(); ++extra)
    {
      double ignored;
      if (!parseDouble(next("edge", e, ply.declaredEdges), ignored))
        fail("has '" + excerpt(token) + "' for " + excerpt(edgeProperties[extra]) + " of edge " + std::to_string(e) +
          ", which is not a number");
    }
    const int64_t a = ends[0], b = ends[1];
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
    std::string word;
    while (words >> word)
    {
      int64_t id = -1;
      if (!parseInteger(word, id))
        fail("has '" + excerpt(word) + "' in a list of vertex ids");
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
      std::string word, rest;
      if (!(words >> word))
        continue;
      int64_t level = -1;
      // A level is at most the number of vertices (a chain of one-vertex roots).
      if (!parseInteger(word, level) || (words >> rest) || level < 0 || level > vertices)
        fail("has '" + excerpt(line) + "' where a root's level (a whole number from 0 to the number of vertices) belongs");
      std::string members;
      if (!std::getline(in, members))
        fail("ends inside its list of roots");
      a.roots.push_back({ static_cast<int32_t>(level), ids(members) });
      ++a.rootsPerLevel[static_cast<int32_t>(level)];
    }
    else if (line.rfind("Whorls", 0) == 0 || line.rfind("Nodal roots", 0) == 0 || line.rfind("Plane", 0) == 0)
      section = line;
  }
  return a;
}

} // namespace toporoot

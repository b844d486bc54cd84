#include "Measurement.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace toporootbench
{
namespace
{
std::string quoted(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c;
  }
  return out + "\"";
}

void resetPeakRss()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}
} // namespace

double peakRssMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      std::istringstream s(line.substr(6));
      double kib = 0;
      s >> kib;
      return kib / 1024.0;
    }
  }
  return -1;
}

Measurement::Measurement(std::string name, std::string input, int64_t voxels)
  : Name(std::move(name))
  , Input(std::move(input))
  , Voxels(voxels)
{
  resetPeakRss();
  this->Start = std::chrono::steady_clock::now();
}

void Measurement::set(const std::string& key, double value)
{
  std::ostringstream s;
  s << std::setprecision(10) << value;
  this->Fields.emplace_back(key, s.str());
}

void Measurement::set(const std::string& key, const std::string& value)
{
  this->Fields.emplace_back(key, quoted(value));
}

double Measurement::seconds() const
{
  if (this->Elapsed >= 0)
    return this->Elapsed;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
}

void Measurement::finish()
{
  this->Elapsed = this->seconds();
  std::ostringstream line;
  line << std::setprecision(6) << "{\"name\": " << quoted(this->Name)
       << ", \"input\": " << quoted(this->Input) << ", \"voxels\": " << this->Voxels
       << ", \"seconds\": " << this->Elapsed << ", \"peak_rss_mib\": " << peakRssMiB();
  for (const auto& f : this->Fields)
    line << ", " << quoted(f.first) << ": " << f.second;
  line << "}";
  std::cout << line.str() << std::endl;
}

} // namespace toporootbench

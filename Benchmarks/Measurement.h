// One benchmark measurement: wall time and peak resident memory, as JSON.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace toporootbench
{

/// Starts timing at construction and resets the process' peak-RSS counter
/// (Linux clear_refs), so the peak reported is the peak of this measurement.
class Measurement
{
public:
  Measurement(std::string name, std::string input, int64_t voxels);

  /// Extra fields for the JSON line (numbers or strings).
  void set(const std::string& key, double value);
  void set(const std::string& key, const std::string& value);

  /// Stops the clock and prints the JSON line on stdout.
  void finish();
  double seconds() const;

private:
  std::string Name;
  std::string Input;
  int64_t Voxels;
  std::chrono::steady_clock::time_point Start;
  double Elapsed = -1;
  std::vector<std::pair<std::string, std::string>> Fields;
};

/// Peak resident set size of this process in MiB (VmHWM).
double peakRssMiB();

} // namespace toporootbench

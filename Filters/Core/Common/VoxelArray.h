// A per-voxel result buffer that a caller can take over without a copy.
#pragma once

#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <vector>

namespace toporoot
{

/// Like std::vector<T> for a fixed number of voxels, but its memory comes
/// from std::malloc and release() hands it over: the VTK filters adopt it as
/// an array's buffer (VTK_DATA_ARRAY_FREE), so an output of hundreds of MB
/// is never copied and never exists twice.
template <typename T>
class VoxelArray
{
  static_assert(std::is_trivially_copyable<T>::value, "voxel values are plain numbers");

public:
  VoxelArray() = default;
  /// `count` values, all `value`.
  VoxelArray(size_t count, T value)
    : VoxelArray(uninitialised(count))
  {
    for (size_t i = 0; i < count; ++i)
      this->Values[i] = value;
  }
  /// `count` values to be written by the caller before they are read.
  static VoxelArray uninitialised(size_t count)
  {
    VoxelArray a;
    if (count > 0)
    {
      a.Values = static_cast<T*>(std::malloc(count * sizeof(T)));
      if (!a.Values)
        throw std::bad_alloc();
      a.Count = count;
    }
    return a;
  }
  VoxelArray(VoxelArray&& other) noexcept { this->swap(other); }
  VoxelArray& operator=(VoxelArray&& other) noexcept
  {
    VoxelArray moved(std::move(other));
    this->swap(moved);
    return *this;
  }
  VoxelArray(const VoxelArray& other)
    : VoxelArray(uninitialised(other.Count))
  {
    if (other.Count > 0)
      std::memcpy(this->Values, other.Values, other.Count * sizeof(T));
  }
  VoxelArray& operator=(const VoxelArray& other)
  {
    VoxelArray copy(other);
    this->swap(copy);
    return *this;
  }
  ~VoxelArray() { std::free(this->Values); }

  size_t size() const { return this->Count; }
  bool empty() const { return this->Count == 0; }
  T* data() { return this->Values; }
  const T* data() const { return this->Values; }
  T& operator[](size_t i) { return this->Values[i]; }
  const T& operator[](size_t i) const { return this->Values[i]; }
  T* begin() { return this->Values; }
  T* end() { return this->Values + this->Count; }
  const T* begin() const { return this->Values; }
  const T* end() const { return this->Values + this->Count; }

  /// The buffer, now the caller's to std::free; this array becomes empty.
  T* release()
  {
    T* values = this->Values;
    this->Values = nullptr;
    this->Count = 0;
    return values;
  }
  std::vector<T> toVector() const { return std::vector<T>(this->begin(), this->end()); }

  friend bool operator==(const VoxelArray& a, const std::vector<T>& b)
  {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
  }
  friend bool operator==(const std::vector<T>& b, const VoxelArray& a) { return a == b; }

private:
  void swap(VoxelArray& other) noexcept
  {
    std::swap(this->Values, other.Values);
    std::swap(this->Count, other.Count);
  }
  T* Values = nullptr;
  size_t Count = 0;
};

} // namespace toporoot

// A read-only view of per-voxel values in the type they were read in.
#pragma once

#include <cstdint>
#include <stdexcept>

namespace toporoot
{

/// Scans are 8- or 16-bit; a float copy of a 66 M-voxel scan is 265 MB that
/// nothing needs. The algorithms read intensities through this view: one
/// value at a time as float (the fronts' keys, the geometric cost), or whole
/// passes with visit(), which calls `f(const T* values)` with the real type
/// so that the loop is compiled for it. Values are always compared as float
/// (cast each one in a visit() loop): the automatic thresholds come from a
/// float histogram, and a double voxel that rounds up in float must still
/// reach the threshold of its own bin. (Exact for integers up to 2^24.)
/// Implicit from a pointer of any of the supported types, so
/// `simplifyTopology(floats.data(), ...)` still reads.
class ScalarField
{
public:
  enum class Type : uint8_t
  {
    None,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Float32,
    Float64
  };

  ScalarField() = default;
  ScalarField(std::nullptr_t) {}
  ScalarField(const int8_t* v) : Data(v), Kind(v ? Type::Int8 : Type::None) {}
  ScalarField(const uint8_t* v) : Data(v), Kind(v ? Type::UInt8 : Type::None) {}
  ScalarField(const int16_t* v) : Data(v), Kind(v ? Type::Int16 : Type::None) {}
  ScalarField(const uint16_t* v) : Data(v), Kind(v ? Type::UInt16 : Type::None) {}
  ScalarField(const int32_t* v) : Data(v), Kind(v ? Type::Int32 : Type::None) {}
  ScalarField(const uint32_t* v) : Data(v), Kind(v ? Type::UInt32 : Type::None) {}
  ScalarField(const float* v) : Data(v), Kind(v ? Type::Float32 : Type::None) {}
  ScalarField(const double* v) : Data(v), Kind(v ? Type::Float64 : Type::None) {}

  bool empty() const { return this->Kind == Type::None; }
  explicit operator bool() const { return !this->empty(); }
  Type type() const { return this->Kind; }
  const void* data() const { return this->Data; }

  /// `f(const T* values)` for the stored type T; its result is returned.
  template <typename F>
  decltype(auto) visit(F&& f) const
  {
    switch (this->Kind)
    {
      case Type::Int8:
        return f(static_cast<const int8_t*>(this->Data));
      case Type::UInt8:
        return f(static_cast<const uint8_t*>(this->Data));
      case Type::Int16:
        return f(static_cast<const int16_t*>(this->Data));
      case Type::UInt16:
        return f(static_cast<const uint16_t*>(this->Data));
      case Type::Int32:
        return f(static_cast<const int32_t*>(this->Data));
      case Type::UInt32:
        return f(static_cast<const uint32_t*>(this->Data));
      case Type::Float32:
        return f(static_cast<const float*>(this->Data));
      case Type::Float64:
        return f(static_cast<const double*>(this->Data));
      case Type::None:
        break;
    }
    throw std::logic_error("reading values of an empty scalar field");
  }

  /// Value `i` as float (as the algorithms always compared it; exact for
  /// integers up to 2^24).
  float operator[](int64_t i) const
  {
    return this->visit([i](const auto* v) { return static_cast<float>(v[i]); });
  }

private:
  const void* Data = nullptr;
  Type Kind = Type::None;
};

} // namespace toporoot

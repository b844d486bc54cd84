#include "vtkTopoRootImageInput.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkTopoRootArrayRange.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

namespace
{
std::string arrayName(vtkDataArray* a)
{
  return a->GetName() ? std::string("'") + a->GetName() + "'" : std::string("(unnamed)");
}

// Calls `typed(values, n)` with the buffer in its own type when the array is
// a plain contiguous one of a numeric type (all arrays our readers make), and
// `generic()` otherwise (bit arrays, implicit and structure-of-arrays
// layouts), so that no array is silently skipped.
template <typename Typed, typename Generic>
void dispatch(vtkDataArray* array, Typed&& typed, Generic&& generic)
{
  const vtkIdType n = array->GetNumberOfTuples();
  if (array->HasStandardMemoryLayout())
  {
    switch (array->GetDataType())
    {
      vtkTemplateMacro(typed(static_cast<const VTK_TT*>(array->GetVoidPointer(0)), n); return;);
      default:
        break;
    }
  }
  generic();
}

// Applies `visit(index, value)` to every value (as double).
template <typename Visit>
void forEachValue(vtkDataArray* array, Visit&& visit)
{
  const vtkIdType n = array->GetNumberOfTuples();
  dispatch(
    array,
    [&](const auto* values, vtkIdType count) {
      for (vtkIdType i = 0; i < count; ++i)
        visit(i, static_cast<double>(values[i]));
    },
    [&] {
      for (vtkIdType i = 0; i < n; ++i)
        visit(i, array->GetComponent(i, 0));
    });
}

// mask[i] = values[i] >= threshold, compared in the values' own type for
// integers (v >= t is v >= ceil(t) for a whole number v), which the compiler
// turns into a vector loop; a 530 M-voxel scan is thresholded in a few tenths.
template <typename T>
void thresholdTyped(const T* values, vtkIdType n, double threshold, uint8_t* mask)
{
  if constexpr (std::is_integral<T>::value)
  {
    const double bound = std::ceil(threshold);
    // 64-bit maxima round up to 2^63 / 2^64 as doubles: a bound equal to
    // that is already above every value (and would not convert back).
    const double top = static_cast<double>(std::numeric_limits<T>::max());
    const bool aboveAll = std::numeric_limits<T>::digits <= std::numeric_limits<double>::digits
      ? bound > top
      : bound >= top;
    if (aboveAll)
    {
      std::fill(mask, mask + n, uint8_t(0));
      return;
    }
    const T t = bound <= static_cast<double>(std::numeric_limits<T>::lowest())
      ? std::numeric_limits<T>::lowest()
      : static_cast<T>(bound);
    for (vtkIdType i = 0; i < n; ++i)
      mask[i] = values[i] >= t;
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
      mask[i] = static_cast<double>(values[i]) >= threshold;
  }
}
} // namespace

vtkTopoRootImageInput::vtkTopoRootImageInput(
  vtkImageData* image, vtkDataArray* scalars, int association, int connectivity)
  : Scalars(scalars)
{
  if (connectivity != 6 && connectivity != 26)
  {
    this->Error = "Connectivity must be 6 or 26, not " + std::to_string(connectivity) + ".";
    return;
  }
  this->Connectivity = toporoot::connectivityFromInt(connectivity);
  if (!image)
  {
    this->Error = "The input is not an image (vtkImageData).";
    return;
  }
  if (!scalars)
  {
    vtkPointData* pd = image->GetPointData();
    scalars = pd->GetScalars() ? pd->GetScalars()
                               : (pd->GetNumberOfArrays() == 1 ? pd->GetArray(0) : nullptr);
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    this->Scalars = scalars;
  }
  if (!scalars)
  {
    this->Error = "The input image has no scalar array to process; select a point-data array.";
    return;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    std::ostringstream s;
    s << "Array " << arrayName(scalars) << " has " << scalars->GetNumberOfComponents()
      << " components; a single-component (grayscale or mask) array is needed.";
    this->Error = s.str();
    return;
  }
  int dims[3];
  image->GetDimensions(dims);
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  if (cells)
  {
    for (int& d : dims)
      d = d > 1 ? d - 1 : d;
  }
  this->Dims = { dims[0], dims[1], dims[2] };
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    this->Error = "The image is " + this->Dims.toString() +
      " voxels: a 3D image (at least 2 voxels along each axis) is needed.";
    return;
  }
  if (scalars->GetNumberOfTuples() != this->Dims.voxelCount())
  {
    this->Error = "Array " + arrayName(scalars) + " does not have one value per voxel.";
    return;
  }
  this->ScanValues();
}

void vtkTopoRootImageInput::ScanValues()
{
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  bool nan = false, infinite = false;
  auto take = [&](double v) {
    nan = nan || std::isnan(v);
    infinite = infinite || std::isinf(v);
    if (std::isfinite(v))
    {
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  };
  dispatch(
    this->Scalars,
    [&](const auto* values, vtkIdType n) {
      using T = std::remove_cv_t<std::remove_pointer_t<decltype(values)>>;
      if constexpr (std::is_integral<T>::value)
      {
        // No NaN or infinity to look for: a plain min/max (vectorised).
        double range[2];
        vtkTopoRootArrayRange::Compute(values, n, range);
        lo = range[0];
        hi = range[1];
      }
      else
      {
        for (vtkIdType i = 0; i < n; ++i)
          take(static_cast<double>(values[i]));
      }
    },
    [&] { forEachValue(this->Scalars, [&](vtkIdType, double v) { take(v); }); });
  if (nan)
  {
    this->Error = "Array " + arrayName(this->Scalars) +
      " contains NaN values; replace them (e.g. with the background value) first.";
    return;
  }
  if (infinite)
  {
    this->Error = "Array " + arrayName(this->Scalars) +
      " contains infinite values; clamp them to the data's range first.";
    return;
  }
  this->Minimum = lo;
  this->Maximum = hi;
}

std::vector<uint8_t> vtkTopoRootImageInput::ThresholdMask(double threshold) const
{
  std::vector<uint8_t> mask(static_cast<size_t>(this->Dims.voxelCount()));
  dispatch(
    this->Scalars,
    [&](const auto* values, vtkIdType n) { thresholdTyped(values, n, threshold, mask.data()); },
    [&] {
      forEachValue(this->Scalars, [&](vtkIdType i, double v) { mask[i] = v >= threshold ? 1 : 0; });
    });
  return mask;
}

std::vector<uint8_t> vtkTopoRootImageInput::NonzeroMask() const
{
  std::vector<uint8_t> mask(static_cast<size_t>(this->Dims.voxelCount()));
  forEachValue(this->Scalars, [&](vtkIdType i, double v) { mask[i] = v != 0 ? 1 : 0; });
  return mask;
}

bool vtkTopoRootImageInput::IsBinary() const
{
  if (this->Minimum < 0)
    return false;
  // Any value strictly between 0 and the largest one makes a third value.
  bool binary = true;
  const double top = this->Maximum;
  auto asDoubles = [&] {
    forEachValue(this->Scalars, [&](vtkIdType, double v) { binary = binary && (v == 0 || v == top); });
  };
  dispatch(
    this->Scalars,
    [&](const auto* values, vtkIdType n) {
      using T = std::decay_t<decltype(*values)>;
      // Integers compared in their own type, without a branch: a vector loop
      // (a 4 G-voxel label is checked in a fraction of a second). The maximum
      // is one of the values, so it converts back exactly unless a 64-bit
      // value lies beyond a double's 2^53.
      if constexpr (std::is_integral<T>::value)
      {
        if (sizeof(T) < 8 || top < 9007199254740992.0)
        {
          const T t = static_cast<T>(top);
          unsigned other = 0;
          for (vtkIdType i = 0; i < n; ++i)
            other |= static_cast<unsigned>(values[i] != 0) & static_cast<unsigned>(values[i] != t);
          binary = other == 0;
          return;
        }
      }
      asDoubles();
    },
    asDoubles);
  return binary;
}

toporoot::ScalarField vtkTopoRootImageInput::Field(std::vector<float>& storage) const
{
  if (this->Scalars->HasStandardMemoryLayout())
  {
    const void* values = this->Scalars->GetVoidPointer(0);
    switch (this->Scalars->GetDataType())
    {
      case VTK_SIGNED_CHAR:
        return static_cast<const int8_t*>(values);
      case VTK_CHAR: // plain char: signed on the platforms we build for, checked here
        if (std::numeric_limits<char>::is_signed)
          return static_cast<const int8_t*>(values);
        return static_cast<const uint8_t*>(values);
      case VTK_UNSIGNED_CHAR:
        return static_cast<const uint8_t*>(values);
      case VTK_SHORT:
        return static_cast<const int16_t*>(values);
      case VTK_UNSIGNED_SHORT:
        return static_cast<const uint16_t*>(values);
      case VTK_INT:
        return static_cast<const int32_t*>(values);
      case VTK_UNSIGNED_INT:
        return static_cast<const uint32_t*>(values);
      case VTK_FLOAT:
        return static_cast<const float*>(values);
      case VTK_DOUBLE:
        return static_cast<const double*>(values);
      default:
        break;
    }
  }
  storage = this->Intensities();
  return storage.data();
}

std::vector<float> vtkTopoRootImageInput::Intensities() const
{
  std::vector<float> values(static_cast<size_t>(this->Dims.voxelCount()));
  forEachValue(this->Scalars, [&](vtkIdType i, double v) { values[i] = static_cast<float>(v); });
  return values;
}

std::string vtkTopoRootImageInput::CheckThreshold(const char* name, double threshold) const
{
  std::ostringstream s;
  if (!std::isfinite(threshold))
  {
    s << name << " must be a finite number.";
  }
  else if (threshold > this->Maximum)
  {
    s << name << " = " << threshold << " is above the largest value " << this->Maximum
      << " of array " << arrayName(this->Scalars) << ", so the shape would be empty.";
  }
  else if (threshold <= this->Minimum && this->Minimum < this->Maximum)
  {
    s << name << " = " << threshold << " is at or below the smallest value " << this->Minimum
      << " of array " << arrayName(this->Scalars) << ", so every voxel would be in the shape.";
  }
  else if (this->Minimum == this->Maximum)
  {
    s << "Array " << arrayName(this->Scalars) << " is constant (" << this->Minimum
      << "): there is no shape to separate from the background.";
  }
  return s.str();
}

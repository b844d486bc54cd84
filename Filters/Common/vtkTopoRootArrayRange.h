/**
 * @class   vtkTopoRootArrayRange
 * @brief   Stores the value range of a filter's output array where VTK looks first.
 *
 * VTK computes an array's range on demand (the XML writers put it in every
 * file, ParaView colours by it) and caches the result in the array's
 * information. Its generic loop takes about 1 s per 66 M voxels, as long as
 * a whole simplification phase; a plain loop over the buffer takes a few
 * hundredths of that. Filters call Store() on their large outputs, so the
 * range is computed once, fast, and stays valid until the array is modified.
 */
#ifndef vtkTopoRootArrayRange_h
#define vtkTopoRootArrayRange_h

#include "TopoRootFiltersCommonModule.h" // for export macro
#include "vtkType.h"                        // for vtkIdType

#include <cmath>
#include <limits>
#include <type_traits>

class vtkDataArray;

class TOPOROOTFILTERSCOMMON_EXPORT vtkTopoRootArrayRange
{
public:
  /// For a single-component array in contiguous memory: stores its range
  /// (NaN skipped, as VTK does) as the cached component range. Other arrays
  /// are left to VTK.
  static void Store(vtkDataArray* array);

  /// Smallest and largest of `n` values into `range`, NaN skipped; false
  /// when there is no number among them. A plain loop the compiler
  /// vectorises for integer types.
  template <typename T>
  static bool Compute(const T* values, vtkIdType n, double range[2])
  {
    T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
    bool any = n > 0;
    if constexpr (std::is_floating_point<T>::value)
    {
      any = false;
      for (vtkIdType i = 0; i < n; ++i)
        if (!std::isnan(values[i]))
        {
          lo = values[i] < lo ? values[i] : lo;
          hi = values[i] > hi ? values[i] : hi;
          any = true;
        }
    }
    else
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        lo = values[i] < lo ? values[i] : lo;
        hi = values[i] > hi ? values[i] : hi;
      }
    }
    range[0] = static_cast<double>(lo);
    range[1] = static_cast<double>(hi);
    return any;
  }
};

#endif

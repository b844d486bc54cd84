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

#include "TopoRootFiltersTopologyModule.h" // for export macro

class vtkDataArray;

class TOPOROOTFILTERSTOPOLOGY_EXPORT vtkTopoRootArrayRange
{
public:
  /// For a single-component array in contiguous memory: stores its range
  /// (NaN skipped, as VTK does) as the cached component range. Other arrays
  /// are left to VTK.
  static void Store(vtkDataArray* array);
};

#endif

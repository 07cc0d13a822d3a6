/**
 * @file   vtkBTFMetrics.h
 * @brief  How a vtkbtf filter reports a measured figure in its output.
 *
 * Filters put what they measured (times, errors, counts) into their
 * output's field data as one-value double arrays under names they declare;
 * these helpers make such an array and time a stage, so that every filter
 * does it the same way. Header only and not wrapped.
 */

#ifndef vtkBTFMetrics_h
#define vtkBTFMetrics_h

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkSmartPointer.h"

#include <chrono>

namespace vtkBTFMetrics
{
// Wall seconds from start to now.
inline double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A one-value double array named name.
inline vtkSmartPointer<vtkDoubleArray> Value(const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->InsertNextValue(value);
  return array;
}

// Adds Value(name, value) to fieldData.
inline void Add(vtkFieldData* fieldData, const char* name, double value)
{
  fieldData->AddArray(Value(name, value));
}
}

#endif

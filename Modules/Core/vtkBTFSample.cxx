#include "vtkBTFSample.h"

#include "vtkBTFAngularGrid.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>

#ifndef _WIN32
#include <unistd.h>
#endif

vtkStandardNewMacro(vtkBTFSample);

namespace
{
// Bytes of physical memory, or 0 if the system does not say.
vtkTypeInt64 PhysicalMemory()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageSize > 0 && pages <= std::numeric_limits<vtkTypeInt64>::max() / pageSize)
  {
    return static_cast<vtkTypeInt64>(pages) * pageSize;
  }
#endif
  return 0;
}
}

//------------------------------------------------------------------------------
std::string vtkBTFSample::CheckDirections(vtkDataArray* array, const char* name, vtkIdType count)
{
  std::ostringstream msg;
  if (!array)
  {
    msg << name << " is missing";
    return msg.str();
  }
  const vtkIdType tuples = array->GetNumberOfTuples();
  if (array->GetNumberOfComponents() != 3 || (count >= 0 ? tuples != count : tuples < 1))
  {
    msg << name << " has " << tuples << " x " << array->GetNumberOfComponents()
        << " values, expected " << (count >= 0 ? std::to_string(count) : std::string("at least 1"))
        << " x 3";
    return msg.str();
  }
  for (vtkIdType k = 0; k < tuples; ++k)
  {
    double d[3];
    array->GetTuple(k, d);
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!std::isfinite(length) || std::abs(length - 1.0) > 1e-4)
    {
      msg << name << "[" << k << "] = (" << d[0] << ", " << d[1] << ", " << d[2]
          << ") is not a unit vector";
      return msg.str();
    }
    if (d[2] < -1e-6)
    {
      msg << name << "[" << k << "] = (" << d[0] << ", " << d[1] << ", " << d[2]
          << ") is below the horizon";
      return msg.str();
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkBTFSample::SetOutputInformation(vtkInformation* outInfo, int x, int y, vtkIdType m)
{
  const int extent[6] = { 0, x - 1, 0, y - 1, 0,
    static_cast<int>(std::min<vtkIdType>(m, VTK_INT_MAX)) - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 3);
}

//------------------------------------------------------------------------------
vtkFloatArray* vtkBTFSample::GetBTFArray(vtkImageData* sample)
{
  return sample ? vtkFloatArray::SafeDownCast(sample->GetPointData()->GetArray(BTF_ARRAY()))
                : nullptr;
}

//------------------------------------------------------------------------------
std::string vtkBTFSample::Validate(vtkImageData* sample)
{
  if (!sample)
  {
    return "no sample (null vtkImageData)";
  }
  int dims[3];
  sample->GetDimensions(dims);
  std::ostringstream msg;
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    msg << "the sample's dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " are empty";
    return msg.str();
  }
  vtkDataArray* btf = sample->GetPointData()->GetArray(BTF_ARRAY());
  if (!btf)
  {
    return "the sample has no point data array BTF";
  }
  if (!vtkFloatArray::SafeDownCast(btf))
  {
    msg << "the BTF array is of type " << btf->GetDataTypeAsString() << ", expected float";
    return msg.str();
  }
  const vtkIdType m = dims[2];
  const vtkIdType texels = static_cast<vtkIdType>(dims[0]) * dims[1];
  const vtkIdType expected = texels * m;
  if (btf->GetNumberOfComponents() != 3 || btf->GetNumberOfTuples() != expected)
  {
    msg << "the BTF array has " << btf->GetNumberOfTuples() << " tuples of "
        << btf->GetNumberOfComponents() << " components, expected " << expected << " of 3";
    return msg.str();
  }
  const float* values = vtkFloatArray::SafeDownCast(btf)->GetPointer(0);
  const float* end = values + 3 * expected;
  const float* bad = std::find_if(values, end, [](float v) { return !std::isfinite(v); });
  if (bad != end)
  {
    const vtkIdType index = bad - values, tuple = index / 3;
    const vtkIdType k = tuple / texels, texel = tuple % texels;
    msg << "the sample has a non-finite value (" << *bad << ") at texel (" << texel % dims[0]
        << ", " << texel / dims[0] << "), image " << k << ", channel " << index % 3;
    return msg.str();
  }
  return ValidateDirections(sample->GetFieldData(), m);
}

//------------------------------------------------------------------------------
std::string vtkBTFSample::ValidateDirections(vtkFieldData* fd, vtkIdType m)
{
  std::ostringstream msg;
  if (!fd)
  {
    return "there is no field data";
  }
  for (const char* name : { VIEW_DIRECTIONS(), LIGHT_DIRECTIONS() })
  {
    std::string problem =
      CheckDirections(fd->GetArray(name), (std::string("the field data array ") + name).c_str(), m);
    if (!problem.empty())
    {
      return problem;
    }
  }
  if (fd->GetAbstractArray(ANGULAR_GRID()))
  {
    vtkNew<vtkBTFAngularGrid> grid;
    if (!grid->ReadFromFieldData(fd))
    {
      return "the AngularGrid array is not 4 positive resolutions";
    }
    if (grid->GetNumberOfImages() != m)
    {
      const int* n = grid->GetResolution();
      msg << "the AngularGrid " << n[0] << " x " << n[1] << " x " << n[2] << " x " << n[3]
          << " has " << grid->GetNumberOfImages() << " images, but the sample has " << m;
      return msg.str();
    }
    vtkDataArray* views = fd->GetArray(VIEW_DIRECTIONS());
    vtkDataArray* lights = fd->GetArray(LIGHT_DIRECTIONS());
    for (vtkIdType k = 0; k < m; ++k)
    {
      double expectedView[3], expectedLight[3], view[3], light[3];
      grid->GetViewDirection(k, expectedView);
      grid->GetLightDirection(k, expectedLight);
      views->GetTuple(k, view);
      lights->GetTuple(k, light);
      for (int c = 0; c < 3; ++c)
      {
        if (std::abs(view[c] - expectedView[c]) > 1e-5 ||
          std::abs(light[c] - expectedLight[c]) > 1e-5)
        {
          msg << "image " << k << " does not have the view and light directions of its "
              << "AngularGrid cell (the grid order is s_v fastest, then t_v, s_l, t_l)";
          return msg.str();
        }
      }
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkBTFSample::CheckSize(vtkTypeInt64 x, vtkTypeInt64 y, vtkTypeInt64 m)
{
  std::ostringstream msg;
  msg << "a sample of " << x << " x " << y << " x " << m << " texels";
  if (x < 1 || y < 1 || m < 1)
  {
    msg << " is empty";
    return msg.str();
  }
  // 3 x y m floats, each factor checked against what is left of the range.
  const vtkTypeInt64 limit = std::numeric_limits<vtkIdType>::max() / 4;
  vtkTypeInt64 values = 3;
  for (const vtkTypeInt64 factor : { x, y, m })
  {
    if (factor > limit / values)
    {
      msg << " has more values than a VTK array holds";
      return msg.str();
    }
    values *= factor;
  }
  const vtkTypeInt64 bytes = 4 * values;
  const vtkTypeInt64 memory = PhysicalMemory();
  if (memory > 0 && bytes > memory)
  {
    msg << " needs " << bytes << " bytes, more than this machine's " << memory
        << " bytes of memory";
    return msg.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkBTFSample::Allocate(vtkImageData* sample, int x, int y, int m)
{
  if (!sample || !CheckSize(x, y, m).empty())
  {
    return false;
  }
  const vtkIdType tuples = static_cast<vtkIdType>(x) * y * m;
  vtkNew<vtkFloatArray> btf;
  try
  {
    btf->SetName(BTF_ARRAY());
    btf->SetNumberOfComponents(3);
    if (!btf->Allocate(3 * tuples))
    {
      return false;
    }
    btf->SetNumberOfTuples(tuples);
    btf->FillValue(0.0f);
    sample->SetDimensions(x, y, m);
    sample->SetSpacing(1.0, 1.0, 1.0);
    sample->SetOrigin(0.0, 0.0, 0.0);
    sample->GetPointData()->RemoveArray(BTF_ARRAY());
    sample->GetPointData()->AddArray(btf);
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFSample::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

// Helpers shared by the Sources tests: images from functions, running a
// source while catching its errors, reading BTF values.
#ifndef BTFSourcesTestUtilities_h
#define BTFSourcesTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <functional>
#include <iostream>
#include <string>

namespace btftest
{
// The number of messages in the text a vtkTest::ErrorObserver gathered:
// VTK starts each error with "ERROR: In " and each warning with
// "Warning: In ".
inline int CountMessages(const std::string& text, const std::string& start = "ERROR: In ")
{
  int count = 0;
  for (auto at = text.find(start); at != std::string::npos; at = text.find(start, at + 1))
  {
    ++count;
  }
  return count;
}

// Update alg; true when the pipeline succeeded. Errors are caught into
// catcher (if given, cleared first) instead of being printed.
inline bool Run(vtkAlgorithm* alg, vtkTest::ErrorObserver* catcher = nullptr)
{
  unsigned long tag = 0, executiveTag = 0;
  if (catcher)
  {
    catcher->Clear();
    tag = alg->AddObserver(vtkCommand::ErrorEvent, catcher);
    executiveTag = alg->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, catcher);
  }
  alg->Modified();
  const int ok = alg->GetExecutive()->Update();
  if (catcher)
  {
    alg->RemoveObserver(tag);
    alg->GetExecutive()->RemoveObserver(executiveTag);
  }
  return ok != 0;
}

// True when updating alg fails with an error whose message contains
// expected; otherwise says on std::cerr what came instead.
inline bool FailsWith(vtkAlgorithm* alg, const char* expected)
{
  vtkNew<vtkTest::ErrorObserver> errors;
  if (Run(alg, errors) || errors->GetErrorMessage().find(expected) == std::string::npos)
  {
    std::cerr << "expected an error with \"" << expected << "\", got: " << errors->GetErrorMessage()
              << "\n";
    return false;
  }
  return true;
}

// A 2D image of nx x ny pixels and nc float components, value(x, y, c) at
// pixel (x, y).
inline vtkSmartPointer<vtkImageData> MakeImage(
  int nx, int ny, int nc, const std::function<double(int, int, int)>& value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, 1);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetNumberOfComponents(nc);
  values->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      for (int c = 0; c < nc; ++c)
      {
        values->SetComponent(static_cast<vtkIdType>(y) * nx + x, c, value(x, y, c));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// BTF value of channel c at texel (i, j) of image k.
inline double Value(vtkImageData* sample, vtkIdType k, int i, int j, int c)
{
  int dims[3];
  sample->GetDimensions(dims);
  vtkDataArray* btf = sample->GetPointData()->GetArray("BTF");
  const vtkIdType id = (k * dims[1] + j) * dims[0] + i;
  return btf->GetComponent(id, c);
}

// An M x 3 direction array from a flat list.
inline vtkSmartPointer<vtkDoubleArray> Directions(std::initializer_list<double> xyz)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetNumberOfComponents(3);
  for (double v : xyz)
  {
    a->InsertNextValue(v);
  }
  return a;
}
}

#endif

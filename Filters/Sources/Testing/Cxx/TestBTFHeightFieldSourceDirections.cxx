// An explicit list of (view, light) pairs: M is the list's length, the
// directions are copied, there is no AngularGrid, values agree with the grid
// run for the same directions, and directions on the horizon give 0.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"

#include <iostream>
#include <vector>

int TestBTFHeightFieldSourceDirections(int, char*[])
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToBean();
  source->SetTextureSize(16, 12);
  source->SetAngularResolution(2, 3, 3, 2);
  source->SetRaysPerTexel(2);
  if (!btftest::Run(source))
  {
    std::cerr << "the grid run failed\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkImageData> gridSample;
  gridSample->DeepCopy(source->GetOutput());
  vtkNew<vtkBTFAngularGrid> grid;
  if (!grid->ReadFrom(gridSample) || grid->GetNumberOfImages() != 36 ||
    gridSample->GetDimensions()[2] != 36)
  {
    std::cerr << "the grid run has no 2 x 3 x 3 x 2 AngularGrid\n";
    return EXIT_FAILURE;
  }
  vtkDataArray* gridViews = gridSample->GetFieldData()->GetArray("ViewDirections");
  vtkDataArray* gridLights = gridSample->GetFieldData()->GetArray("LightDirections");

  // Some images of the grid, one twice, in another order; then a view and
  // a light on the horizon.
  const std::vector<vtkIdType> picked = { 35, 0, 7, 19, 7, 22 };
  vtkNew<vtkDoubleArray> views, lights;
  views->SetNumberOfComponents(3);
  lights->SetNumberOfComponents(3);
  for (vtkIdType k : picked)
  {
    views->InsertNextTuple(gridViews->GetTuple(k));
    lights->InsertNextTuple(gridLights->GetTuple(k));
  }
  views->InsertNextTuple3(1.0, 0.0, 0.0);
  lights->InsertNextTuple(gridLights->GetTuple(3));
  views->InsertNextTuple(gridViews->GetTuple(3));
  lights->InsertNextTuple3(0.0, -1.0, 0.0);
  source->SetViewDirections(views);
  source->SetLightDirections(lights);
  if (!btftest::Run(source))
  {
    std::cerr << "the list run failed\n";
    return EXIT_FAILURE;
  }
  vtkImageData* sample = source->GetOutput();
  const vtkIdType m = static_cast<vtkIdType>(picked.size()) + 2;
  int dims[3];
  sample->GetDimensions(dims);
  if (dims[0] != 16 || dims[1] != 12 || dims[2] != m)
  {
    std::cerr << "dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]
              << ", expected 16 x 12 x " << m << "\n";
    return EXIT_FAILURE;
  }
  const std::string problem = vtkBTFSample::Validate(sample);
  if (!problem.empty() || sample->GetFieldData()->GetArray("AngularGrid"))
  {
    std::cerr << "invalid list sample (" << problem << ") or it has an AngularGrid\n";
    return EXIT_FAILURE;
  }
  bool ok = true;
  vtkDataArray* outViews = sample->GetFieldData()->GetArray("ViewDirections");
  vtkDataArray* outLights = sample->GetFieldData()->GetArray("LightDirections");
  for (vtkIdType k = 0; k < m; ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (outViews->GetComponent(k, c) != views->GetComponent(k, c) ||
        outLights->GetComponent(k, c) != lights->GetComponent(k, c))
      {
        std::cerr << "direction " << k << " was not copied\n";
        ok = false;
      }
    }
  }
  for (size_t n = 0; n < picked.size(); ++n)
  {
    for (int j = 0; j < 12; ++j)
    {
      for (int i = 0; i < 16; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double a = btftest::Value(sample, static_cast<vtkIdType>(n), i, j, c);
          const double b = btftest::Value(gridSample, picked[n], i, j, c);
          if (a != b)
          {
            std::cerr << "list image " << n << " differs from grid image " << picked[n] << " at ("
                      << i << ", " << j << "): " << a << " vs " << b << "\n";
            return EXIT_FAILURE;
          }
        }
      }
    }
  }
  double horizon = 0.0, lit = 0.0;
  for (int j = 0; j < 12; ++j)
  {
    for (int i = 0; i < 16; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        horizon += btftest::Value(sample, m - 2, i, j, c) + btftest::Value(sample, m - 1, i, j, c);
        lit += btftest::Value(sample, 0, i, j, c);
      }
    }
  }
  if (horizon != 0.0 || !(lit > 0.0))
  {
    std::cerr << "a view or light on the horizon does not give 0 (sum " << horizon << ")\n";
    ok = false;
  }

  // Clearing the list goes back to the grid.
  source->SetViewDirections(nullptr);
  source->SetLightDirections(nullptr);
  if (!btftest::Run(source) || source->GetOutput()->GetDimensions()[2] != 36 ||
    !source->GetOutput()->GetFieldData()->GetArray("AngularGrid"))
  {
    std::cerr << "clearing the list does not give the grid back\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The sample checks reject each kind of malformed sample with a message.
#include "vtkBTFAngularGrid.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <iostream>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> ValidSample()
{
  auto sample = vtkSmartPointer<vtkImageData>::New();
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetResolution(2, 2, 2, 2);
  vtkBTFSample::Allocate(sample, 4, 3, 16);
  grid->StoreIn(sample);
  return sample;
}

bool Expect(vtkImageData* sample, const std::string& fragment, const char* what)
{
  const std::string problem = vtkBTFSample::Validate(sample);
  if (fragment.empty() ? !problem.empty() : problem.find(fragment) == std::string::npos)
  {
    std::cerr << what << ": expected a message with '" << fragment << "', got '" << problem
              << "'\n";
    return false;
  }
  return true;
}
}

int TestBTFSample(int, char*[])
{
  bool ok = Expect(ValidSample(), "", "valid sample");
  ok &= Expect(nullptr, "no sample", "null");

  auto noArray = ValidSample();
  noArray->GetPointData()->RemoveArray("BTF");
  ok &= Expect(noArray, "no point data array BTF", "missing BTF");

  auto wrongType = ValidSample();
  vtkNew<vtkDoubleArray> doubles;
  doubles->SetName("BTF");
  doubles->SetNumberOfComponents(3);
  doubles->SetNumberOfTuples(4 * 3 * 16);
  wrongType->GetPointData()->AddArray(doubles);
  ok &= Expect(wrongType, "expected float", "double BTF");

  auto wrongComponents = ValidSample();
  vtkNew<vtkFloatArray> gray;
  gray->SetName("BTF");
  gray->SetNumberOfTuples(4 * 3 * 16);
  wrongComponents->GetPointData()->AddArray(gray);
  ok &= Expect(wrongComponents, "expected 192 of 3", "one component");

  auto noViews = ValidSample();
  noViews->GetFieldData()->RemoveArray("ViewDirections");
  ok &= Expect(noViews, "the field data array ViewDirections is missing", "missing views");

  auto notUnit = ValidSample();
  notUnit->GetFieldData()->GetArray("LightDirections")->SetTuple3(5, 0.0, 0.0, 2.0);
  ok &= Expect(notUnit, "LightDirections[5]", "non-unit light");

  auto below = ValidSample();
  below->GetFieldData()->GetArray("ViewDirections")->SetTuple3(3, 0.6, 0.0, -0.8);
  ok &= Expect(below, "below the horizon", "view below the horizon");

  auto wrongCount = ValidSample();
  vtkIntArray::SafeDownCast(wrongCount->GetFieldData()->GetArray("AngularGrid"))->SetValue(0, 3);
  ok &= Expect(wrongCount, "has 24 images, but the sample has 16", "grid size");

  // Two images swapped: valid unit directions, but not in the grid's order.
  auto swapped = ValidSample();
  vtkDataArray* views = swapped->GetFieldData()->GetArray("ViewDirections");
  double a[3], b[3];
  views->GetTuple(0, a);
  views->GetTuple(1, b);
  views->SetTuple(0, b);
  views->SetTuple(1, a);
  ok &= Expect(swapped, "image 0 does not have the view and light directions", "order");

  // Without a grid, irregular unit directions are fine.
  auto irregular = ValidSample();
  irregular->GetFieldData()->RemoveArray("AngularGrid");
  irregular->GetFieldData()->GetArray("ViewDirections")->SetTuple3(0, 0.6, 0.0, 0.8);
  ok &= Expect(irregular, "", "irregular directions");

  vtkNew<vtkImageData> tooSmall;
  if (vtkBTFSample::Allocate(tooSmall, 0, 4, 4))
  {
    std::cerr << "Allocate accepted an empty dimension\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFReparameterize: an analytic BTF on irregular rings of directions,
// resampled onto the Omega grid, against the analytic values there.
#include "vtkBTFAngularGrid.h"
#include "vtkBTFReparameterize.h"
#include "vtkBTFSample.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;
using Direction = std::array<double, 3>;
using Function = std::function<double(int texel, const double v[3], const double l[3], int c)>;

// Rings of constant tilt, every `step` degrees up to `last`, like the
// measurement directions of UBO2014 (a pole, then rings of growing counts).
// Each ring has 8 k directions, so that the azimuths of the square's
// diagonals, where Omega^-1 has its kinks, are sampled: between samples the
// interpolation error is then second order.
std::vector<Direction> Rings(double step, double last)
{
  std::vector<Direction> directions = { { 0.0, 0.0, 1.0 } };
  int ring = 1;
  for (double theta = step; theta <= last + 1e-9; theta += step, ++ring)
  {
    const int count = 8 * ring;
    for (int j = 0; j < count; ++j)
    {
      const double t = theta * Pi / 180.0;
      const double phi = 2.0 * Pi * j / count;
      directions.push_back(
        { std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi), std::cos(t) });
    }
  }
  return directions;
}

// Every (view, light) pair of two direction sets, 2 x 2 texels.
vtkSmartPointer<vtkImageData> ProductSample(
  const std::vector<Direction>& viewSet, const std::vector<Direction>& lightSet, const Function& f)
{
  const int m = static_cast<int>(viewSet.size() * lightSet.size());
  auto sample = vtkSmartPointer<vtkImageData>::New();
  vtkBTFSample::Allocate(sample, 2, 2, m);
  vtkNew<vtkDoubleArray> views, lights;
  views->SetName(vtkBTFSample::VIEW_DIRECTIONS());
  lights->SetName(vtkBTFSample::LIGHT_DIRECTIONS());
  views->SetNumberOfComponents(3);
  lights->SetNumberOfComponents(3);
  float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  int k = 0;
  for (const auto& v : viewSet)
  {
    for (const auto& l : lightSet)
    {
      views->InsertNextTuple(v.data());
      lights->InsertNextTuple(l.data());
      for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 3; ++c)
          data[3 * (4 * k + x) + c] = static_cast<float>(f(x, v.data(), l.data(), c));
      ++k;
    }
  }
  sample->GetFieldData()->AddArray(views);
  sample->GetFieldData()->AddArray(lights);
  return sample;
}

// Largest |output - f| over the grid images whose view and light tilt are
// at most maxTheta degrees.
double GridError(vtkImageData* output, const Function& f, double maxTheta)
{
  vtkNew<vtkBTFAngularGrid> grid;
  if (!grid->ReadFrom(output) || !vtkBTFSample::Validate(output).empty())
  {
    return HUGE_VAL;
  }
  const float* data = vtkBTFSample::GetBTFArray(output)->GetPointer(0);
  const double zmin = std::cos(maxTheta * Pi / 180.0);
  double worst = 0.0;
  for (vtkIdType k = 0; k < grid->GetNumberOfImages(); ++k)
  {
    double v[3], l[3];
    grid->GetViewDirection(k, v);
    grid->GetLightDirection(k, l);
    if (v[2] < zmin || l[2] < zmin)
    {
      continue;
    }
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(data[3 * (4 * k + x) + c] - f(x, v, l, c)));
  }
  return worst;
}
}

int TestBTFReparameterize(int, char*[])
{
  bool ok = true;
  const Function smooth = [](int x, const double v[3], const double l[3], int c)
  {
    return (1.0 + 0.25 * x + 0.1 * c) * (0.5 + 0.3 * v[0] - 0.2 * v[1] + 0.4 * v[2] * v[2]) *
      (0.6 + 0.2 * l[0] * l[1] + 0.5 * l[2] * l[2]);
  };

  // 1. The error on the grid, within the hull of the samples (tilt up to
  //    60 degrees), shrinks as the sampling gets denser.
  double previous = HUGE_VAL;
  for (double step : { 30.0, 15.0, 7.5 })
  {
    auto directions = Rings(step, 80.0);
    auto sample = ProductSample(directions, directions, smooth);
    vtkNew<vtkBTFReparameterize> reparameterize;
    reparameterize->SetInputData(sample);
    reparameterize->SetResolution(8);
    reparameterize->Update();
    const double error = GridError(reparameterize->GetOutput(), smooth, 60.0);
    const double bound = 0.3 * (step / 30.0) * (step / 30.0);
    std::cout << "ring step " << step << " deg: " << directions.size() << " directions, "
              << "grid error " << error << " (bound " << bound << ")\n";
    if (!(error < bound) || !(error < previous))
    {
      std::cerr << "the interpolation error " << error << " does not shrink as expected\n";
      ok = false;
    }
    previous = error;
  }

  // 2. 16 x 16 x 16 x 16 works too.
  {
    auto directions = Rings(15.0, 75.0);
    vtkNew<vtkBTFReparameterize> reparameterize;
    reparameterize->SetInputData(ProductSample(directions, directions, smooth));
    reparameterize->SetResolution(16);
    reparameterize->Update();
    int dims[3];
    reparameterize->GetOutput()->GetDimensions(dims);
    if (dims[2] != 65536 || GridError(reparameterize->GetOutput(), smooth, 60.0) > 0.2)
    {
      std::cerr << "a 16^4 output has " << dims[2] << " images\n";
      ok = false;
    }
  }

  // 3. Outside the hull: with samples up to 30 degrees and a value that
  //    depends only on the light's tilt, every grid light past 30 degrees
  //    gets the value of the outer ring.
  {
    const Function tiltOnly = [](int, const double*, const double l[3], int)
    { return l[2] > std::cos(29.0 * Pi / 180.0) ? 1.0 + l[2] : 5.0; };
    auto directions = Rings(15.0, 30.0);
    vtkNew<vtkBTFReparameterize> reparameterize;
    reparameterize->SetInputData(ProductSample(directions, directions, tiltOnly));
    reparameterize->SetResolution(4);
    reparameterize->Update();
    vtkImageData* output = reparameterize->GetOutput();
    vtkNew<vtkBTFAngularGrid> grid;
    grid->ReadFrom(output);
    const float* data = vtkBTFSample::GetBTFArray(output)->GetPointer(0);
    int outside = 0;
    for (vtkIdType k = 0; k < grid->GetNumberOfImages(); ++k)
    {
      double l[3];
      grid->GetLightDirection(k, l);
      if (l[2] < std::cos(35.0 * Pi / 180.0))
      {
        ++outside;
        if (std::abs(data[12 * k] - 5.0) > 1e-5)
        {
          std::cerr << "outside the hull, image " << k << " is " << data[12 * k] << ", not 5\n";
          ok = false;
          break;
        }
      }
    }
    if (outside == 0)
    {
      std::cerr << "no grid light lies outside the hull\n";
      ok = false;
    }
  }

  // 4. A sample already on the grid passes through bit for bit; the same
  //    directions without the AngularGrid array interpolate to the same
  //    values to float precision.
  {
    vtkNew<vtkBTFAngularGrid> grid;
    grid->SetUniformResolution(4);
    auto onGrid = vtkSmartPointer<vtkImageData>::New();
    vtkBTFSample::Allocate(onGrid, 2, 2, static_cast<int>(grid->GetNumberOfImages()));
    grid->StoreIn(onGrid);
    float* data = vtkBTFSample::GetBTFArray(onGrid)->GetPointer(0);
    for (vtkIdType i = 0; i < 12 * grid->GetNumberOfImages(); ++i)
    {
      data[i] = static_cast<float>(std::sin(0.37 * i));
    }
    vtkNew<vtkBTFReparameterize> reparameterize;
    reparameterize->SetInputData(onGrid);
    reparameterize->SetResolution(4);
    reparameterize->Update();
    if (vtkBTFSample::GetBTFArray(reparameterize->GetOutput())->GetPointer(0) != data)
    {
      std::cerr << "a sample on the requested grid was not passed through\n";
      ok = false;
    }
    auto irregular = vtkSmartPointer<vtkImageData>::New();
    irregular->DeepCopy(onGrid);
    irregular->GetFieldData()->RemoveArray(vtkBTFSample::ANGULAR_GRID());
    reparameterize->SetInputData(irregular);
    reparameterize->Update();
    const float* out = vtkBTFSample::GetBTFArray(reparameterize->GetOutput())->GetPointer(0);
    for (vtkIdType i = 0; i < 12 * grid->GetNumberOfImages(); ++i)
    {
      if (std::abs(out[i] - data[i]) > 1e-6)
      {
        std::cerr << "grid directions without AngularGrid: value " << i << " is " << out[i]
                  << ", expected " << data[i] << "\n";
        ok = false;
        break;
      }
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

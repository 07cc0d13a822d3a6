// A step edge casts the analytic shadow: a plateau of height H over x in
// [0, 16) of a 32-texel tile, floor at 0 over [16, 32). Seen from the pole
// under a light tilted by theta in the x-z plane, the shadow on the floor is
// H tan(theta) texels wide, beside the edge the light comes over; the
// shadow rays wrap around the tile.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{
constexpr double Pi = vtkMath::Pi();
constexpr int X = 32, Y = 4;
constexpr double H = 4.0, Albedo = 0.5;

// Darkness 1 - value / lit value per floor texel i in [16, 32), for each
// light (theta, side): side -1 is light from -x (over the edge at 16), +1
// from +x (over the edge at 32 = 0).
std::vector<std::vector<double>> Darkness(
  const std::vector<std::pair<double, int>>& lightsIn, vtkImageData* plateauCheck)
{
  vtkNew<vtkBTFHeightFieldSource> source;
  // Twice the texel resolution: the edge is a ramp of half a texel.
  source->SetHeightImage(
    btftest::MakeImage(2 * X, 2, 1, [](int x, int, int) { return x < X ? H : 0.0; }));
  source->SetAlbedoImage(btftest::MakeImage(1, 1, 1, [](int, int, int) { return Albedo; }));
  source->SetPatternToUser();
  source->SetTextureSize(X, Y);
  source->SetRaysPerTexel(1);
  source->JitterOff();
  source->SetSpecularAlbedo(0.0);
  vtkNew<vtkDoubleArray> views, lights;
  views->SetNumberOfComponents(3);
  lights->SetNumberOfComponents(3);
  for (const auto& light : lightsIn)
  {
    views->InsertNextTuple3(0.0, 0.0, 1.0);
    lights->InsertNextTuple3(light.second * std::sin(light.first), 0.0, std::cos(light.first));
  }
  source->SetViewDirections(views);
  source->SetLightDirections(lights);
  std::vector<std::vector<double>> result;
  if (!btftest::Run(source))
  {
    return result;
  }
  plateauCheck->DeepCopy(source->GetOutput());
  vtkImageData* sample = plateauCheck;
  for (size_t k = 0; k < lightsIn.size(); ++k)
  {
    const double lit = Albedo * std::cos(lightsIn[k].first) / Pi;
    std::vector<double> dark;
    for (int i = X / 2; i < X; ++i)
    {
      // Every row is the same; take row 1.
      dark.push_back(std::min(1.0, std::max(0.0, 1.0 - btftest::Value(sample, k, i, 1, 0) / lit)));
    }
    result.push_back(dark);
  }
  return result;
}

double Sum(const std::vector<double>& v, size_t begin, size_t end)
{
  double s = 0.0;
  for (size_t i = begin; i < end; ++i)
  {
    s += v[i];
  }
  return s;
}
}

int TestBTFHeightFieldSourceShadow(int, char*[])
{
  const std::vector<std::pair<double, int>> lights = { { Pi / 6, -1 }, { Pi / 4, -1 },
    { Pi / 3, -1 }, { Pi / 4, +1 }, { Pi / 3, +1 } };
  vtkNew<vtkImageData> sample;
  const auto dark = Darkness(lights, sample);
  if (dark.size() != lights.size())
  {
    std::cerr << "the step-edge sample failed\n";
    return EXIT_FAILURE;
  }
  bool ok = true;
  std::vector<double> widths;
  for (size_t k = 0; k < lights.size(); ++k)
  {
    const double expected = H * std::tan(lights[k].first);
    // The half of the floor beside the edge the light comes over.
    const bool nearStart = lights[k].second < 0;
    const double width = nearStart ? Sum(dark[k], 0, 8) : Sum(dark[k], 8, 16);
    // Leave out the texel at the far edge: the ramp's smoothed normal
    // tilts it.
    const double other = nearStart ? Sum(dark[k], 8, 15) : Sum(dark[k], 1, 8);
    std::cout << "theta " << lights[k].first * 180 / Pi << " side " << lights[k].second
              << ": shadow " << width << " texels, expected " << expected << ", other half "
              << other << "\n";
    if (std::abs(width - expected) > 1.0)
    {
      std::cerr << "  the shadow is not H tan(theta) wide within one texel\n";
      ok = false;
    }
    // Light from the other side gives no shadow next to this edge.
    if (other > 1e-5)
    {
      std::cerr << "  the floor half away from the lit edge is shadowed\n";
      ok = false;
    }
    widths.push_back(width);
  }
  // The shadow grows with the tilt.
  if (!(widths[1] > widths[0] + 1.0 && widths[2] > widths[1] + 1.5 && widths[4] > widths[3] + 1.5))
  {
    std::cerr << "the shadow does not grow with the light's tilt\n";
    ok = false;
  }
  // The two sides agree (the tile is symmetric up to the wrap).
  if (std::abs(widths[1] - widths[3]) > 0.5 || std::abs(widths[2] - widths[4]) > 0.5)
  {
    std::cerr << "the shadows over the two edges differ\n";
    ok = false;
  }
  // The plateau top is lit everywhere but its edge texels.
  for (size_t k = 0; k < lights.size(); ++k)
  {
    const double lit = Albedo * std::cos(lights[k].first) / Pi;
    for (int i = 1; i < X / 2 - 1; ++i)
    {
      if (std::abs(btftest::Value(sample, k, i, 1, 0) - lit) > 1e-6)
      {
        std::cerr << "plateau texel " << i << " under light " << k << " is not lit\n";
        ok = false;
        break;
      }
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The exact mode against analytic cases, and against the fast mode:
// - a step edge casts a shadow of H tan(theta) - 1/4 texels on the floor
//   (the ramp of the edge is half a texel wide), counted with 16 stratified
//   rays per texel: within 1/16 texel;
// - pits with walls 8 times steeper than 45 deg, seen from 76 deg with the
//   light in the same direction: no shadow anywhere, every texel has the
//   unshadowed value of the facet it sees (the fast mode is darker);
// - the reference plane: the floor point a texel sees from 45 deg moves by
//   the plane's height times tan(45 deg), in both modes;
// - a smooth field with shadows: exact and fast agree to 40 dB;
// - 4 jittered rays in the exact mode are stratified, shifted per texel;
// - the exact mode's own oversampling is 4, the fast mode's 2.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkImageData.h"
#include "vtkMath.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

namespace
{
constexpr double Pi = vtkMath::Pi();
constexpr int X = 32, Y = 4;
constexpr double H = 4.0, Albedo = 0.5;

// A source of the User pattern with 2 x 2 height pixels per texel, a
// constant albedo, no specular lobe, and the (view, light) pairs given.
vtkSmartPointer<vtkBTFHeightFieldSource> UserSource(int x, int y,
  const std::function<double(int, int)>& height,
  const std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>>& pairs)
{
  auto source = vtkSmartPointer<vtkBTFHeightFieldSource>::New();
  source->SetHeightImage(
    btftest::MakeImage(2 * x, 2 * y, 1, [&](int p, int q, int) { return height(p, q); }));
  source->SetAlbedoImage(btftest::MakeImage(1, 1, 1, [](int, int, int) { return Albedo; }));
  source->SetPatternToUser();
  source->SetTextureSize(x, y);
  source->SetSpecularAlbedo(0.0);
  source->SetModeToExact();
  source->SetShadingNormalsToFacet();
  vtkNew<vtkDoubleArray> views, lights;
  views->SetNumberOfComponents(3);
  lights->SetNumberOfComponents(3);
  for (const auto& pair : pairs)
  {
    views->InsertNextTuple(pair.first.data());
    lights->InsertNextTuple(pair.second.data());
  }
  source->SetViewDirections(views);
  source->SetLightDirections(lights);
  return source;
}

std::array<double, 3> Tilted(double theta, double side)
{
  return { side * std::sin(theta), 0.0, std::cos(theta) };
}

// Plateau of height H over x in [0, 16) of the 32-texel tile, floor over
// [16, 32): pixel centres at (p + 1/2) / 2, so the edges are ramps over
// [15.75, 16.25] and [31.75, 32.25].
double Step(int p, int)
{
  return p < X ? H : 0.0;
}

bool CheckStepShadow()
{
  const std::vector<std::pair<double, int>> lights = { { Pi / 6, -1 }, { Pi / 4, -1 },
    { Pi / 3, -1 }, { Pi / 4, +1 }, { Pi / 3, +1 } };
  std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> pairs;
  for (const auto& light : lights)
  {
    pairs.push_back({ { 0.0, 0.0, 1.0 }, Tilted(light.first, light.second) });
  }
  auto source = UserSource(X, Y, Step, pairs);
  const int rays = 16;
  source->SetRaysPerTexel(rays);
  source->JitterOff();
  if (!btftest::Run(source))
  {
    std::cerr << "the step-edge sample failed\n";
    return false;
  }
  bool ok = true;
  for (size_t k = 0; k < lights.size(); ++k)
  {
    const double lit = Albedo * std::cos(lights[k].first) / Pi;
    // Darkness of the floor texels: beside the edge the light comes over,
    // and on the other half.
    // The texel at the far end holds a ramp that faces the light, brighter
    // than the floor: it is left out.
    double near = 0.0, far = 0.0;
    for (int i = X / 2; i < X; ++i)
    {
      const double dark = 1.0 - btftest::Value(source->GetOutput(), k, i, 1, 0) / lit;
      const bool nearEdge = lights[k].second < 0 ? i < 3 * X / 4 : i >= 3 * X / 4;
      const bool farEnd = lights[k].second < 0 ? i == X - 1 : i == X / 2;
      if (nearEdge)
      {
        near += dark;
      }
      else if (!farEnd)
      {
        far += dark;
      }
    }
    // The ramp beside the floor faces away from the light, and the floor
    // is shadowed up to where the line from the ramp's top meets it.
    const double expected = H * std::tan(lights[k].first) - 0.25;
    std::cout << "exact: theta " << lights[k].first * 180 / Pi << " side " << lights[k].second
              << ": shadow " << near << " texels, expected " << expected << ", other half " << far
              << "\n";
    if (std::abs(near - expected) > 1.0 / rays + 1e-4 || std::abs(far) > 1e-5)
    {
      std::cerr << "  the exact shadow is not H tan(theta) - 1/4 within 1/16 texel\n";
      ok = false;
    }
  }
  return ok;
}

// Jittered rays in the exact mode are stratified: with 4 rays the floor
// texel that the 60 deg step shadow covers over 0.678 of its width (texel
// 22, the shadow ending at 16 + H tan(60 deg) - 1/4 = 22.678) has 2 or 3 of
// its rays in the shadow, never 0, 1 or 4 as uniform rays would on about a
// third of the rows, and the per-texel shift gives both counts over the 32
// rows (fixed rays would give one count on every row).
bool CheckStratifiedRays()
{
  const double theta = Pi / 3;
  const int texel = 22;
  auto source = UserSource(X, 32, Step, { { { 0.0, 0.0, 1.0 }, Tilted(theta, -1) } });
  source->SetRaysPerTexel(4);
  source->JitterOn();
  if (!btftest::Run(source))
  {
    std::cerr << "the jittered step-edge sample failed\n";
    return false;
  }
  const double lit = Albedo * std::cos(theta) / Pi;
  const double covered = X / 2 + H * std::tan(theta) - 0.25 - texel;
  int counts[5] = { 0, 0, 0, 0, 0 };
  double mean = 0.0;
  bool ok = true;
  for (int j = 0; j < 32; ++j)
  {
    const double dark = 1.0 - btftest::Value(source->GetOutput(), 0, texel, j, 0) / lit;
    const int rays = static_cast<int>(std::lround(4.0 * dark));
    if (std::abs(4.0 * dark - rays) > 1e-4 || rays < 0 || rays > 4)
    {
      std::cerr << "  row " << j << ": darkness " << dark << " is not a count of 4 rays\n";
      ok = false;
      continue;
    }
    ++counts[rays];
    mean += dark / 32;
  }
  std::cout << "exact, 4 jittered rays: texel " << texel << " has 0..4 rays in the shadow on "
            << counts[0] << ", " << counts[1] << ", " << counts[2] << ", " << counts[3] << ", "
            << counts[4] << " of 32 rows; mean darkness " << mean << ", covered " << covered
            << "\n";
  if (counts[0] + counts[1] + counts[4] > 0 || counts[2] == 0 || counts[3] == 0)
  {
    std::cerr << "  the exact mode's jittered rays are not stratified and shifted per texel\n";
    ok = false;
  }
  if (std::abs(mean - covered) > 0.1)
  {
    std::cerr << "  the mean darkness is not the covered fraction\n";
    ok = false;
  }
  return ok;
}

// Oversampling 0 (the default) is the mode's own: 2 nodes per texel in the
// fast mode, 4 in the exact mode, on the height grid too; a value set is
// used in both.
bool CheckOversampling()
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToHole();
  source->SetTextureSize(16, 8);
  bool ok = source->GetOversampling() == 0;
  vtkNew<vtkImageData> grid;
  for (int set : { 0, 3 })
  {
    source->SetOversampling(set);
    for (int mode : { vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Exact })
    {
      source->SetMode(mode);
      const int expected = set > 0 ? set : (mode == vtkBTFHeightFieldSource::Exact ? 4 : 2);
      int dims[3] = { 0, 0, 0 };
      if (source->GenerateHeightField(grid))
      {
        grid->GetDimensions(dims);
      }
      if (source->GetEffectiveOversampling() != expected || dims[0] != 16 * expected ||
        dims[1] != 8 * expected)
      {
        std::cerr << "  Oversampling " << set << " in mode " << mode << " gives "
                  << source->GetEffectiveOversampling() << " nodes per texel and a grid of "
                  << dims[0] << " x " << dims[1] << ", expected " << expected << "\n";
        ok = false;
      }
    }
  }
  return ok;
}

// A plate of height H with 2 x 2 square pits of 8 x 8 texels on the 32 x 32
// tile: pit (a, b) covers [4 + 16 a, 12 + 16 a] x [4 + 16 b, 12 + 16 b] with
// ramps half a texel wide (slope 8) at its sides.
double Pits(int p, int q)
{
  auto inside = [](int pixel) { return (pixel % 32) >= 8 && (pixel % 32) < 24; };
  return inside(p) && inside(q) ? 0.0 : H;
}

bool CheckGrazingNoShadow()
{
  const double theta = 76.0 * Pi / 180.0;
  const auto v = Tilted(theta, +1);
  // Light equal to the view; and the fast mode for comparison.
  bool ok = true;
  for (int mode : { vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Fast })
  {
    auto source = UserSource(32, 32, Pits, { { v, v } });
    source->SetMode(mode);
    source->SetRaysPerTexel(4);
    if (!btftest::Run(source))
    {
      std::cerr << "the pit sample failed\n";
      return false;
    }
    // Seen along -v, every ray over a pit meets the pit's wall at -x
    // (normal (8, 0, 1) / sqrt(65)) above the floor, since 8 tan(14 deg) is
    // less than H; rays over the plate meet its top.
    const double wall = Albedo / Pi * (8.0 * std::sin(theta) + std::cos(theta)) / std::sqrt(65.0);
    const double top = Albedo / Pi * std::cos(theta);
    double worst = 0.0, sum = 0.0, expectedSum = 0.0;
    for (int j = 0; j < 32; ++j)
    {
      for (int i = 0; i < 32; ++i)
      {
        const int pi = i % 16, pj = j % 16;
        const bool pit = pi >= 4 && pi < 12 && pj >= 5 && pj < 11;
        const bool plate = pi >= 13 || pi < 3;
        if (!pit && !plate)
        {
          continue;
        }
        const double expected = pit ? wall : top;
        const double value = btftest::Value(source->GetOutput(), 0, i, j, 0);
        worst = std::max(worst, std::abs(value - expected) / expected);
        sum += value;
        expectedSum += expected;
      }
    }
    const bool exact = mode == vtkBTFHeightFieldSource::Exact;
    std::cout << (exact ? "exact" : "fast") << ": view = light at 76 deg over pits: worst relative "
              << "error " << worst << ", mean value / unshadowed " << sum / expectedSum << "\n";
    if (exact && worst > 1e-5)
    {
      std::cerr
        << "  the exact mode shows a shadow (or a wrong facet) with the light at the view\n";
      ok = false;
    }
  }
  return ok;
}

// Floor texels see the floor point below the reference plane's point:
// x_hit = x0 - z_ref tan(45 deg), read back from an albedo ramp in x.
bool CheckReferencePlanes()
{
  bool ok = true;
  for (int mode : { vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Exact })
  {
    for (int plane : { vtkBTFHeightFieldSource::Top, vtkBTFHeightFieldSource::Mean,
           vtkBTFHeightFieldSource::Base })
    {
      auto source = UserSource(X, Y, Step, { { Tilted(Pi / 4, +1), { 0.0, 0.0, 1.0 } } });
      // Albedo 0.1 + 0.025 x, linear between the pixel centres.
      source->SetAlbedoImage(
        btftest::MakeImage(X, 1, 1, [](int p, int, int) { return 0.1 + 0.025 * (p + 0.5); }));
      source->SetMode(mode);
      source->SetReferencePlane(plane);
      source->SetRaysPerTexel(1);
      source->JitterOff();
      if (!btftest::Run(source))
      {
        std::cerr << "the reference plane sample failed\n";
        return false;
      }
      // Half the nodes are at H: the mean is H / 2.
      const double zRef = plane == vtkBTFHeightFieldSource::Top
        ? H
        : (plane == vtkBTFHeightFieldSource::Mean ? H / 2 : 0.0);
      double worst = 0.0;
      for (int i = 21; i < 27; ++i)
      {
        const double albedo = btftest::Value(source->GetOutput(), 0, i, 1, 0) * Pi;
        const double x = (albedo - 0.1) / 0.025;
        worst = std::max(worst, std::abs(x - (i + 0.5 - zRef)));
      }
      std::cout << (mode == vtkBTFHeightFieldSource::Exact ? "exact" : "fast") << ", plane "
                << plane << ": worst hit position error " << worst << " texels\n";
      if (worst > 1e-3)
      {
        std::cerr << "  the primary rays do not go through the reference plane's points\n";
        ok = false;
      }
    }
  }
  return ok;
}

// A smooth field (slopes up to about 1) where a tenth of the values are in
// shadow under the 64 deg lights of the 4^4 grid: the two modes differ by
// the fast mode's visibility interpolated from the nodes and by bilinear
// against triangle geometry (46 dB measured; without shadows in the exact
// mode, or with another surface, they differ by far more). The rays are
// fixed: jittered, the exact mode's are stratified and the fast mode's not,
// and the ray noise would be compared too.
bool CheckSmoothAgreement()
{
  std::vector<vtkSmartPointer<vtkImageData>> samples;
  for (int mode : { vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Exact })
  {
    vtkNew<vtkBTFHeightFieldSource> source;
    source->SetPatternToUser();
    source->SetHeightImage(btftest::MakeImage(64, 64, 1,
      [](int p, int q, int)
      {
        const double x = (p + 0.5) / 2, y = (q + 0.5) / 2;
        return 3.0 * std::sin(2 * Pi * x / 32) * std::cos(2 * Pi * y / 32) +
          std::cos(2 * Pi * (x + 2 * y) / 32);
      }));
    source->SetTextureSize(32, 32);
    source->SetAngularResolution(4, 4, 4, 4);
    source->SetMode(mode);
    source->SetShadingNormalsToInterpolated();
    source->JitterOff();
    if (!btftest::Run(source))
    {
      std::cerr << "the smooth sample failed\n";
      return false;
    }
    samples.emplace_back(source->GetOutput());
  }
  vtkFloatArray* fast = vtkBTFSample::GetBTFArray(samples[0]);
  vtkFloatArray* exact = vtkBTFSample::GetBTFArray(samples[1]);
  double peak = 0.0, squares = 0.0;
  const vtkIdType n = 3 * fast->GetNumberOfTuples();
  for (vtkIdType k = 0; k < n; ++k)
  {
    peak = std::max(peak, static_cast<double>(exact->GetValue(k)));
    const double d = exact->GetValue(k) - fast->GetValue(k);
    squares += d * d;
  }
  const double psnr = 10.0 * std::log10(peak * peak / (squares / n));
  std::cout << "smooth field: exact against fast " << psnr << " dB\n";
  if (!(psnr > 40.0))
  {
    std::cerr << "  exact and fast disagree on a smooth field\n";
    return false;
  }
  return true;
}
}

int TestBTFHeightFieldSourceExact(int, char*[])
{
  bool ok = CheckStepShadow();
  ok &= CheckGrazingNoShadow();
  ok &= CheckReferencePlanes();
  ok &= CheckSmoothAgreement();
  ok &= CheckStratifiedRays();
  ok &= CheckOversampling();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

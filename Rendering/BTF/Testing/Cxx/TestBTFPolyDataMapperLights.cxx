// vtkBTFPolyDataMapper under three lights at once (a coloured directional
// light, a coloured positional light, a light from below the surface) and
// a switched-off one: against the software renderer (PSNR >= 40 dB), the
// linear image of all lights against the sum of the single-light images,
// then the baseline image.
#include "BTFMapperTestUtilities.h"

#include "vtkRegressionTestImage.h"

int TestBTFPolyDataMapperLights(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Hole, 32, 4, 8);
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(surface, model);
  vtkLight* lights[4] = {
    scene.AddLight(0.8, 0.3, 1.0, false, 0.8, 1.0, 0.8, 0.6),
    scene.AddLight(-1.2, -1.0, 1.4, true, 0.9, 0.5, 0.7, 1.0),
    scene.AddLight(0.2, 0.1, -1.0, false, 1.0),
    scene.AddLight(0.0, -1.0, 1.0, false, 1.0, 0.0, 1.0, 0.0),
  };
  lights[3]->SwitchOff();
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(1.5);

  bool ok = btfmapper::MatchesSoftware(scene, surface, model, "three lights", 40, 40.0, 20000, 3.0);

  // Linear output: all lights = the sum of each alone, up to the rounding of
  // each image to 8 bits (2 levels), where no image is clamped (a truncated
  // SVD can be slightly negative, and a light alone then clamps to 0).
  scene.Mapper->SetEncodeSRGB(false);
  scene.Mapper->SetExposure(0.6);
  const btfmapper::Capture all = btfmapper::Grab(scene.Window);
  std::vector<int> sum(all.RGB.size(), 0);
  std::vector<char> clamped(all.RGB.size(), 0);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      lights[j]->SetSwitch(i == j);
    }
    const btfmapper::Capture one = btfmapper::Grab(scene.Window);
    if (i == 2 && btfmapper::CoveredMean(one) != 0.0)
    {
      std::cerr << "a light below the surface lights it\n";
      ok = false;
    }
    for (size_t v = 0; v < sum.size(); ++v)
    {
      sum[v] += one.RGB[v];
      clamped[v] |= (i < 2 && one.RGB[v] == 0) ? 1 : 0;
    }
  }
  int worst = 0;
  size_t compared = 0;
  for (size_t p = 0; p < all.Depth.size(); ++p)
  {
    for (int c = 0; all.Covered(p) && c < 3; ++c)
    {
      if (sum[3 * p + c] < 250 && !clamped[3 * p + c])
      {
        worst = std::max(worst, std::abs(sum[3 * p + c] - all.RGB[3 * p + c]));
        ++compared;
      }
    }
  }
  if (compared < 2 * all.CoveredCount())
  {
    std::cerr << "only " << compared << " values compared\n";
    ok = false;
  }
  std::cout << "largest difference between all lights and the sum of each: " << worst << "\n";
  if (worst > 2)
  {
    std::cerr << "the lights do not add up\n";
    ok = false;
  }
  for (int j = 0; j < 3; ++j)
  {
    lights[j]->SwitchOn();
  }
  scene.Mapper->SetEncodeSRGB(true);
  scene.Mapper->SetExposure(1.5);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

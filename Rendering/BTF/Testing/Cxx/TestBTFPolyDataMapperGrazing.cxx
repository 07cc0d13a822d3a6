// vtkBTFPolyDataMapper at grazing angles: a flat square seen at theta_v of
// 85.6 to 88.4 degrees, lit at theta_l = 86 and 89.5 degrees, with a
// strictly positive model. Every covered pixel is lit (no NaN, no black
// speckles), with each Omega^-1 mode; the image matches the software
// renderer (PSNR >= 40 dB); a light below the horizon, or a view from
// below, gives black. The baseline is the grazing view.
#include "BTFMapperTestUtilities.h"

#include "vtkRegressionTestImage.h"

namespace
{
// The smallest channel maximum over the covered pixels, and how many are
// below `dark`.
int Darkest(const btfmapper::Capture& image, int dark, size_t* darkCount)
{
  int darkest = 255;
  *darkCount = 0;
  for (size_t p = 0; p < image.Depth.size(); ++p)
  {
    if (image.Covered(p))
    {
      const int value = std::max({ image.RGB[3 * p], image.RGB[3 * p + 1], image.RGB[3 * p + 2] });
      darkest = std::min(darkest, value);
      *darkCount += value < dark ? 1 : 0;
    }
  }
  return darkest;
}

void Place(vtkCamera* camera, double thetaDegrees)
{
  const double theta = vtkMath::RadiansFromDegrees(thetaDegrees);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -40.0 * std::sin(theta), 40.0 * std::cos(theta));
  camera->SetViewUp(0.0, 0.0, 1.0);
}
}

int TestBTFPolyDataMapperGrazing(int argc, char* argv[])
{
  auto model = btfmapper::SmoothModel();
  auto surface = btfmapper::Square(4.0);
  btfmapper::Scene scene(surface, model);
  const double thetas[2] = { vtkMath::RadiansFromDegrees(86.0), vtkMath::RadiansFromDegrees(89.5) };
  vtkLight* low = scene.AddLight(std::sin(thetas[0]) * std::cos(0.5),
    std::sin(thetas[0]) * std::sin(0.5), std::cos(thetas[0]), false, 0.7);
  scene.AddLight(-std::sin(thetas[1]), 0.0, std::cos(thetas[1]), false, 0.5);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  Place(camera, 87.0);
  camera->SetViewAngle(3.5);
  scene.Renderer->ResetCameraClippingRange();
  scene.Mapper->SetExposure(0.3);
  bool ok = true;

  const char* modes[3] = { "analytic", "lookup (x, y)", "lookup disk" };
  btfmapper::Capture analytic;
  for (int mode = 0; mode < 3; ++mode)
  {
    scene.Mapper->SetInverseOmega(mode);
    const btfmapper::Capture image = btfmapper::Grab(scene.Window);
    size_t dark = 0;
    const int darkest = Darkest(image, 100, &dark);
    std::cout << modes[mode] << ": " << image.CoveredCount() << " covered pixels, darkest "
              << darkest << ", " << dark << " below 100";
    if (mode == 0)
    {
      analytic = image;
      std::cout << "\n";
    }
    else
    {
      std::cout << ", PSNR against analytic " << btfmapper::PSNR(image, analytic) << " dB\n";
    }
    if (image.CoveredCount() < 2000 || dark > 0)
    {
      std::cerr << modes[mode] << ": black or dark pixels at grazing angles\n";
      ok = false;
    }
  }
  scene.Mapper->SetInverseOmegaToAnalytic();
  ok &= btfmapper::MatchesSoftware(scene, surface, model, "grazing", 40, 40.0, 2000);

  // Below the horizon: the low light dips under it, then the camera does.
  low->SetPosition(std::sin(thetas[0]), 0.0, -0.09);
  scene.Renderer->GetLights()->RemoveItem(1);
  const btfmapper::Capture unlit = btfmapper::Grab(scene.Window);
  Place(camera, 95.0);
  scene.Renderer->ResetCameraClippingRange();
  low->SetPosition(std::sin(thetas[0]), 0.0, std::cos(thetas[0]));
  const btfmapper::Capture behind = btfmapper::Grab(scene.Window);
  std::cout << "light below: " << unlit.CoveredCount() << " covered, mean "
            << btfmapper::CoveredMean(unlit) << "; seen from below: " << behind.CoveredCount()
            << " covered, mean " << btfmapper::CoveredMean(behind) << "\n";
  if (unlit.CoveredCount() < 2000 || btfmapper::CoveredMean(unlit) != 0.0 ||
    behind.CoveredCount() < 2000 || btfmapper::CoveredMean(behind) != 0.0)
  {
    std::cerr << "a light or a view below the horizon contributes\n";
    ok = false;
  }

  Place(camera, 87.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFPolyDataMapper on a sphere (vtkParametricEllipsoid with frames from
// vtkBTFSurfaceFrames, seams unjoined so that the texture coordinates do
// not wrap inside a triangle) lit by a positional light, against the
// software renderer (PSNR >= 40 dB over the covered pixels), then against
// the baseline image.
#include "BTFMapperTestUtilities.h"

#include "vtkParametricEllipsoid.h"
#include "vtkRegressionTestImage.h"

int TestBTFPolyDataMapperSphere(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Bean, 32, 4, 8);
  vtkNew<vtkParametricEllipsoid> sphere;
  sphere->JoinUOff();
  sphere->JoinVOff();
  auto surface = btfmapper::Surface(sphere, 64, 8.0);
  btfmapper::Scene scene(surface, model);
  scene.AddLight(1.5, -2.5, 2.0, true, 1.0, 1.0, 0.95, 0.85);
  const double position[3] = { 0.5, -4.5, 1.5 }, focal[3] = { 0.0, 0.0, 0.0 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(2.0);

  const bool ok = btfmapper::MatchesSoftware(scene, surface, model, "sphere", 40, 40.0, 10000, 3.0);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFPolyDataMapper on a torus (vtkParametricTorus with frames from
// vtkBTFSurfaceFrames, seams unjoined) under the renderer's headlight,
// against the software renderer (PSNR >= 40 dB over the covered pixels),
// then against the baseline image.
#include "BTFMapperTestUtilities.h"

#include "vtkParametricTorus.h"
#include "vtkRegressionTestImage.h"

int TestBTFPolyDataMapperTorus(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Weave, 32, 4, 8);
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.45);
  torus->JoinUOff();
  torus->JoinVOff();
  auto surface = btfmapper::Surface(torus, 96, 8.0);
  btfmapper::Scene scene(surface, model);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  scene.Renderer->AddLight(headlight);
  const double position[3] = { 0.5, -3.6, 3.4 }, focal[3] = { 0.0, 0.0, 0.0 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(2.0);

  const bool ok = btfmapper::MatchesSoftware(scene, surface, model, "torus", 40, 40.0, 10000, 3.0);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

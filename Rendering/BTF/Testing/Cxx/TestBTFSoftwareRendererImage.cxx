// The software renderer as a user sees it (paper Fig. 4): the intermediate
// texture of the `hole` sample on the tiled quadric patch, shown through
// ordinary VTK texture mapping, against a baseline image.
#include "BTFImageTestUtilities.h"
#include "vtkActor.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFParametricQuadricPatch.h"
#include "vtkBTFSoftwareRenderer.h"
#include "vtkBTFSurfaceFrames.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"
#include "vtkTransformTextureCoords.h"

int TestBTFSoftwareRendererImage(int argc, char* argv[])
{
  vtkNew<vtkBTFHeightFieldSource> sample;
  sample->SetPatternToHole();
  sample->SetTextureSize(32, 32);
  sample->SetAngularResolution(4, 4, 4, 4);
  sample->SetRaysPerTexel(1);

  vtkNew<vtkBTFParametricQuadricPatch> patch;
  vtkNew<vtkParametricFunctionSource> surface;
  surface->SetParametricFunction(patch);
  surface->SetUResolution(48);
  surface->SetVResolution(48);
  surface->GenerateTextureCoordinatesOn();
  vtkNew<vtkBTFSurfaceFrames> frames;
  frames->SetInputConnection(surface->GetOutputPort());
  frames->SetTilingFactor(3.0);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(1.8, -2.2, 2.4);
  camera->SetFocalPoint(0.0, 0.0, 0.2);
  camera->SetViewUp(0.0, 0.0, 1.0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(-0.6, -0.4, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  vtkNew<vtkLightCollection> lights;
  lights->AddItem(light);

  vtkNew<vtkBTFSoftwareRenderer> software;
  software->SetInputConnection(frames->GetOutputPort());
  software->SetBTFConnection(sample->GetOutputPort());
  software->SetCamera(camera);
  software->SetLights(lights);
  software->SetOutputScalarType(VTK_UNSIGNED_CHAR);
  software->SetExposure(3.0);

  // The texture spans the tcoords [0, 3]^2: map them onto [0, 1]^2.
  vtkNew<vtkTransformTextureCoords> toUnit;
  toUnit->SetInputConnection(frames->GetOutputPort());
  toUnit->SetOrigin(0.0, 0.0, 0.0);
  toUnit->SetScale(1.0 / 3.0, 1.0 / 3.0, 1.0);
  vtkNew<vtkTexture> texture;
  texture->SetInputConnection(software->GetOutputPort());
  texture->InterpolateOn();
  texture->SetColorModeToDirectScalars();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(toUnit->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetActiveCamera(camera);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->ResetCameraClippingRange();
  return btfimage::CompareWithBaseline(renderer, argc, argv);
}

// vtkBTFVertexShading as a user sees it: a torus whose vertices carry the
// `hole` model's geometry maps of their tcoord texel (what surface synthesis
// gives), shaded per vertex and drawn by an ordinary vtkPolyDataMapper with
// the Colors as direct scalars, against a baseline image.
#include "BTFMapperTestUtilities.h"
#include "BTFVertexShadingTestUtilities.h"

#include "BTFImageTestUtilities.h"
#include "vtkActor.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFVertexShading.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkParametricTorus.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

int TestBTFVertexShadingImage(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Hole, 32, 4, 8);
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  auto surface = btfmapper::Surface(torus, 256, 2.0);
  btfvertex::AttachGeometryMaps(surface, model);

  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, -3.2, 2.4);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  vtkNew<vtkLight> key, fill;
  key->SetLightTypeToSceneLight();
  key->SetPosition(-0.6, -0.4, 1.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  fill->SetLightTypeToSceneLight();
  fill->SetPosition(1.0, -0.5, 0.3);
  fill->SetFocalPoint(0.0, 0.0, 0.0);
  fill->SetIntensity(0.5);
  fill->SetDiffuseColor(0.6, 0.7, 1.0);
  vtkNew<vtkLightCollection> lights;
  lights->AddItem(key);
  lights->AddItem(fill);

  vtkNew<vtkBTFVertexShading> shading;
  shading->SetInputData(surface);
  shading->SetBTFData(model);
  shading->SetCamera(camera);
  shading->SetLights(lights);
  shading->SetExposure(1.8);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(shading->GetOutputPort());
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetActiveCamera(camera);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->ResetCameraClippingRange();
  return btfimage::CompareWithBaseline(renderer, argc, argv);
}

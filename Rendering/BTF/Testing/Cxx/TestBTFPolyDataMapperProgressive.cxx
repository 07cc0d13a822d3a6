// Progressive rendering (paper Fig. 13): one vtkBTFPolyDataMapper with a
// 10-term model shows N = 1, 2, 5 and 10 terms. Each N matches the software
// renderer summing N terms (PSNR >= 40 dB), the images differ from each
// other, and changing N uploads no texture and leaves the mapper's MTime
// (which would rebuild its buffers and shaders) alone. The baseline is the
// 2 x 2 sheet of the four N, drawn by four renderers sharing the actor,
// each setting N as it starts.
#include "BTFMapperTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkRegressionTestImage.h"

namespace
{
struct TermsSetter
{
  vtkBTFPolyDataMapper* Mapper;
  int Terms;
};

void SetTerms(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* setter = static_cast<TermsSetter*>(clientData);
  setter->Mapper->SetNumberOfTerms(setter->Terms);
}
}

int TestBTFPolyDataMapperProgressive(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Weave, 32, 4, 10);
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(surface, model);
  btfmapper::SetQuadricPatchView(scene);
  bool ok = true;

  const int steps[4] = { 1, 2, 5, 10 };
  std::vector<btfmapper::Capture> images;
  btfmapper::Grab(scene.Window);
  const int uploads = scene.Mapper->GetNumberOfTextureUploads();
  const vtkMTimeType mtime = scene.Mapper->GetMTime();
  for (int n : steps)
  {
    scene.Mapper->SetNumberOfTerms(n);
    images.push_back(btfmapper::Grab(scene.Window));
  }
  if (scene.Mapper->GetNumberOfTextureUploads() != uploads || scene.Mapper->GetMTime() != mtime ||
    scene.Mapper->GetNumberOfUploadedTerms() != 10)
  {
    std::cerr << "changing N re-uploaded the textures or modified the mapper: "
              << scene.Mapper->GetNumberOfTextureUploads() << " uploads (" << uploads
              << " before), MTime " << scene.Mapper->GetMTime() << " (" << mtime << ")\n";
    ok = false;
  }
  for (int n : steps)
  {
    ok &= btfmapper::MatchesSoftware(
      scene, surface, model, ("N = " + std::to_string(n)).c_str(), n, 40.0, 20000, 3.0);
  }
  for (int i = 0; i + 1 < 4; ++i)
  {
    const double psnr = btfmapper::PSNR(images[i], images[3]);
    std::cout << "N = " << steps[i] << " against N = 10: " << psnr << " dB\n";
    if (!(psnr < 45.0))
    {
      std::cerr << "N = " << steps[i] << " looks like N = 10\n";
      ok = false;
    }
  }

  // The sheet: four viewports, one mapper.
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow());
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  TermsSetter setters[4];
  vtkNew<vtkCallbackCommand> callbacks[4];
  for (int i = 0; i < 4; ++i)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(
      0.5 * (i % 2), 0.5 * (1 - i / 2), 0.5 * (i % 2) + 0.5, 1.0 - 0.5 * (i / 2));
    renderer->AutomaticLightCreationOff();
    renderer->SetActiveCamera(scene.Renderer->GetActiveCamera());
    vtkCollectionSimpleIterator it;
    scene.Renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = scene.Renderer->GetLights()->GetNextLight(it))
    {
      renderer->AddLight(light);
    }
    renderer->AddActor(scene.Actor);
    setters[i] = { scene.Mapper, steps[i] };
    callbacks[i]->SetCallback(SetTerms);
    callbacks[i]->SetClientData(&setters[i]);
    renderer->AddObserver(vtkCommand::StartEvent, callbacks[i]);
    window->AddRenderer(renderer);
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Layer skipping in vtkBTFPolyDataMapper: the fragment shader evaluates only
// the texture layers holding a term below N that is not zero. A 4-term model
// padded with four terms of zero geometry maps evaluates the same 3 layers
// (3 channels) as the 4-term model and draws the same image (>= 60 dB; zero
// terms add exactly 0), which matches the software renderer; an 8-term model
// evaluates ceil(N / 4) layers per channel.
#include "BTFMapperTestUtilities.h"

namespace
{
// The model's first `terms` terms per channel, or the model padded to
// `terms` with terms of zero geometry maps and non-zero PAFs.
vtkSmartPointer<vtkBTFModel> Padded(vtkBTFModel* model, int terms)
{
  auto padded = vtkSmartPointer<vtkBTFModel>::New();
  const int n = std::min(model->GetNumberOfTerms(), terms);
  padded->Allocate(model->GetWidth(), model->GetHeight(), model->GetNumberOfImages(), terms,
    model->GetNumberOfChannels());
  padded->GetFieldData()->ShallowCopy(model->GetFieldData());
  for (int c = 0; c < model->GetNumberOfChannels(); ++c)
  {
    vtkFloatArray* g = model->GetGeometryMaps(c);
    vtkFloatArray* p = model->GetPAFs(c);
    for (vtkIdType x = 0; x < g->GetNumberOfTuples(); ++x)
    {
      for (int t = 0; t < n; ++t)
      {
        padded->GetGeometryMaps(c)->SetComponent(x, t, g->GetComponent(x, t));
      }
    }
    for (vtkIdType k = 0; k < p->GetNumberOfTuples(); ++k)
    {
      for (int t = 0; t < terms; ++t)
      {
        padded->GetPAFs(c)->SetComponent(k, t, t < n ? p->GetComponent(k, t) : 0.5);
      }
    }
  }
  return padded;
}

bool Expect(const char* what, int value, int expected)
{
  std::cout << what << ": " << value << " layers evaluated\n";
  if (value != expected)
  {
    std::cerr << what << ": " << value << " layers evaluated, expected " << expected << "\n";
    return false;
  }
  return true;
}
}

int TestBTFPolyDataMapperLayers(int, char*[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Weave, 32, 4, 8);
  auto four = Padded(model, 4);
  auto padded = Padded(four, 8);
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(surface, four);
  btfmapper::SetQuadricPatchView(scene);
  bool ok = true;

  const btfmapper::Capture reference = btfmapper::Grab(scene.Window);
  ok &= Expect("4 terms", scene.Mapper->GetNumberOfEvaluatedLayers(), 3);
  scene.Mapper->SetModelData(padded);
  const btfmapper::Capture skipped = btfmapper::Grab(scene.Window);
  ok &= Expect("4 terms + 4 zero terms", scene.Mapper->GetNumberOfEvaluatedLayers(), 3);
  const double psnr = btfmapper::PSNR(skipped, reference);
  std::cout << "padded against 4 terms: " << psnr << " dB\n";
  if (scene.Mapper->GetNumberOfUploadedTerms() != 8 || !(psnr >= 60.0) ||
    skipped.CoveredCount() != reference.CoveredCount() || reference.CoveredCount() < 20000)
  {
    std::cerr << "the padded model's image differs from the 4-term model's\n";
    ok = false;
  }
  ok &= btfmapper::MatchesSoftware(scene, surface, padded, "padded", 8, 40.0, 20000, 3.0);

  scene.Mapper->SetModelData(model);
  for (int n : { 1, 4, 5, 8 })
  {
    scene.Mapper->SetNumberOfTerms(n);
    btfmapper::Grab(scene.Window);
    ok &= Expect(("8 terms, N = " + std::to_string(n)).c_str(),
      scene.Mapper->GetNumberOfEvaluatedLayers(), 3 * ((n + 3) / 4));
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFPolyDataMapper against the software renderer on the paths that the
// other tests leave out: the decorrelated (linear transform), log-YUV and
// log-RGB colour models, the light-cosine factor (UBO2014 models), nearest
// PAF interpolation and a parallel camera. PSNR >= 40 dB each.
#include "BTFMapperTestUtilities.h"

#include "vtkCamera.h"

#include <functional>

namespace
{
// The model's PAFs of channel c scaled by factor[c] (to keep the
// logarithmic models' decoded values in a displayable range).
void ScalePAFs(vtkBTFModel* model, const double factor[3])
{
  for (int c = 0; c < 3; ++c)
  {
    vtkFloatArray* pafs = model->GetPAFs(c);
    for (vtkIdType i = 0; i < pafs->GetNumberOfValues(); ++i)
    {
      pafs->SetValue(i, static_cast<float>(factor[c] * pafs->GetValue(i)));
    }
  }
}
}

int TestBTFPolyDataMapperColorModels(int, char*[])
{
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  bool ok = true;
  auto check = [&](vtkBTFModel* model, const char* label, double exposure,
                 const std::function<void(btfmapper::Scene&)>& setup)
  {
    btfmapper::Scene scene(surface, model);
    scene.AddLight(0.4, -0.5, 1.0);
    scene.SetCamera(position, focal, up);
    scene.Mapper->SetExposure(exposure);
    setup(scene);
    ok &= btfmapper::MatchesSoftware(scene, surface, model, label, 40, 40.0, 20000, 3.0);
  };
  auto none = [](btfmapper::Scene&) {};

  // Decorrelated colour: channels = T * rgb with T the sample's principal axes.
  {
    vtkNew<vtkBTFHeightFieldSource> source;
    source->SetPatternToBean();
    source->SetTextureSize(32, 32);
    source->SetAngularResolution(4, 4, 4, 4);
    source->SetRaysPerTexel(1);
    vtkNew<vtkBTFFactorize> factorize;
    factorize->SetInputConnection(source->GetOutputPort());
    factorize->SetColorModeToDecorrelated();
    factorize->SetNumberOfTerms(8);
    factorize->Update();
    vtkBTFModel* model = factorize->GetOutput();
    if (model->GetColorModel() != vtkBTFModel::LinearTransform)
    {
      std::cerr << "the decorrelated model has colour model " << model->GetColorModel() << "\n";
      ok = false;
    }
    check(model, "decorrelated", 2.0, none);
  }

  // Log-YUV with UBO2014's YUV matrix, and log-RGB.
  {
    auto model = btfmapper::SmoothModel();
    const double factor[3] = { 0.5, 0.05, 0.05 };
    ScalePAFs(model, factor);
    const double yuvToRGB[9] = { 1.0, 0.0, 1.13983, 1.0, -0.39465, -0.5806, 1.0, 2.03211, 0.0 };
    double inverse[3][3], forward[3][3];
    for (int i = 0; i < 9; ++i)
    {
      inverse[i / 3][i % 3] = yuvToRGB[i];
    }
    vtkMath::Invert3x3(inverse, forward);
    model->SetColorTransform(&forward[0][0]);
    model->SetColorModel(vtkBTFModel::LogYUV);
    check(model, "logyuv", 0.3, none);
    model->SetColorModel(vtkBTFModel::LogRGB);
    check(model, "logrgb", 0.3, none);
  }

  // The light-cosine factor, nearest PAFs, and a parallel camera.
  {
    auto model = btfmapper::SmoothModel();
    model->SetLightCosineFactor(true);
    check(model, "cosine", 1.0, none);
    model->SetLightCosineFactor(false);
    check(
      model, "nearest", 1.0, [](btfmapper::Scene& scene) { scene.Mapper->SetInterpolate(false); });
    check(model, "parallel", 1.0,
      [](btfmapper::Scene& scene)
      {
        vtkCamera* camera = scene.Renderer->GetActiveCamera();
        camera->ParallelProjectionOn();
        camera->SetParallelScale(1.3);
        scene.Renderer->ResetCameraClippingRange();
      });
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFPolyDataMapper with quantized models (vtkBTFQuantize): the textures
// follow the model's quantization (RGBA32F, RGBA16F, RGBA8_SNORM with the
// per-term scales applied in the shader), each rendering matches the
// software renderer on the same quantized model (PSNR >= 40 dB), and the
// quantized renderings stay close to the float one. The baseline is the
// 8-bit rendering.
#include "BTFMapperTestUtilities.h"

#include "vtkBTFQuantize.h"
#include "vtkRegressionTestImage.h"

#include <cstring>

int TestBTFPolyDataMapperQuantized(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Bean, 32, 4, 8);
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(surface, model);
  scene.AddLight(0.4, -0.5, 1.0);
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(2.0);
  bool ok = true;

  const btfmapper::Capture reference = btfmapper::Grab(scene.Window);
  if (std::strcmp(scene.Mapper->GetTextureFormat(), "RGBA32F") != 0)
  {
    std::cerr << "a float model was uploaded as " << scene.Mapper->GetTextureFormat() << "\n";
    ok = false;
  }
  ok &= btfmapper::MatchesSoftware(scene, surface, model, "Float32", 40, 40.0, 20000, 3.0);

  struct Case
  {
    int Quantization;
    const char* Format;
    double Closeness; // PSNR against the float rendering, dB
  };
  const Case cases[2] = { { vtkBTFModel::Float16, "RGBA16F", 55.0 },
    { vtkBTFModel::Int8, "RGBA8_SNORM", 40.0 } };
  for (const Case& c : cases)
  {
    vtkNew<vtkBTFQuantize> quantize;
    quantize->SetInputData(model);
    quantize->SetQuantization(c.Quantization);
    quantize->Update();
    vtkBTFModel* quantized = quantize->GetOutput();
    scene.Mapper->SetModelData(quantized);
    const btfmapper::Capture image = btfmapper::Grab(scene.Window);
    if (std::strcmp(scene.Mapper->GetTextureFormat(), c.Format) != 0)
    {
      std::cerr << "quantization " << c.Quantization << " was uploaded as "
                << scene.Mapper->GetTextureFormat() << "\n";
      ok = false;
    }
    ok &= btfmapper::MatchesSoftware(scene, surface, quantized, c.Format, 40, 40.0, 20000, 3.0);
    const double closeness = btfmapper::PSNR(image, reference);
    std::cout << c.Format << " against the float rendering: " << closeness
              << " dB (model RMSE added " << quantize->GetAddedRMSE() << ")\n";
    if (!(closeness >= c.Closeness))
    {
      std::cerr << c.Format << " is too far from the float rendering\n";
      ok = false;
    }
  }
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

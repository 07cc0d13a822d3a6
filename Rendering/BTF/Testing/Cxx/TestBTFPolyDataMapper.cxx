// vtkBTFPolyDataMapper on the tiled quadric patch against the software
// renderer's image of the same model, camera and light: PSNR over the
// covered pixels, then the mapper's image against its baseline.
//
// Fairness: the software renderer evaluates the BTF once per texel, the
// mapper once per pixel. With nearest geometry-map sampling on both sides
// and about 4 pixels per texel (64 x 64 texels over ~250 pixels), the two
// differ only by the variation of the view and light directions across a
// texel. The PSNR is computed on the 8-bit sRGB images (peak 255).
#include "BTFMapperTestUtilities.h"

#include "vtkRegressionTestImage.h"

int TestBTFPolyDataMapper(int argc, char* argv[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Tube, 32, 4, 8);
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(surface, model);
  scene.AddLight(0.5, 0.3, 1.0);
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(1.5);

  bool ok = true;
  std::cout << "window: " << scene.Window->GetClassName() << "\n";
  scene.Mapper->SetGeometryMapFilter(vtkBTFPolyDataMapper::Nearest);
  const btfmapper::Capture gpu = btfmapper::Grab(scene.Window);
  const btfmapper::Capture cpu = btfmapper::SoftwareImage(scene, surface, model, true);
  double outliers = 0.0;
  const double psnr = btfmapper::PSNR(gpu, cpu, &outliers);
  std::cout << "covered pixels " << gpu.CoveredCount() << ", mean " << btfmapper::CoveredMean(gpu)
            << " (software " << btfmapper::CoveredMean(cpu) << ")\n";
  std::cout << "PSNR (nearest texels) " << psnr << " dB, outliers " << outliers << "\n";
  if (gpu.CoveredCount() < 20000 || btfmapper::CoveredMean(gpu) < 20.0)
  {
    std::cerr << "the patch does not fill the view or is black\n";
    ok = false;
  }
  if (!(psnr >= 40.0) || outliers > 1e-3)
  {
    std::cerr << "the mapper's image differs from the software renderer's\n";
    ok = false;
  }

  // Bilinear on both sides (reported only: the software texture clamps at
  // its edges where the mapper repeats the BTF).
  scene.Mapper->SetGeometryMapFilter(vtkBTFPolyDataMapper::Linear);
  const btfmapper::Capture gpuLinear = btfmapper::Grab(scene.Window);
  const btfmapper::Capture cpuLinear = btfmapper::SoftwareImage(scene, surface, model, false);
  std::cout << "PSNR (bilinear) " << btfmapper::PSNR(gpuLinear, cpuLinear) << " dB\n";

  scene.Mapper->SetGeometryMapFilter(vtkBTFPolyDataMapper::Mipmap);
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFPolyDataMapper's speed options against its default (PAFs per pixel,
// no depth pre-pass), on a torus (it hides part of itself: overdraw) at a
// fine and a coarse tessellation and on the quadric patch:
// - PAFs per vertex render without error and agree with per pixel on the
//   fine torus and the patch (PSNR >= 55 dB; measured 61.5 and 65.2 dB on
//   llvmpipe), better than on the coarse torus (42.2 dB: interpolating the
//   PAFs across larger triangles loses more);
// - the depth pre-pass gives the image without it (>= 60 dB) in both modes,
//   with the same covered pixels.
#include "BTFMapperTestUtilities.h"

#include "vtkParametricTorus.h"

namespace
{
struct Images
{
  btfmapper::Capture PerPixel;
  btfmapper::Capture PerVertex;
};

// Per pixel and per vertex, each with and without the pre-pass; false if a
// render failed or the pre-pass changed an image.
bool Render(btfmapper::Scene& scene, const std::string& label, Images& images)
{
  bool ok = true;
  for (int mode : { vtkBTFPolyDataMapper::PerPixel, vtkBTFPolyDataMapper::PerVertex })
  {
    scene.Mapper->SetPAFEvaluation(mode);
    scene.Mapper->DepthPrePassOff();
    const btfmapper::Capture plain = btfmapper::Grab(scene.Window);
    scene.Mapper->DepthPrePassOn();
    const btfmapper::Capture prepass = btfmapper::Grab(scene.Window);
    scene.Mapper->DepthPrePassOff();
    const std::string name =
      label + (mode == vtkBTFPolyDataMapper::PerVertex ? ", per vertex" : ", per pixel");
    if (*scene.Mapper->GetLastError())
    {
      std::cerr << name << ": " << scene.Mapper->GetLastError() << "\n";
      ok = false;
    }
    const double psnr = btfmapper::PSNR(prepass, plain);
    std::cout << name << ": pre-pass against none " << psnr << " dB, mean "
              << btfmapper::CoveredMean(plain) << "\n";
    if (!(psnr >= 60.0) || prepass.CoveredCount() != plain.CoveredCount() ||
      plain.CoveredCount() < 10000 || !(btfmapper::CoveredMean(plain) > 5.0))
    {
      std::cerr << name << ": the pre-pass changed the image, or the image is empty\n";
      ok = false;
    }
    btfmapper::Write(plain, name);
    (mode == vtkBTFPolyDataMapper::PerVertex ? images.PerVertex : images.PerPixel) = plain;
  }
  return ok;
}

double Agreement(const Images& images, const std::string& label)
{
  const double psnr = btfmapper::PSNR(images.PerVertex, images.PerPixel);
  std::cout << label << ": per vertex against per pixel " << psnr << " dB\n";
  btfmapper::Write(images.PerVertex, label + "-diff", &images.PerPixel);
  return psnr;
}
}

int TestBTFPolyDataMapperModes(int, char*[])
{
  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Weave, 32, 4, 8);
  bool ok = true;

  double torus[2];
  const int resolutions[2] = { 160, 24 };
  for (int r = 0; r < 2; ++r)
  {
    vtkNew<vtkParametricTorus> function;
    function->SetRingRadius(1.0);
    function->SetCrossSectionRadius(0.45);
    function->JoinUOff();
    function->JoinVOff();
    auto surface = btfmapper::Surface(function, resolutions[r], 8.0);
    btfmapper::Scene scene(surface, model);
    scene.AddLight(0.4, -0.5, 1.0);
    const double position[3] = { 0.5, -3.6, 3.4 }, focal[3] = { 0.0, 0.0, 0.0 },
                 up[3] = { 0.0, 0.0, 1.0 };
    scene.SetCamera(position, focal, up);
    scene.Mapper->SetExposure(2.0);
    const std::string label = "torus " + std::to_string(resolutions[r]);
    Images images;
    ok &= Render(scene, label, images);
    torus[r] = Agreement(images, label);
  }

  auto patch = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(patch, model);
  btfmapper::SetQuadricPatchView(scene);
  Images images;
  ok &= Render(scene, "patch", images);
  const double quadric = Agreement(images, "patch");

  if (!(torus[0] >= 55.0) || !(quadric >= 55.0) || !(torus[1] < torus[0]))
  {
    std::cerr << "PAFs per vertex: " << torus[0] << " dB on the fine torus, " << quadric
              << " dB on the patch (>= 55 expected), " << torus[1]
              << " dB on the coarse torus (below the fine one expected)\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The two ways vtkBTFPolyDataMapper offers for Omega^-1 besides the analytic
// one: the paper's lookup texture over (x, y) and the same texture over the
// concentric disk point (x, y) / sqrt(1 + z). On the CPU, the bilinear
// lookup of each table (as the shader reads it) against
// vtkBTFConcentricMap::DirectionToSquare over the hemisphere: the disk
// table is accurate everywhere, the (x, y) table loses accuracy towards the
// equator where Omega^-1 has an infinite slope in (x, y). On the GPU, the
// images of each mode against the analytic one. The baseline is the (x, y)
// lookup's image.
#include "BTFMapperTestUtilities.h"

#include "vtkBTFConcentricMap.h"
#include "vtkMath.h"
#include "vtkRegressionTestImage.h"

namespace
{
// The shader's bilinear read of a table at p in [-1, 1]^2 (texel centres
// at -1 + 2i / (L - 1)), clamped to the edge.
void Lookup(vtkFloatArray* table, int size, const double p[2], double st[2])
{
  double x = 0.5 * (p[0] + 1.0) * (size - 1), y = 0.5 * (p[1] + 1.0) * (size - 1);
  x = std::min(std::max(x, 0.0), size - 1.0);
  y = std::min(std::max(y, 0.0), size - 1.0);
  const int i = std::min(static_cast<int>(x), size - 2),
            j = std::min(static_cast<int>(y), size - 2);
  const double fx = x - i, fy = y - j;
  for (int c = 0; c < 2; ++c)
  {
    auto at = [&](int ii, int jj) { return table->GetComponent(jj * size + ii, c); };
    st[c] = (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
      fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
  }
}
}

int TestBTFPolyDataMapperInverseOmega(int argc, char* argv[])
{
  bool ok = true;
  const int size = 256;
  double worst[3][2] = {}; // mode x (theta < 80, theta >= 80)
  for (int mode = vtkBTFPolyDataMapper::LookupXY; mode <= vtkBTFPolyDataMapper::LookupDisk; ++mode)
  {
    vtkNew<vtkFloatArray> table;
    vtkBTFPolyDataMapper::ComputeInverseOmegaTable(mode, size, table);
    for (int a = 0; a < 900; ++a)
    {
      const double theta = vtkMath::RadiansFromDegrees(0.1 * a);
      for (int b = 0; b < 360; ++b)
      {
        const double phi = vtkMath::RadiansFromDegrees(b + 0.37);
        const double d[3] = { std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
          std::cos(theta) };
        double exact[2], looked[2];
        vtkBTFConcentricMap::DirectionToSquare(d, exact);
        const double scale =
          mode == vtkBTFPolyDataMapper::LookupXY ? 1.0 : 1.0 / std::sqrt(1.0 + d[2]);
        const double p[2] = { d[0] * scale, d[1] * scale };
        Lookup(table, size, p, looked);
        const double error =
          std::max(std::abs(looked[0] - exact[0]), std::abs(looked[1] - exact[1]));
        double& w = worst[mode][a >= 800 ? 1 : 0];
        w = std::max(w, error);
      }
    }
    std::cout << (mode == vtkBTFPolyDataMapper::LookupXY ? "(x, y)" : "disk") << " table of "
              << size << "^2: largest (s, t) error " << worst[mode][0] << " below 80 degrees, "
              << worst[mode][1] << " from 80 to 90 degrees\n";
  }
  // A 4^4 grid cell is 0.25 wide: the disk table is off by less than 1e-3
  // everywhere (its largest errors sit on the concentric map's kinks, the
  // diagonals and the pole); the (x, y) table as well below 80 degrees, but
  // ten times more near the equator.
  if (worst[2][0] > 1e-3 || worst[2][1] > 1e-3 || worst[1][0] > 1e-3 ||
    !(worst[1][1] > 10 * worst[2][1]))
  {
    std::cerr << "unexpected lookup-table errors\n";
    ok = false;
  }

  auto model = btfmapper::HeightFieldModel(vtkBTFHeightFieldSource::Bean, 32, 4, 8);
  auto surface = btfmapper::QuadricPatch(48, 2.0);
  btfmapper::Scene scene(surface, model);
  scene.AddLight(0.4, -0.5, 1.0);
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);
  scene.Mapper->SetExposure(2.0);
  const btfmapper::Capture analytic = btfmapper::Grab(scene.Window);
  scene.Mapper->SetInverseOmegaToLookupDisk();
  const double disk = btfmapper::PSNR(btfmapper::Grab(scene.Window), analytic);
  scene.Mapper->SetInverseOmegaToLookupXY();
  const double xy = btfmapper::PSNR(btfmapper::Grab(scene.Window), analytic);
  std::cout << "against the analytic image: disk lookup " << disk << " dB, (x, y) lookup " << xy
            << " dB\n";
  if (!(disk >= 50.0) || !(xy >= 40.0))
  {
    std::cerr << "a lookup mode is too far from the analytic Omega^-1\n";
    ok = false;
  }
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkRegressionTester::FAILED ? EXIT_SUCCESS : EXIT_FAILURE;
}

// Masking: a plateau of height H over [0, 16) of a 32-texel tile, red on its
// top and walls, and a green floor over [16.25, 31.75] (the walls are the
// half-texel ramps around x = 16 and x = 32 = 0). Seen from a view tilted by
// theta toward a wall, the primary rays of the floor texels within
// H tan(theta) of the wall's foot hit the wall, so those texels are red;
// the rest of the floor is green. Seen from the pole, all the floor is green.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkMath.h"

#include <cmath>
#include <iostream>
#include <vector>

namespace
{
constexpr double Pi = vtkMath::Pi();
constexpr int X = 32, Y = 4;
constexpr double H = 4.0;

// True where the red (wall, plateau) albedo dominates what is seen.
bool Red(vtkImageData* sample, vtkIdType k, int i)
{
  const double r = btftest::Value(sample, k, i, 1, 0);
  const double g = btftest::Value(sample, k, i, 1, 1);
  return r + g > 0.0 && r > g;
}
}

int TestBTFHeightFieldSourceMasking(int, char*[])
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToUser();
  source->SetHeightImage(
    btftest::MakeImage(2 * X, 2, 1, [](int x, int, int) { return x < X ? H : 0.0; }));
  // 16 albedo pixels per texel, so that the colour edges sit at the walls'
  // feet: red for pixel centres in [-0.25, 16.25).
  const int n = 16 * X;
  source->SetAlbedoImage(btftest::MakeImage(n, 1, 3,
    [&](int x, int, int c)
    {
      const double centre = (x + 0.5) * X / n;
      const bool red = centre < 16.25 || centre >= 31.75;
      return c == 0 ? (red ? 0.8 : 0.0) : (c == 1 ? (red ? 0.0 : 0.8) : 0.0);
    }));
  source->SetTextureSize(X, Y);
  source->SetRaysPerTexel(1);
  source->JitterOff();
  source->SetSpecularAlbedo(0.0);
  const std::vector<double> thetas = { Pi / 4, Pi / 3 };
  // Views from +x (looking at the wall at 16), from -x (at the wall at 32),
  // and the pole; the light at the pole lights walls and floor.
  vtkNew<vtkDoubleArray> views, lights;
  views->SetNumberOfComponents(3);
  lights->SetNumberOfComponents(3);
  for (double theta : thetas)
  {
    for (int side : { +1, -1 })
    {
      views->InsertNextTuple3(side * std::sin(theta), 0.0, std::cos(theta));
      lights->InsertNextTuple3(0.0, 0.0, 1.0);
    }
  }
  views->InsertNextTuple3(0.0, 0.0, 1.0);
  lights->InsertNextTuple3(0.0, 0.0, 1.0);
  source->SetViewDirections(views);
  source->SetLightDirections(lights);
  if (!btftest::Run(source))
  {
    std::cerr << "the masking sample failed\n";
    return EXIT_FAILURE;
  }
  vtkImageData* sample = source->GetOutput();
  bool ok = true;
  vtkIdType k = 0;
  for (double theta : thetas)
  {
    const double expected = H * std::tan(theta);
    for (int side : { +1, -1 })
    {
      // Red floor texels next to the wall looked at, and anywhere else.
      int nearWall = 0, elsewhere = 0;
      for (int i = X / 2; i < X; ++i)
      {
        const bool red = Red(sample, k, i);
        const bool near = side > 0 ? i < X / 2 + 10 : i >= X - 10;
        (near ? nearWall : elsewhere) += red ? 1 : 0;
      }
      std::cout << "theta " << theta * 180 / Pi << " view side " << side << ": " << nearWall
                << " floor texels see the wall, expected " << expected << "\n";
      if (std::abs(nearWall - expected) > 1.0 || elsewhere != 0)
      {
        std::cerr << "  masking differs from H tan(theta) by more than a texel (or the far "
                     "floor is hidden: "
                  << elsewhere << ")\n";
        ok = false;
      }
      // The plateau top is seen red from every view.
      for (int i = 1; i < X / 2 - 1; ++i)
      {
        if (!Red(sample, k, i))
        {
          std::cerr << "  plateau texel " << i << " is not red\n";
          ok = false;
          break;
        }
      }
      ++k;
    }
  }
  // From the pole no floor texel sees a wall.
  for (int i = X / 2 + 1; i < X - 1; ++i)
  {
    if (Red(sample, k, i))
    {
      std::cerr << "floor texel " << i << " is red from the pole\n";
      ok = false;
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

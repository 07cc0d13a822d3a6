// A flat field gives the analytic Lambert and Blinn-Phong values for every
// (view, light) of a 4^4 grid, for any ray placement and height, in the
// fast mode and in the exact mode with either shading normal.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace
{
constexpr double Pi = vtkMath::Pi();

bool CheckFlat(double ks, double e, const double albedo[3], int mode, int normals)
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetMode(mode);
  source->SetShadingNormals(normals);
  source->SetPatternToUser();
  source->SetHeightImage(btftest::MakeImage(16, 16, 1, [](int, int, int) { return 2.5; }));
  source->SetAlbedoImage(btftest::MakeImage(8, 8, 3, [&](int, int, int c) { return albedo[c]; }));
  source->SetTextureSize(16, 16);
  source->SetAngularResolution(4, 4, 4, 4);
  source->SetRaysPerTexel(3);
  source->SetSpecularAlbedo(ks);
  source->SetSpecularExponent(e);
  if (!btftest::Run(source))
  {
    std::cerr << "the flat field failed\n";
    return false;
  }
  vtkImageData* sample = source->GetOutput();
  const std::string problem = vtkBTFSample::Validate(sample);
  if (!problem.empty())
  {
    std::cerr << "invalid sample: " << problem << "\n";
    return false;
  }
  vtkDataArray* views = sample->GetFieldData()->GetArray("ViewDirections");
  vtkDataArray* lights = sample->GetFieldData()->GetArray("LightDirections");
  double worst = 0.0;
  for (vtkIdType k = 0; k < 256; ++k)
  {
    double v[3], l[3];
    views->GetTuple(k, v);
    lights->GetTuple(k, l);
    double h[3] = { v[0] + l[0], v[1] + l[1], v[2] + l[2] };
    const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double specular = ks * (e + 8.0) / (8.0 * Pi) * std::pow(h[2] / hn, e);
    for (int j = 0; j < 16; ++j)
    {
      for (int i = 0; i < 16; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          const double expected = l[2] * (albedo[c] / Pi + specular);
          const double value = btftest::Value(sample, k, i, j, c);
          // float storage: a few ulps of the value.
          const double error = std::abs(value - expected) / std::max(expected, 1e-3);
          worst = std::max(worst, error);
          if (error > 1e-6)
          {
            std::cerr << "image " << k << " texel (" << i << ", " << j << ") channel " << c << ": "
                      << value << ", expected " << expected << "\n";
            return false;
          }
        }
      }
    }
  }
  std::cout << "mode " << mode << ", normals " << normals << ", ks " << ks << ", e " << e
            << ": worst relative error " << worst << "\n";
  return true;
}
}

int TestBTFHeightFieldSourceFlat(int, char*[])
{
  const double albedo[3] = { 0.6, 0.4, 0.2 };
  bool ok = true;
  const int modes[3][2] = { { vtkBTFHeightFieldSource::Fast,
                              vtkBTFHeightFieldSource::Interpolated },
    { vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Facet },
    { vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Interpolated } };
  for (const auto& mode : modes)
  {
    ok &= CheckFlat(0.0, 32.0, albedo, mode[0], mode[1]);
    ok &= CheckFlat(0.3, 20.0, albedo, mode[0], mode[1]);
    ok &= CheckFlat(1.0, 1.0, albedo, mode[0], mode[1]);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

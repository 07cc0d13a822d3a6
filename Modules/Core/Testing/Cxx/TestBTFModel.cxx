// The model's evaluation, colour models and copies.
#include "vtkBTFModel.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"

#include <cmath>
#include <iostream>

namespace
{
bool Near(const double a[3], const double b[3], double tolerance, const char* what)
{
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::abs(a[i] - b[i]) <= tolerance))
    {
      std::cerr << what << ": (" << a[0] << ", " << a[1] << ", " << a[2] << ") != (" << b[0] << ", "
                << b[1] << ", " << b[2] << ")\n";
      return false;
    }
  }
  return true;
}
}

int TestBTFModel(int, char*[])
{
  vtkNew<vtkBTFModel> model;
  if (model->Allocate(0, 2, 3, 1) || model->Allocate(2, 2, 3, 2, 2))
  {
    std::cerr << "Allocate accepted an empty size or two channels\n";
    return EXIT_FAILURE;
  }
  if (!model->Allocate(3, 2, 4, 2))
  {
    std::cerr << "Allocate failed\n";
    return EXIT_FAILURE;
  }
  // Channel c, texel t, term i: g = c + t + i; image k: p = (k + 1) * (i + 1).
  for (int c = 0; c < 3; ++c)
  {
    for (int t = 0; t < 6; ++t)
      for (int i = 0; i < 2; ++i)
        model->GetGeometryMaps(c)->SetComponent(t, i, c + t + i);
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 2; ++i)
        model->GetPAFs(c)->SetComponent(k, i, (k + 1.0) * (i + 1.0));
  }
  // Texel (1, 1) is t = 4; image 2.
  double rgb[3];
  model->Evaluate(1, 1, 2, 2, rgb);
  double expected[3];
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = (c + 4) * 3.0 + (c + 5) * 6.0;
  }
  bool ok = Near(rgb, expected, 0.0, "RGB, two terms");
  model->Evaluate(1, 1, 2, 1, rgb);
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = (c + 4) * 3.0;
  }
  ok &= Near(rgb, expected, 0.0, "RGB, one term");
  model->Evaluate(1, 1, 2, 99, rgb);
  for (int c = 0; c < 3; ++c)
  {
    expected[c] = (c + 4) * 3.0 + (c + 5) * 6.0;
  }
  ok &= Near(rgb, expected, 0.0, "terms clamped to N");

  // A linear transform: rgb = T^-1 * channels.
  const double singular[9] = { 1, 2, 3, 2, 4, 6, 0, 0, 1 };
  if (model->SetColorTransform(singular))
  {
    std::cerr << "a singular colour transform was accepted\n";
    ok = false;
  }
  const double t[9] = { 0.299, 0.587, 0.114, -0.169, -0.331, 0.5, 0.5, -0.419, -0.081 };
  ok &= model->SetColorTransform(t);
  model->SetColorModel(vtkBTFModel::LinearTransform);
  const double colour[3] = { 0.2, 0.5, 0.9 };
  double channels[3];
  for (int i = 0; i < 3; ++i)
  {
    channels[i] = t[3 * i] * colour[0] + t[3 * i + 1] * colour[1] + t[3 * i + 2] * colour[2];
  }
  model->ChannelsToRGB(channels, rgb);
  ok &= Near(rgb, colour, 1e-12, "linear transform round trip");

  // Log-YUV: c0 = log(Y + 1e-5), c1 = U / (Y + 1e-5), c2 = V / (Y + 1e-5).
  model->SetColorModel(vtkBTFModel::LogYUV);
  const double yuv[3] = { t[0] * colour[0] + t[1] * colour[1] + t[2] * colour[2],
    t[3] * colour[0] + t[4] * colour[1] + t[5] * colour[2],
    t[6] * colour[0] + t[7] * colour[1] + t[8] * colour[2] };
  const double logYUV[3] = { std::log(yuv[0] + 1e-5), yuv[1] / (yuv[0] + 1e-5),
    yuv[2] / (yuv[0] + 1e-5) };
  model->ChannelsToRGB(logYUV, rgb);
  ok &= Near(rgb, colour, 1e-12, "log-YUV round trip");

  // Log-RGB: c = log(rgb + 1e-5).
  model->SetColorModel(vtkBTFModel::LogRGB);
  const double logRGB[3] = { std::log(colour[0] + 1e-5), std::log(colour[1] + 1e-5),
    std::log(colour[2] + 1e-5) };
  model->ChannelsToRGB(logRGB, rgb);
  ok &= Near(rgb, colour, 1e-12, "log-RGB round trip");
  model->SetColorModel(vtkBTFModel::LogYUV);

  // Deep copies are independent, shallow copies share.
  model->GetSpectrum(0)->InsertNextValue(5.0);
  vtkNew<vtkBTFModel> deep;
  deep->DeepCopy(model);
  vtkNew<vtkBTFModel> shallow;
  shallow->ShallowCopy(model);
  model->GetGeometryMaps(1)->SetComponent(0, 0, -7.0);
  if (deep->GetGeometryMaps(1)->GetComponent(0, 0) != 1.0 ||
    shallow->GetGeometryMaps(1)->GetComponent(0, 0) != -7.0 ||
    deep->GetSpectrum(0)->GetValue(0) != 5.0 || deep->GetColorModel() != vtkBTFModel::LogYUV ||
    deep->GetNumberOfTerms() != 2 || deep->GetWidth() != 3)
  {
    std::cerr << "copies are wrong\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

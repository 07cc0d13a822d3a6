// vtkBTFFilterBank: the kernels' sums, norms and symmetries, responses to a
// constant image, periodicity (a circular shift of the input shifts the
// responses), agreement with a direct circular convolution on an image
// smaller than the support, the orientation convention, and bad input.
#include "vtkBTFFilterBank.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include "BTFSourcesTestUtilities.h"

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace
{
constexpr int F = 48;
constexpr int S = 49;

std::vector<double> Kernel(int f)
{
  vtkNew<vtkDoubleArray> taps;
  vtkBTFFilterBank::GetKernel(f, taps);
  return std::vector<double>(taps->GetPointer(0), taps->GetPointer(0) + S * S);
}

// The responses of the bank to one image.
vtkSmartPointer<vtkFloatArray> Filter(vtkImageData* image)
{
  vtkNew<vtkBTFFilterBank> bank;
  bank->SetInputData(image);
  bank->Update();
  return vtkFloatArray::SafeDownCast(
    bank->GetOutput()->GetPointData()->GetArray(vtkBTFFilterBank::RESPONSES_ARRAY()));
}

bool TestKernels()
{
  int counts[4] = { 0, 0, 0, 0 };
  for (int f = 0; f < F; ++f)
  {
    const int kind = vtkBTFFilterBank::GetFilterKind(f);
    ++counts[kind];
    const std::vector<double> k = Kernel(f);
    double sum = 0.0, l1 = 0.0, symmetric = 0.0, antisymmetric = 0.0;
    for (int t = 0; t < S * S; ++t)
    {
      sum += k[t];
      l1 += std::abs(k[t]);
      symmetric = std::max(symmetric, std::abs(k[t] - k[S * S - 1 - t]));
      antisymmetric = std::max(antisymmetric, std::abs(k[t] + k[S * S - 1 - t]));
    }
    const bool gaussian = kind == vtkBTFFilterBank::Gaussian;
    if (std::abs(sum - (gaussian ? 1.0 : 0.0)) > 1e-12 || std::abs(l1 - 1.0) > 1e-12)
    {
      std::cerr << "filter " << f << ": sum " << sum << ", L1 " << l1 << "\n";
      return false;
    }
    // Odd filters (first derivatives) flip sign under t -> -t, the others
    // are even.
    if ((kind == vtkBTFFilterBank::FirstDerivative ? antisymmetric : symmetric) > 1e-15)
    {
      std::cerr << "filter " << f << " lacks its point symmetry\n";
      return false;
    }
  }
  if (counts[0] != 18 || counts[1] != 18 || counts[2] != 4 || counts[3] != 8)
  {
    std::cerr << "wrong mix of filter kinds\n";
    return false;
  }
  // LM's scales: sqrt(2)^k, the LoGs also at 3 sqrt(2)^k.
  if (std::abs(vtkBTFFilterBank::GetFilterSigma(17) - 2.0 * std::sqrt(2.0)) > 1e-12 ||
    std::abs(vtkBTFFilterBank::GetFilterSigma(47) - 12.0) > 1e-12 ||
    std::abs(vtkBTFFilterBank::GetFilterOrientation(5) - 5.0 * vtkMath::Pi() / 6.0) > 1e-12 ||
    vtkBTFFilterBank::GetFilterKind(48) != -1)
  {
    std::cerr << "wrong filter parameters\n";
    return false;
  }
  return true;
}

bool TestConstant()
{
  auto image = btftest::MakeImage(24, 20, 2, [](int, int, int c) { return c ? -2.5 : 7.0; });
  vtkSmartPointer<vtkFloatArray> r = Filter(image);
  if (!r || r->GetNumberOfComponents() != 2 * F)
  {
    std::cerr << "no responses for a two-component image\n";
    return false;
  }
  for (vtkIdType t = 0; t < r->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < 2; ++c)
    {
      for (int f = 0; f < F; ++f)
      {
        const double expected =
          vtkBTFFilterBank::GetFilterKind(f) == vtkBTFFilterBank::Gaussian ? (c ? -2.5 : 7.0) : 0.0;
        if (std::abs(r->GetComponent(t, F * c + f) - expected) > 1e-5)
        {
          std::cerr << "constant image: filter " << f << " gives " << r->GetComponent(t, F * c + f)
                    << "\n";
          return false;
        }
      }
    }
  }
  return true;
}

bool TestShiftAndDirect()
{
  const int nx = 20, ny = 12, dx = 7, dy = 5;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> values(nx * ny);
  for (double& v : values)
  {
    v = u(rng);
  }
  auto image = btftest::MakeImage(nx, ny, 1, [&](int x, int y, int) { return values[x + nx * y]; });
  auto shifted = btftest::MakeImage(nx, ny, 1,
    [&](int x, int y, int) { return values[(x - dx + nx) % nx + nx * ((y - dy + ny) % ny)]; });
  vtkSmartPointer<vtkFloatArray> r = Filter(image);
  vtkSmartPointer<vtkFloatArray> rs = Filter(shifted);
  double worstShift = 0.0, worstDirect = 0.0;
  for (int f = 0; f < F; ++f)
  {
    const std::vector<double> k = Kernel(f);
    for (int y = 0; y < ny; ++y)
    {
      for (int x = 0; x < nx; ++x)
      {
        const double a = r->GetComponent(x + nx * y, f);
        const double b = rs->GetComponent((x + dx) % nx + nx * ((y + dy) % ny), f);
        worstShift = std::max(worstShift, std::abs(a - b));
      }
    }
    // r(p) = sum_t k(t) I(p - t) with the image periodic, at a few texels.
    for (int p = 0; p < nx * ny; p += 37)
    {
      const int x = p % nx, y = p / nx;
      double direct = 0.0;
      for (int j = 0; j < S; ++j)
      {
        for (int i = 0; i < S; ++i)
        {
          const int sx = ((x - (i - S / 2)) % nx + nx) % nx;
          const int sy = ((y - (j - S / 2)) % ny + ny) % ny;
          direct += k[i + S * j] * values[sx + nx * sy];
        }
      }
      worstDirect = std::max(worstDirect, std::abs(direct - r->GetComponent(p, f)));
    }
  }
  if (worstShift > 1e-6 || worstDirect > 1e-6)
  {
    std::cerr << "shift: " << worstShift << ", direct convolution: " << worstDirect << "\n";
    return false;
  }
  return true;
}

bool TestOrientation()
{
  // A pattern along y only: a filter that differentiates across y'
  // responds at theta = 0 (y' = y) and not at all at theta = pi / 2.
  const int n = 32;
  auto image = btftest::MakeImage(
    n, n, 1, [](int, int y, int) { return std::sin(2.0 * vtkMath::Pi() * 3.0 * y / n); });
  vtkSmartPointer<vtkFloatArray> r = Filter(image);
  for (int order = 0; order < 2; ++order)
  {
    const int across = 18 * order, along = 18 * order + 3; // theta 0 and pi / 2
    double strong = 0.0, weak = 0.0;
    for (vtkIdType t = 0; t < n * n; ++t)
    {
      strong = std::max(strong, std::abs(r->GetComponent(t, across)));
      weak = std::max(weak, std::abs(r->GetComponent(t, along)));
    }
    if (!(strong > 0.05) || weak > 1e-6 * strong)
    {
      std::cerr << "derivative " << order + 1 << ": across " << strong << ", along " << weak
                << "\n";
      return false;
    }
  }
  // The sign of a first derivative: d/dy of sin(w y) is w cos(w y) > 0 at y = 0.
  if (!(r->GetComponent(0, 0) > 0.0))
  {
    std::cerr << "first derivative at y = 0 is " << r->GetComponent(0, 0) << "\n";
    return false;
  }
  return true;
}

bool TestBadInput()
{
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkBTFFilterBank> bank;
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(4, 4, 3);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfTuples(48);
  scalars->FillValue(1.0f);
  volume->GetPointData()->SetScalars(scalars);
  bank->SetInputData(volume);
  if (btftest::Run(bank, errors) || errors->GetErrorMessage().find("2D image") == std::string::npos)
  {
    std::cerr << "a 3D image was not refused: " << errors->GetErrorMessage() << "\n";
    return false;
  }
  auto bare = vtkSmartPointer<vtkImageData>::New();
  bare->SetDimensions(4, 4, 1);
  bank->SetInputData(bare);
  if (btftest::Run(bank, errors) ||
    errors->GetErrorMessage().find("no point scalars") == std::string::npos)
  {
    std::cerr << "an image without scalars was not refused: " << errors->GetErrorMessage() << "\n";
    return false;
  }
  return true;
}
}

int TestBTFFilterBank(int, char*[])
{
  bool ok = true;
  ok = TestKernels() && ok;
  ok = TestConstant() && ok;
  ok = TestShiftAndDirect() && ok;
  ok = TestOrientation() && ok;
  ok = TestBadInput() && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFFactorize against samples of known singular values and structure.
#include "BTFSourcesTestUtilities.h"
#include "vtkAlgorithm.h"
#include "vtkBTFAngularGrid.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFModel.h"
#include "vtkBTFSample.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

namespace
{
using Columns = std::vector<std::vector<double>>;

// n orthonormal random vectors of length m (Gram-Schmidt, twice for safety).
Columns Orthonormal(int m, int n, std::mt19937& rng)
{
  std::normal_distribution<double> normal;
  Columns q(n, std::vector<double>(m));
  for (int j = 0; j < n; ++j)
  {
    for (double& v : q[j])
    {
      v = normal(rng);
    }
    for (int pass = 0; pass < 2; ++pass)
    {
      for (int i = 0; i < j; ++i)
      {
        double dot = 0.0;
        for (int r = 0; r < m; ++r)
        {
          dot += q[i][r] * q[j][r];
        }
        for (int r = 0; r < m; ++r)
        {
          q[j][r] -= dot * q[i][r];
        }
      }
      double norm = 0.0;
      for (double v : q[j])
      {
        norm += v * v;
      }
      for (double& v : q[j])
      {
        v /= std::sqrt(norm);
      }
    }
  }
  return q;
}

// A sample on a grid with m images whose texel x, image k, channel c value
// is value(x, k, c).
vtkSmartPointer<vtkImageData> MakeSample(
  int width, int height, const int grid[4], const std::function<double(int, int, int)>& value)
{
  vtkNew<vtkBTFAngularGrid> angular;
  angular->SetResolution(grid[0], grid[1], grid[2], grid[3]);
  const int m = static_cast<int>(angular->GetNumberOfImages());
  auto sample = vtkSmartPointer<vtkImageData>::New();
  vtkBTFSample::Allocate(sample, width, height, m);
  angular->StoreIn(sample);
  float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  const int texels = width * height;
  for (int k = 0; k < m; ++k)
    for (int x = 0; x < texels; ++x)
      for (int c = 0; c < 3; ++c)
        data[3 * (static_cast<size_t>(k) * texels + x) + c] = static_cast<float>(value(x, k, c));
  return sample;
}

// Largest |model - sample| relative to the largest |sample|, over all values.
double ReconstructionError(vtkBTFModel* model, vtkImageData* sample, int terms, bool relative)
{
  int dims[3];
  sample->GetDimensions(dims);
  const float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < dims[2]; ++k)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
      {
        double rgb[3];
        model->Evaluate(x, y, k, terms, rgb);
        for (int c = 0; c < 3; ++c)
        {
          const double v = data[3 * ((static_cast<size_t>(k) * dims[1] + y) * dims[0] + x) + c];
          const double e = std::abs(rgb[c] - v);
          worst = std::max(worst, relative ? e / std::abs(v) : e);
          largest = std::max(largest, std::abs(v));
        }
      }
  return relative ? worst : worst / largest;
}

const char* MethodName(int method)
{
  return method == vtkBTFFactorize::Exact ? "exact"
    : method == vtkBTFFactorize::Gram     ? "Gram"
                                          : "randomized";
}

// A consumer that asks its input for a number of terms.
class TermsConsumer : public vtkAlgorithm
{
public:
  static TermsConsumer* New();
  vtkTypeMacro(TermsConsumer, vtkAlgorithm);
  int Terms = 2;
  int Executions = 0;
  int Received = 0;

protected:
  TermsConsumer()
  {
    this->SetNumberOfInputPorts(1);
    this->SetNumberOfOutputPorts(0);
  }
  int FillInputPortInformation(int, vtkInformation* info) override
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkBTFModel");
    return 1;
  }
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override
  {
    if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
    {
      in[0]->GetInformationObject(0)->Set(vtkBTFModelAlgorithm::REQUESTED_TERMS(), this->Terms);
      return 1;
    }
    if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
    {
      ++this->Executions;
      this->Received = vtkBTFModel::GetData(in[0])->GetNumberOfTerms();
      return 1;
    }
    return this->Superclass::ProcessRequest(request, in, out);
  }
};
vtkStandardNewMacro(TermsConsumer);
}

int TestBTFFactorize(int, char*[])
{
  bool ok = true;
  std::mt19937 rng(42);
  const int grid[4] = { 2, 2, 2, 4 }; // 32 images
  const int width = 6, height = 4;    // 24 texels
  const std::vector<double> sigma = { 10.0, 5.0, 2.0, 1.0, 0.5 };
  const int r = static_cast<int>(sigma.size());
  std::vector<Columns> u, v;
  for (int c = 0; c < 3; ++c)
  {
    u.push_back(Orthonormal(width * height, r, rng));
    v.push_back(Orthonormal(32, r, rng));
  }
  auto known = MakeSample(width, height, grid,
    [&](int x, int k, int c)
    {
      double sum = 0.0;
      for (int i = 0; i < r; ++i)
      {
        sum += u[c][i][x] * sigma[i] * v[c][i][k];
      }
      return sum;
    });

  // 1. Known singular values recovered by every method; rank-r exact with r
  //    terms; the terms past the rank are zero, not NaN.
  for (int method : { vtkBTFFactorize::Exact, vtkBTFFactorize::Gram, vtkBTFFactorize::Randomized })
  {
    vtkNew<vtkBTFFactorize> factorize;
    factorize->SetInputData(known);
    factorize->SetMethod(method);
    factorize->SetNumberOfTerms(r + 3);
    factorize->Update();
    vtkBTFModel* model = factorize->GetOutput();
    for (int c = 0; c < 3; ++c)
    {
      vtkDoubleArray* spectrum = model->GetSpectrum(c);
      for (int i = 0; i < r; ++i)
      {
        const double e = std::abs(spectrum->GetValue(i) - sigma[i]) / sigma[i];
        if (!(e < 1e-5))
        {
          std::cerr << MethodName(method) << ": channel " << c << " singular value " << i << " is "
                    << spectrum->GetValue(i) << ", expected " << sigma[i] << "\n";
          ok = false;
        }
      }
    }
    const double e = ReconstructionError(model, known, r, false);
    if (!(e < 2e-6))
    {
      std::cerr << MethodName(method) << ": rank-" << r << " reconstruction error " << e << "\n";
      ok = false;
    }
    if (!(factorize->GetRelativeResidual() < 1e-10))
    {
      std::cerr << MethodName(method) << ": residual " << factorize->GetRelativeResidual() << "\n";
      ok = false;
    }
  }

  // 1b. A sample of exact rank 2 in float (integer factors): the terms past
  //     the rank are exact zeros, not NaN, and 2 terms reconstruct it.
  {
    auto rank2 = MakeSample(width, height, grid,
      [](int x, int k, int c)
      { return (1 + x % 3) * (2 + k % 5) + (c + 1) * (x % 2) * (1 + k % 3); });
    for (int method :
      { vtkBTFFactorize::Exact, vtkBTFFactorize::Gram, vtkBTFFactorize::Randomized })
    {
      vtkNew<vtkBTFFactorize> factorize;
      factorize->SetInputData(rank2);
      factorize->SetMethod(method);
      factorize->SetNumberOfTerms(5);
      factorize->Update();
      vtkBTFModel* model = factorize->GetOutput();
      for (int c = 0; c < 3; ++c)
      {
        for (int i = 2; i < 5; ++i)
        {
          for (vtkIdType x = 0; x < width * height; ++x)
          {
            const float g = model->GetGeometryMaps(c)->GetComponent(x, i);
            const float p = model->GetPAFs(c)->GetComponent(x, i);
            if (g != 0.0f || p != 0.0f)
            {
              std::cerr << MethodName(method) << ": term " << i << " past the rank is " << g << ", "
                        << p << "\n";
              ok = false;
              x = width * height;
            }
          }
        }
      }
      const double e = ReconstructionError(model, rank2, 2, false);
      if (!(e < 1e-6))
      {
        std::cerr << MethodName(method) << ": rank-2 reconstruction error " << e << "\n";
        ok = false;
      }
    }
  }

  // 2. Fewer terms than the rank: the residual is the tail of the spectrum.
  {
    vtkNew<vtkBTFFactorize> factorize;
    factorize->SetInputData(known);
    factorize->SetMethodToExact();
    factorize->SetNumberOfTerms(2);
    factorize->Update();
    double total = 0.0, tail = 0.0;
    for (int i = 0; i < r; ++i)
    {
      total += sigma[i] * sigma[i];
      tail += i >= 2 ? sigma[i] * sigma[i] : 0.0;
    }
    if (std::abs(factorize->GetRelativeResidual() - tail / total) > 1e-6)
    {
      std::cerr << "residual at 2 terms " << factorize->GetRelativeResidual() << ", expected "
                << tail / total << "\n";
      ok = false;
    }
    // With a budget, the smallest N meeting it.
    factorize->SetResidualBudget(0.5 * tail / total + 1e-9);
    factorize->Update();
    double tail3 = tail - sigma[2] * sigma[2];
    const int expectedTerms = tail3 / total <= 0.5 * tail / total + 1e-9 ? 3 : 4;
    if (factorize->GetComputedTerms() != expectedTerms)
    {
      std::cerr << "budget chose " << factorize->GetComputedTerms() << " terms, expected "
                << expectedTerms << "\n";
      ok = false;
    }
  }

  // 3. A constant sample needs one term.
  {
    auto constant = MakeSample(width, height, grid, [](int, int, int c) { return 0.25 + 0.1 * c; });
    vtkNew<vtkBTFFactorize> factorize;
    factorize->SetInputData(constant);
    factorize->SetResidualBudget(1e-9);
    factorize->Update();
    if (factorize->GetComputedTerms() != 1 ||
      ReconstructionError(factorize->GetOutput(), constant, 1, false) > 1e-6)
    {
      std::cerr << "a constant sample took " << factorize->GetComputedTerms() << " terms\n";
      ok = false;
    }
  }

  // 4. N above the rank is clamped with a warning; N = 0 is rejected.
  {
    vtkNew<vtkBTFFactorize> factorize;
    vtkNew<vtkTest::ErrorObserver> warnings, errors;
    factorize->AddObserver(vtkCommand::WarningEvent, warnings);
    factorize->AddObserver(vtkCommand::ErrorEvent, errors);
    vtkNew<vtkTest::ErrorObserver> pipelineErrors;
    factorize->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipelineErrors);
    factorize->SetInputData(known);
    factorize->SetMethodToExact();
    factorize->SetNumberOfTerms(100);
    factorize->Update();
    if (btftest::CountMessages(warnings->GetWarningMessage(), "Warning: In ") != 1 ||
      factorize->GetOutput()->GetNumberOfTerms() != 24)
    {
      std::cerr << "N = 100 on a rank-24 sample: "
                << btftest::CountMessages(warnings->GetWarningMessage(), "Warning: In ")
                << " warnings, " << factorize->GetOutput()->GetNumberOfTerms() << " terms\n";
      ok = false;
    }
    factorize->SetNumberOfTerms(0);
    factorize->Update();
    if (btftest::CountMessages(errors->GetErrorMessage()) != 1 ||
      errors->GetErrorMessage().find("at least 1") == std::string::npos ||
      factorize->GetOutput()->GetNumberOfTerms() != 0)
    {
      std::cerr << "N = 0 was not rejected: " << errors->GetErrorMessage() << "\n";
      ok = false;
    }
  }

  // 5. NaN or Inf: rejected (by vtkBTFSample::Validate) with the texel named.
  for (double bad : { std::nan(""), HUGE_VAL })
  {
    auto broken = MakeSample(width, height, grid,
      [&](int x, int k, int c) { return x == 5 + 6 * 2 && k == 7 && c == 1 ? bad : 1.0; });
    vtkNew<vtkBTFFactorize> factorize;
    vtkNew<vtkTest::ErrorObserver> errors;
    factorize->AddObserver(vtkCommand::ErrorEvent, errors);
    vtkNew<vtkTest::ErrorObserver> pipelineErrors;
    factorize->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipelineErrors);
    factorize->SetInputData(broken);
    factorize->Update();
    if (btftest::CountMessages(errors->GetErrorMessage()) != 1 ||
      errors->GetErrorMessage().find("invalid BTF sample: the sample has a non-finite value") ==
        std::string::npos ||
      errors->GetErrorMessage().find("at texel (5, 2), image 7, channel 1") == std::string::npos)
    {
      std::cerr << "a non-finite value was not named: '" << errors->GetErrorMessage() << "'\n";
      ok = false;
    }
  }

  // 6. HDR: a rank-1 sample spanning 1e-6 to 1e6 keeps its relative error.
  for (int method : { vtkBTFFactorize::Exact, vtkBTFFactorize::Gram, vtkBTFFactorize::Randomized })
  {
    auto hdr = MakeSample(width, height, grid,
      [](int x, int k, int c)
      {
        return std::pow(10.0, -3.0 + 6.0 * x / 23.0) * std::pow(10.0, -3.0 + 6.0 * k / 31.0) *
          (1.0 + 0.5 * c);
      });
    vtkNew<vtkBTFFactorize> factorize;
    factorize->SetInputData(hdr);
    factorize->SetMethod(method);
    factorize->SetNumberOfTerms(1);
    factorize->Update();
    const double e = ReconstructionError(factorize->GetOutput(), hdr, 1, true);
    if (!(e < 1e-5))
    {
      std::cerr << MethodName(method) << ": HDR relative error " << e << "\n";
      ok = false;
    }
  }

  // 7. A 1 x 1 texel sample and a single-image sample.
  for (int shape = 0; shape < 2; ++shape)
  {
    const int one[4] = { 1, 1, 1, 1 };
    auto tiny = shape == 0 ? MakeSample(1, 1, grid, [](int, int k, int c) { return 1.0 + k + c; })
                           : MakeSample(5, 3, one, [](int x, int, int c) { return 2.0 + x * c; });
    for (int method :
      { vtkBTFFactorize::Exact, vtkBTFFactorize::Gram, vtkBTFFactorize::Randomized })
    {
      vtkNew<vtkBTFFactorize> factorize;
      vtkNew<vtkTest::ErrorObserver> warnings;
      factorize->AddObserver(vtkCommand::WarningEvent, warnings);
      factorize->SetInputData(tiny);
      factorize->SetMethod(method);
      factorize->SetNumberOfTerms(3);
      factorize->Update();
      if (factorize->GetOutput()->GetNumberOfTerms() != 1 ||
        ReconstructionError(factorize->GetOutput(), tiny, 1, false) > 1e-6)
      {
        std::cerr << MethodName(method) << ": degenerate shape " << shape << " failed\n";
        ok = false;
      }
    }
  }

  // 8. Determinism, and the decorrelated colour mode reconstructs too.
  {
    vtkNew<vtkBTFFactorize> a, b;
    for (vtkBTFFactorize* f : { a.Get(), b.Get() })
    {
      f->SetInputData(known);
      f->SetNumberOfTerms(3);
      f->SetColorModeToDecorrelated();
      f->Update();
    }
    for (int c = 0; c < 3; ++c)
    {
      if (std::memcmp(a->GetOutput()->GetGeometryMaps(c)->GetPointer(0),
            b->GetOutput()->GetGeometryMaps(c)->GetPointer(0), sizeof(float) * 24 * 3) != 0)
      {
        std::cerr << "two runs differ\n";
        ok = false;
      }
    }
    a->SetNumberOfTerms(15);
    a->Update();
    const double e = ReconstructionError(a->GetOutput(), known, 15, false);
    if (!(e < 2e-6) || a->GetOutput()->GetColorModel() != vtkBTFModel::LinearTransform)
    {
      std::cerr << "decorrelated reconstruction error " << e << "\n";
      ok = false;
    }
  }

  // 9. Demand-driven: a consumer asking for 2 terms gets 2 computed; asking
  //    again re-executes only when the request changes; the request stays
  //    out of the sample's information and ends with the consumer's update,
  //    so that a plain Update() computes NumberOfTerms.
  {
    vtkNew<vtkBTFFactorize> factorize;
    factorize->SetInputData(known);
    factorize->SetNumberOfTerms(20);
    vtkNew<TermsConsumer> consumer;
    consumer->SetInputConnection(factorize->GetOutputPort());
    consumer->Update();
    const int first = factorize->GetComputedTerms();
    consumer->Terms = 4;
    consumer->Modified();
    consumer->Update();
    if (first != 2 || factorize->GetComputedTerms() != 4 || consumer->Received != 4 ||
      factorize->GetInputInformation(0, 0)->Has(vtkBTFModelAlgorithm::REQUESTED_TERMS()))
    {
      std::cerr << "a consumer asking for 2 then 4 terms got " << first << " then "
                << factorize->GetComputedTerms() << "\n";
      ok = false;
    }
    factorize->Update();
    if (factorize->GetOutput()->GetNumberOfTerms() != 20)
    {
      std::cerr << "a plain Update() after a request for 4 terms gave "
                << factorize->GetOutput()->GetNumberOfTerms() << ", not 20\n";
      ok = false;
    }
  }

  // 10. Values near FLT_MAX (found from outside: Inf geometry maps from the
  //     exact and Gram methods, a NaN spectrum that changed between runs
  //     from the randomized one). A spike of 3e38 among ones fits the model
  //     (the spike is one term's geometry map value): every method
  //     reconstructs it, finite, the same bytes over two runs. FLT_MAX
  //     everywhere does not fit (a geometry map value is sqrt(32) FLT_MAX):
  //     a clear error naming the largest value, and no model.
  for (int method : { vtkBTFFactorize::Exact, vtkBTFFactorize::Gram, vtkBTFFactorize::Randomized })
  {
    const double spike = 3e38;
    auto large = MakeSample(
      width, height, grid, [&](int x, int k, int) { return x == 9 && k == 20 ? spike : 1.0; });
    std::vector<float> first;
    for (int run = 0; run < 2; ++run)
    {
      vtkNew<vtkBTFFactorize> factorize;
      factorize->SetInputData(large);
      factorize->SetMethod(method);
      factorize->SetNumberOfTerms(2);
      factorize->Update();
      vtkBTFModel* model = factorize->GetOutput();
      if (model->GetNumberOfTerms() != 2)
      {
        std::cerr << MethodName(method) << ": a spike of 3e38 gave no model\n";
        ok = false;
        break;
      }
      double rgb[3];
      model->Evaluate(9 % width, 9 / width, 20, 2, rgb);
      const double e = ReconstructionError(model, large, 2, false);
      if (!(std::abs(rgb[1] - spike) < 1e-6 * spike) || !(e < 1e-6) ||
        !std::isfinite(model->GetSpectrum(0)->GetValue(0)))
      {
        std::cerr << MethodName(method) << ": a spike of 3e38 reconstructed as " << rgb[1]
                  << ", error " << e << "\n";
        ok = false;
      }
      const float* g = model->GetGeometryMaps(0)->GetPointer(0);
      const std::vector<float> maps(g, g + 24 * 2);
      if (run == 1 && std::memcmp(maps.data(), first.data(), sizeof(float) * maps.size()) != 0)
      {
        std::cerr << MethodName(method) << ": a spike of 3e38 gave different runs\n";
        ok = false;
      }
      first = maps;
    }

    auto saturated = MakeSample(
      width, height, grid, [](int, int, int) { return std::numeric_limits<float>::max(); });
    vtkNew<vtkBTFFactorize> factorize;
    vtkNew<vtkTest::ErrorObserver> errors;
    factorize->AddObserver(vtkCommand::ErrorEvent, errors);
    vtkNew<vtkTest::ErrorObserver> pipelineErrors;
    factorize->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, pipelineErrors);
    factorize->SetInputData(saturated);
    factorize->SetMethod(method);
    factorize->SetNumberOfTerms(2);
    factorize->Update();
    if (btftest::CountMessages(errors->GetErrorMessage()) != 1 ||
      errors->GetErrorMessage().find("beyond the float range") == std::string::npos ||
      errors->GetErrorMessage().find("largest value is 3.40282e+38") == std::string::npos ||
      factorize->GetOutput()->GetNumberOfTerms() != 0)
    {
      std::cerr << MethodName(method) << ": FLT_MAX everywhere gave '" << errors->GetErrorMessage()
                << "'\n";
      ok = false;
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// vtkBTFQuantize: the values each mode stores, the balancing of the 8-bit
// mode, and the added error against a brute-force reconstruction.
#include "vtkBTFAngularGrid.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFModel.h"
#include "vtkBTFQuantize.h"
#include "vtkBTFSample.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <Eigen/Core>

#include <cmath>
#include <iostream>
#include <random>

namespace
{
// RMS over channels, texels and images of the difference of two models.
double BruteForceRMSE(vtkBTFModel* a, vtkBTFModel* b)
{
  double sum = 0.0;
  const int n = a->GetNumberOfTerms();
  for (int c = 0; c < 3; ++c)
    for (vtkIdType x = 0; x < a->GetWidth() * a->GetHeight(); ++x)
      for (vtkIdType k = 0; k < a->GetNumberOfImages(); ++k)
      {
        double va = 0.0, vb = 0.0;
        for (int i = 0; i < n; ++i)
        {
          va += static_cast<double>(a->GetGeometryMaps(c)->GetComponent(x, i)) *
            a->GetPAFs(c)->GetComponent(k, i);
          vb += static_cast<double>(b->GetGeometryMaps(c)->GetComponent(x, i)) *
            b->GetPAFs(c)->GetComponent(k, i);
        }
        sum += (va - vb) * (va - vb);
      }
  return std::sqrt(sum / (3.0 * a->GetWidth() * a->GetHeight() * a->GetNumberOfImages()));
}
}

int TestBTFQuantize(int, char*[])
{
  bool ok = true;
  vtkNew<vtkBTFAngularGrid> grid;
  grid->SetUniformResolution(2);
  vtkNew<vtkImageData> sample;
  vtkBTFSample::Allocate(sample, 8, 8, 16);
  grid->StoreIn(sample);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  float* data = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);
  for (vtkIdType i = 0; i < 3 * 64 * 16; ++i)
  {
    data[i] = uniform(rng) * (1.0f + (i / 192) % 4);
  }
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputData(sample);
  factorize->SetMethodToExact();
  factorize->SetNumberOfTerms(6);
  factorize->Update();
  vtkBTFModel* model = factorize->GetOutput();

  vtkNew<vtkBTFQuantize> quantize;
  quantize->SetInputConnection(factorize->GetOutputPort());
  double previousError = -1.0;
  for (int mode : { vtkBTFModel::Float32, vtkBTFModel::Float16, vtkBTFModel::Int8 })
  {
    quantize->SetQuantization(mode);
    quantize->Update();
    vtkBTFModel* q = quantize->GetOutput();
    const double brute = BruteForceRMSE(model, q);
    std::cout << "mode " << mode << ": added RMSE " << quantize->GetAddedRMSE() << " (brute force "
              << brute << "), relative " << quantize->GetAddedRelativeError() << "\n";
    if (std::abs(quantize->GetAddedRMSE() - brute) > 1e-6 * (brute + 1e-9) + 1e-9)
    {
      std::cerr << "mode " << mode << ": AddedRMSE disagrees with the brute-force RMSE\n";
      ok = false;
    }
    if (!(quantize->GetAddedRMSE() > previousError) && mode != vtkBTFModel::Float32)
    {
      std::cerr << "mode " << mode << " does not add more error than the previous one\n";
      ok = false;
    }
    previousError = quantize->GetAddedRMSE();
    if (q->GetQuantization() != mode)
    {
      std::cerr << "the output does not record its quantization\n";
      ok = false;
    }
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 6; ++i)
      {
        vtkFloatArray* arrays[2] = { q->GetGeometryMaps(c), q->GetPAFs(c) };
        const double scales[2] = { q->GetGeometryScales(c)->GetValue(i),
          q->GetPAFScales(c)->GetValue(i) };
        double meanSquare[2] = { 0, 0 };
        for (int a = 0; a < 2; ++a)
        {
          double largest = 0.0;
          for (vtkIdType r = 0; r < arrays[a]->GetNumberOfTuples(); ++r)
          {
            const float v = arrays[a]->GetTypedComponent(r, i);
            meanSquare[a] += static_cast<double>(v) * v / arrays[a]->GetNumberOfTuples();
            if (mode == vtkBTFModel::Float32)
            {
              vtkFloatArray* original = a ? model->GetPAFs(c) : model->GetGeometryMaps(c);
              ok &= v == original->GetTypedComponent(r, i);
            }
            else if (mode == vtkBTFModel::Float16)
            {
              ok &= v == static_cast<float>(Eigen::half(v));
            }
            else
            {
              const double level = v / scales[a];
              largest = std::max(largest, std::abs(level));
              if (std::abs(level - std::round(level)) > 1e-3 || std::abs(level) > 127.0 + 1e-3)
              {
                std::cerr << "term " << i << ": " << v << " is not an integer in [-127, 127] times "
                          << scales[a] << "\n";
                ok = false;
                r = arrays[a]->GetNumberOfTuples();
              }
            }
          }
          if (mode == vtkBTFModel::Int8 && std::abs(largest - 127.0) > 1e-3)
          {
            std::cerr << "term " << i << " does not use the full range: " << largest << "\n";
            ok = false;
          }
        }
        // Balanced: the geometry map and the PAF have about the same mean square.
        if (mode == vtkBTFModel::Int8 && std::abs(meanSquare[0] / meanSquare[1] - 1.0) > 0.05)
        {
          std::cerr << "term " << i << " is not balanced: " << meanSquare[0] << " vs "
                    << meanSquare[1] << "\n";
          ok = false;
        }
      }
    }
    if (!ok)
    {
      std::cerr << "mode " << mode << " stores wrong values\n";
      break;
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

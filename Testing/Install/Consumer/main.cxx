// Built against an install prefix through find_package(vtkbtf): the
// elevated concentric map and its inverse, a small ray-traced sample, its
// full-rank factorization (which must give the sample back) and a model file
// written and read back (which must give the same model). Exits non-zero on
// any mismatch. Usage: vtkbtf_consumer MODEL_FILE
#include "vtkBTFConcentricMap.h"
#include "vtkBTFFactorize.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFModel.h"
#include "vtkBTFModelReader.h"
#include "vtkBTFModelWriter.h"
#include "vtkBTFSample.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: " << argv[0] << " MODEL_FILE\n";
    return 2;
  }

  // Omega and its inverse.
  double dir[3], st[2];
  vtkBTFConcentricMap::SquareToDirection(0.3, 0.8, dir);
  vtkBTFConcentricMap::DirectionToSquare(dir, st);
  const double length = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (std::abs(length - 1.0) > 1e-12 || dir[2] < 0.0 || std::abs(st[0] - 0.3) > 1e-12 ||
    std::abs(st[1] - 0.8) > 1e-12)
  {
    std::cerr << "concentric map round trip: (0.3, 0.8) -> (" << dir[0] << ", " << dir[1] << ", "
              << dir[2] << ") -> (" << st[0] << ", " << st[1] << ")\n";
    return 1;
  }

  // An 8 x 8 hole sample on the 2 x 2 x 2 x 2 grid: 16 images.
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToHole();
  source->SetTextureSize(8, 8);
  source->SetAngularResolution(2, 2, 2, 2);
  source->SetRaysPerTexel(1);
  source->Update();
  vtkImageData* sample = source->GetOutput();
  int dims[3];
  sample->GetDimensions(dims);
  if (dims[0] != 8 || dims[1] != 8 || dims[2] != 16 || !vtkBTFSample::GetBTFArray(sample))
  {
    std::cerr << "the sample is " << dims[0] << " x " << dims[1] << " x " << dims[2]
              << ", not 8 x 8 x 16 with a BTF array\n";
    return 1;
  }
  const float* values = vtkBTFSample::GetBTFArray(sample)->GetPointer(0);

  // All 16 terms: the model is the sample up to float rounding.
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputData(sample);
  factorize->SetMethodToExact();
  factorize->SetNumberOfTerms(dims[2]);
  factorize->Update();
  vtkBTFModel* model = factorize->GetOutput();
  if (model->GetNumberOfTerms() != dims[2])
  {
    std::cerr << "the model has " << model->GetNumberOfTerms() << " terms, not " << dims[2] << "\n";
    return 1;
  }
  double largest = 0.0, worst = 0.0;
  for (int k = 0; k < dims[2]; ++k)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
      {
        double rgb[3];
        model->Evaluate(x, y, k, dims[2], rgb);
        for (int c = 0; c < 3; ++c)
        {
          const double v = values[3 * ((k * dims[1] + y) * dims[0] + x) + c];
          largest = std::max(largest, std::abs(v));
          worst = std::max(worst, std::abs(rgb[c] - v));
        }
      }
  if (!(largest > 0.0) || worst > 1e-5 * largest)
  {
    std::cerr << "full-rank model: largest error " << worst << " for values up to " << largest
              << "\n";
    return 1;
  }

  // Through a model file (OpenEXR) and back: the same values exactly.
  std::remove(argv[1]);
  vtkNew<vtkBTFModelWriter> writer;
  writer->SetInputData(model);
  writer->SetFileName(argv[1]);
  if (writer->Write() != 1)
  {
    std::cerr << "writing " << argv[1] << " failed\n";
    return 1;
  }
  vtkNew<vtkBTFModelReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkBTFModel* read = reader->GetOutput();
  if (read->GetWidth() != dims[0] || read->GetHeight() != dims[1] ||
    read->GetNumberOfImages() != dims[2] || read->GetNumberOfTerms() != dims[2])
  {
    std::cerr << "the model read back from " << argv[1] << " has other sizes\n";
    return 1;
  }
  for (int k = 0; k < dims[2]; ++k)
    for (int y = 0; y < dims[1]; ++y)
      for (int x = 0; x < dims[0]; ++x)
      {
        double a[3], b[3];
        model->Evaluate(x, y, k, dims[2], a);
        read->Evaluate(x, y, k, dims[2], b);
        if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
        {
          std::cerr << "the model read back differs at texel (" << x << ", " << y << "), image "
                    << k << "\n";
          return 1;
        }
      }

  std::cout << "vtkbtf consumer: concentric map, 8 x 8 x 16 sample, full-rank model (error "
            << worst / largest << " of the largest value), model file round trip: ok\n";
  return 0;
}

// The built-in patterns: names, their height fields' shapes, and samples
// that are valid, finite and within the energy bound of the shading model.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkDataArray.h"
#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>

namespace
{
constexpr double Pi = vtkMath::Pi();
}

int TestBTFHeightFieldSourcePatterns(int, char*[])
{
  bool ok = true;
  vtkNew<vtkBTFHeightFieldSource> source;
  // Names, in any case; an unknown name leaves the pattern alone.
  const char* names[] = { "tube", "HOLE", "Bean", "weave", "user" };
  for (int p = 0; p < 5; ++p)
  {
    if (!source->SetPatternByName(names[p]) || source->GetPattern() != p ||
      std::strcmp(source->GetPatternAsString(), vtkBTFHeightFieldSource::GetPatternName(p)) != 0)
    {
      std::cerr << "SetPatternByName(" << names[p] << ") failed\n";
      ok = false;
    }
  }
  if (source->SetPatternByName("plaster") || source->SetPatternByName(nullptr) ||
    source->GetPattern() != vtkBTFHeightFieldSource::User)
  {
    std::cerr << "an unknown name was accepted\n";
    ok = false;
  }

  source->SetTextureSize(32, 32);
  source->SetAngularResolution(2, 2, 2, 2);
  source->SetRaysPerTexel(2);
  const double ks = source->GetSpecularAlbedo(), e = source->GetSpecularExponent();
  // max over n of n.l [a / pi + ks (e + 8) / (8 pi) (n.h)^e] with a <= 1.
  const double bound = 1.0 / Pi + ks * (e + 8.0) / (8.0 * Pi);
  for (int p = vtkBTFHeightFieldSource::Tube; p <= vtkBTFHeightFieldSource::Weave; ++p)
  {
    const char* name = vtkBTFHeightFieldSource::GetPatternName(p);
    source->SetPattern(p);
    source->SetHeightScale(1.0);
    vtkNew<vtkImageData> field, doubled;
    if (!source->GenerateHeightField(field))
    {
      std::cerr << name << ": no height field\n";
      ok = false;
      continue;
    }
    source->SetHeightScale(2.0);
    source->GenerateHeightField(doubled);
    source->SetHeightScale(1.0);
    int dims[3];
    field->GetDimensions(dims);
    vtkDataArray* h = field->GetPointData()->GetArray("Height");
    vtkDataArray* h2 = doubled->GetPointData()->GetArray("Height");
    vtkDataArray* albedo = field->GetPointData()->GetArray("Albedo");
    if (dims[0] != 64 || dims[1] != 64 || !h || !h2 || !albedo)
    {
      std::cerr << name << ": the height field is not 64 x 64 with Height and Albedo\n";
      ok = false;
      continue;
    }
    double range[2];
    h->GetRange(range);
    bool scaled = true, alongY = true;
    for (vtkIdType id = 0; id < h->GetNumberOfTuples(); ++id)
    {
      scaled &= std::abs(h2->GetComponent(id, 0) - 2.0 * h->GetComponent(id, 0)) < 1e-5;
      alongY &= h->GetComponent(id, 0) == h->GetComponent(id % dims[0], 0);
    }
    std::cout << name << ": heights " << range[0] << " to " << range[1] << "\n";
    if (!(range[0] >= 0.0 && range[1] > 1.0 && range[1] < 32.0) || !scaled)
    {
      std::cerr << name << ": heights out of range or not scaled by HeightScale\n";
      ok = false;
    }
    // Tubes run along y: constant columns; the others vary along y.
    if (alongY != (p == vtkBTFHeightFieldSource::Tube))
    {
      std::cerr << name << ": wrong variation along y\n";
      ok = false;
    }
    if (p == vtkBTFHeightFieldSource::Tube && std::abs(range[1] - 0.1 * 32) > 0.05)
    {
      std::cerr << "tube: the radius is not 0.1 X\n";
      ok = false;
    }
    double a[2];
    for (int c = 0; c < 3; ++c)
    {
      albedo->GetRange(a, c);
      if (!(a[0] >= 0.0 && a[1] <= 1.0 && a[1] > a[0]))
      {
        std::cerr << name << ": albedo channel " << c << " is not a pattern in [0, 1]\n";
        ok = false;
      }
    }

    if (!btftest::Run(source))
    {
      std::cerr << name << ": the sample failed\n";
      ok = false;
      continue;
    }
    vtkImageData* sample = source->GetOutput();
    const std::string problem = vtkBTFSample::Validate(sample);
    vtkDataArray* btf = sample->GetPointData()->GetArray("BTF");
    double lo = 0.0, hi = 0.0;
    bool finite = true;
    for (vtkIdType id = 0; id < btf->GetNumberOfValues(); ++id)
    {
      const double v = btf->GetVariantValue(id).ToDouble();
      finite &= std::isfinite(v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (!problem.empty() || !finite || lo < 0.0 || !(hi > 0.0) || hi > bound)
    {
      std::cerr << name << ": sample invalid (" << problem << ") or values outside [0, " << bound
                << "]: " << lo << " to " << hi << "\n";
      ok = false;
    }
    if (source->GetNumberOfEvaluations() != 32.0 * 32 * 16 * 2)
    {
      std::cerr << name << ": wrong evaluation count " << source->GetNumberOfEvaluations() << "\n";
      ok = false;
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

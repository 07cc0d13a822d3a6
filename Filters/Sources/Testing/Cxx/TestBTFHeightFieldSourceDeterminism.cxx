// Determinism, in the fast and the exact mode: the same seed gives the same
// bytes, also on one or three threads; a different seed gives different
// bytes with jitter on, and no difference with jitter off.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkSMPTools.h"

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
std::vector<float> Generate(int mode, int pattern, unsigned int seed, bool jitter, int threads = 0)
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetMode(mode);
  source->SetPattern(pattern);
  source->SetTextureSize(16, 16);
  source->SetAngularResolution(2, 2, 2, 2);
  source->SetRaysPerTexel(4);
  source->SetSeed(seed);
  source->SetJitter(jitter);
  bool ok = false;
  if (threads > 0)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads }, [&]() { ok = btftest::Run(source); });
  }
  else
  {
    ok = btftest::Run(source);
  }
  std::vector<float> bytes;
  if (ok)
  {
    vtkFloatArray* btf = vtkBTFSample::GetBTFArray(source->GetOutput());
    bytes.assign(btf->GetPointer(0), btf->GetPointer(0) + 3 * btf->GetNumberOfTuples());
  }
  return bytes;
}

bool Same(const std::vector<float>& a, const std::vector<float>& b)
{
  return !a.empty() && a.size() == b.size() &&
    std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}
}

int TestBTFHeightFieldSourceDeterminism(int, char*[])
{
  bool ok = true;
  for (int mode : { vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Exact })
  {
    for (int pattern = vtkBTFHeightFieldSource::Tube; pattern <= vtkBTFHeightFieldSource::Weave;
         ++pattern)
    {
      const std::string name = std::string(vtkBTFHeightFieldSource::GetPatternName(pattern)) +
        (mode == vtkBTFHeightFieldSource::Exact ? " (exact)" : " (fast)");
      const auto a = Generate(mode, pattern, 7, true);
      if (a.size() != 16 * 16 * 16 * 3)
      {
        std::cerr << name << ": wrong size " << a.size() << "\n";
        ok = false;
        continue;
      }
      if (!Same(a, Generate(mode, pattern, 7, true)))
      {
        std::cerr << name << ": two runs with the same seed differ\n";
        ok = false;
      }
      if (!Same(a, Generate(mode, pattern, 7, true, 1)) ||
        !Same(a, Generate(mode, pattern, 7, true, 3)))
      {
        std::cerr << name << ": one or three threads and the default differ\n";
        ok = false;
      }
      if (Same(a, Generate(mode, pattern, 8, true)))
      {
        std::cerr << name << ": another seed gives the same bytes with jitter on\n";
        ok = false;
      }
      const auto fixed = Generate(mode, pattern, 7, false);
      if (Same(a, fixed) || !Same(fixed, Generate(mode, pattern, 8, false)))
      {
        std::cerr << name << ": with jitter off the seed must not matter\n";
        ok = false;
      }
    }
  }
  std::cout << "threads by default: " << vtkSMPTools::GetEstimatedNumberOfThreads() << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

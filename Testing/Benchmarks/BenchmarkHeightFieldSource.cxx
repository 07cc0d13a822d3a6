// Benchmark of vtkBTFHeightFieldSource, both modes.
//
// Cost: the default sample (128 x 128 texels, 8 x 8 x 8 x 8 = 4,096 images,
// 4 rays per texel, each mode's own oversampling) for each built-in pattern
// in the fast and in the exact mode, against baselines measured in the same
// process: the same sample at 1 ray per texel, the first pattern in the
// exact mode at oversampling 2 (the fast mode's grid), and a reduced sample
// on one thread versus all threads (best of three each). The machine's load
// average is recorded: other work on it lengthens the wall times, not the
// CPU times.
//
// Error: for each pattern, a 128^2 sample of 24 (view, light) pairs, views
// and lights at 15 deg (near-normal) and 76 deg (grazing) in several
// azimuths (view = light among them), as PSNR (peak = the reference's
// maximum) over all pairs and per class of (view, light) elevation against
// two exact references with 64 fixed rays per texel and facet normals: the
// converged one at Oversampling 16 (the pattern itself), and the one on the
// default height grid at Oversampling 2 (the renderer's own error on the
// same heights). Measured: the fast and the exact mode (facet and
// interpolated normals) at the defaults (4 jittered rays, oversampling 2 in
// the fast mode and 4 in the exact), the exact mode at oversampling 2, the
// fast mode with 64 fixed rays (its error without ray noise), and both
// modes at Oversampling 4 with 16 rays. The converged reference's own error
// is bounded by an exact sample at Oversampling 8 with 64 jittered rays.
//
// Usage: vtkBTFBenchmarkHeightFieldSource [output folder] [pattern ...]
// Writes <output folder>/heightfield_source.json (default: build/benchmarks).
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <sys/stat.h>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The accuracy sample's classes of (view, light) elevation.
const char* const ClassNames[4] = { "near_view_near_light", "near_view_grazing_light",
  "grazing_view_near_light", "grazing_view_grazing_light" };

// PSNR in dB over all pairs and per class; NaN where not measured.
struct Error
{
  double All = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 4> Class = { All, All, All, All };
  double Worst() const { return *std::min_element(this->Class.begin(), this->Class.end()); }
};

struct Run
{
  std::string Label, Pattern;
  int Size = 128, Grid = 8, Rays = 4, Threads = 0;
  int Mode = vtkBTFHeightFieldSource::Fast;
  int Normals = vtkBTFHeightFieldSource::Facet;
  // The parameter (0: the mode's own) and the nodes per texel it gave.
  int Oversampling = 0, EffectiveOversampling = 0;
  bool Jitter = true;
  // On the accuracy sample's direction list (Grid unused), keeping Values.
  bool Accuracy = false;
  std::vector<float> Values;
  // PSNR against the references (accuracy runs): the converged one and the
  // one on the same height grid.
  Error Converged, SameGrid;
  double Seconds = 0.0, CpuSeconds = 0.0, Evaluations = 0.0;
  double Checksum = 0.0;
  bool Valid = false;
  double RaysPerSecond() const
  {
    return this->Seconds > 0.0 ? this->Evaluations / this->Seconds : 0.0;
  }
};

double CpuSeconds()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a;
  in >> a;
  return a.empty() ? "unknown" : a;
}

// vtkSMPTools' estimate after a LocalScope is not reliable: keep the first.
int DefaultThreads = 0;

// The accuracy sample's (view, light) pairs and the class of each: views
// at 15 and 76 deg in azimuths 0 and 135 deg, lights at 15 and 76 deg in
// azimuths 0, 135 and 225 deg.
struct AccuracyPairs
{
  vtkNew<vtkDoubleArray> Views, Lights;
  std::vector<int> Class;

  AccuracyPairs()
  {
    this->Views->SetNumberOfComponents(3);
    this->Lights->SetNumberOfComponents(3);
    auto direction = [](double theta, double phi)
    {
      theta *= Pi / 180.0;
      phi *= Pi / 180.0;
      return std::array<double, 3>{ std::sin(theta) * std::cos(phi),
        std::sin(theta) * std::sin(phi), std::cos(theta) };
    };
    for (double thetaV : { 15.0, 76.0 })
    {
      for (double phiV : { 0.0, 135.0 })
      {
        for (double thetaL : { 15.0, 76.0 })
        {
          for (double phiL : { 0.0, 135.0, 225.0 })
          {
            this->Views->InsertNextTuple(direction(thetaV, phiV).data());
            this->Lights->InsertNextTuple(direction(thetaL, phiL).data());
            this->Class.push_back(2 * (thetaV > 45.0) + (thetaL > 45.0));
          }
        }
      }
    }
  }
};
AccuracyPairs* Pairs = nullptr;

void Generate(Run& run)
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternByName(run.Pattern.c_str());
  source->SetTextureSize(run.Size, run.Size);
  source->SetAngularResolution(run.Grid, run.Grid, run.Grid, run.Grid);
  if (run.Accuracy)
  {
    source->SetViewDirections(Pairs->Views);
    source->SetLightDirections(Pairs->Lights);
  }
  source->SetRaysPerTexel(run.Rays);
  source->SetMode(run.Mode);
  source->SetShadingNormals(run.Normals);
  source->SetOversampling(run.Oversampling);
  source->SetJitter(run.Jitter);
  auto go = [&]()
  {
    const double cpu0 = CpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    source->Update();
    run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.CpuSeconds = CpuSeconds() - cpu0;
  };
  if (run.Threads > 0)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ run.Threads }, go);
  }
  else
  {
    run.Threads = DefaultThreads;
    go();
  }
  vtkImageData* sample = source->GetOutput();
  run.Valid = vtkBTFSample::Validate(sample).empty();
  run.Evaluations = source->GetNumberOfEvaluations();
  run.EffectiveOversampling = source->GetEffectiveOversampling();
  if (vtkFloatArray* btf = vtkBTFSample::GetBTFArray(sample))
  {
    const float* p = btf->GetPointer(0);
    double sum = 0.0;
    for (vtkIdType i = 0; i < 3 * btf->GetNumberOfTuples(); ++i)
    {
      sum += p[i];
    }
    run.Checksum = sum;
    if (run.Accuracy)
    {
      run.Values.assign(p, p + 3 * btf->GetNumberOfTuples());
    }
  }
  std::cout << std::fixed << std::setprecision(2) << run.Label << " " << run.Pattern << " "
            << run.Size << "^2 x ";
  if (run.Accuracy)
  {
    std::cout << Pairs->Class.size() << " pairs";
  }
  else
  {
    std::cout << run.Grid << "^4";
  }
  std::cout << ", " << (run.Mode == vtkBTFHeightFieldSource::Exact ? "exact" : "fast")
            << ", oversampling " << run.EffectiveOversampling << ", " << run.Rays << " rays, "
            << run.Threads << " threads: " << run.Seconds << " s (cpu " << run.CpuSeconds << " s), "
            << std::setprecision(3) << run.RaysPerSecond() / 1e6 << " M rays/s"
            << (run.Valid ? "" : "  INVALID SAMPLE") << std::endl;
}

// PSNR of run against reference (peak: the reference's maximum), over all
// pairs and per class.
Error Compare(const Run& run, const Run& reference, const char* name)
{
  Error error;
  const size_t m = Pairs->Class.size();
  if (run.Values.size() != reference.Values.size() || reference.Values.empty())
  {
    return error;
  }
  const size_t perImage = reference.Values.size() / m;
  const double peak = *std::max_element(reference.Values.begin(), reference.Values.end());
  double all = 0.0;
  std::array<double, 4> squares = { 0.0, 0.0, 0.0, 0.0 };
  std::array<double, 4> counts = { 0.0, 0.0, 0.0, 0.0 };
  for (size_t k = 0; k < m; ++k)
  {
    for (size_t i = k * perImage; i < (k + 1) * perImage; ++i)
    {
      const double d = static_cast<double>(run.Values[i]) - reference.Values[i];
      squares[Pairs->Class[k]] += d * d;
      all += d * d;
    }
    counts[Pairs->Class[k]] += perImage;
  }
  auto psnr = [&](double sum, double n) { return 10.0 * std::log10(peak * peak / (sum / n)); };
  error.All = psnr(all, static_cast<double>(reference.Values.size()));
  for (int c = 0; c < 4; ++c)
  {
    error.Class[c] = psnr(squares[c], counts[c]);
  }
  std::cout << std::setprecision(2) << "  " << run.Label << " " << run.Pattern << " against "
            << name << ": " << error.All << " dB (";
  for (int c = 0; c < 4; ++c)
  {
    std::cout << (c ? ", " : "") << ClassNames[c] << " " << error.Class[c];
  }
  std::cout << ")" << std::endl;
  return error;
}

std::string Quote(const std::string& s)
{
  return "\"" + s + "\"";
}

// A JSON number, or null when not finite.
std::string Number(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream o;
  o << std::setprecision(6) << value;
  return o.str();
}

std::string RunJson(const Run& r)
{
  std::ostringstream o;
  o << std::setprecision(6) << "{\"label\": " << Quote(r.Label)
    << ", \"pattern\": " << Quote(r.Pattern) << ", \"texels\": [" << r.Size << ", " << r.Size
    << "], ";
  if (r.Accuracy)
  {
    o << "\"pairs\": " << Pairs->Class.size();
  }
  else
  {
    o << "\"grid\": [" << r.Grid << ", " << r.Grid << ", " << r.Grid << ", " << r.Grid << "]";
  }
  o << ", \"mode\": " << Quote(r.Mode == vtkBTFHeightFieldSource::Exact ? "exact" : "fast")
    << ", \"shading_normals\": "
    << Quote(r.Mode == vtkBTFHeightFieldSource::Fast
           ? "interpolated"
           : (r.Normals == vtkBTFHeightFieldSource::Facet ? "facet" : "interpolated"))
    << ", \"oversampling\": " << r.EffectiveOversampling
    << ", \"oversampling_parameter\": " << r.Oversampling
    << ", \"jitter\": " << (r.Jitter ? "true" : "false") << ", \"rays_per_texel\": " << r.Rays
    << ", \"threads\": " << r.Threads << ", \"seconds\": " << r.Seconds
    << ", \"cpu_seconds\": " << r.CpuSeconds << ", \"evaluations\": " << r.Evaluations
    << ", \"rays_per_second\": " << r.RaysPerSecond()
    << ", \"valid\": " << (r.Valid ? "true" : "false");
  for (const auto& named : { std::make_pair(&r.Converged, "converged_reference"),
         std::make_pair(&r.SameGrid, "same_grid_reference") })
  {
    if (std::isfinite(named.first->All))
    {
      o << ", \"psnr_db_against_" << named.second << "\": {\"all\": " << Number(named.first->All);
      for (int c = 0; c < 4; ++c)
      {
        o << ", " << Quote(ClassNames[c]) << ": " << Number(named.first->Class[c]);
      }
      o << "}";
    }
  }
  o << ", \"checksum\": " << std::setprecision(12) << r.Checksum << "}";
  return o.str();
}

// A figure: its value and unit, the baseline it is compared with, and the
// ratio value / baseline.
std::string Figure(const std::string& name, double value, const std::string& unit,
  const std::string& baselineName, double baseline, const std::string& note)
{
  std::ostringstream o;
  o << std::setprecision(6) << "{\"name\": " << Quote(name) << ", \"value\": " << value
    << ", \"unit\": " << Quote(unit) << ", \"baseline\": {\"name\": " << Quote(baselineName)
    << ", \"value\": " << baseline << ", \"unit\": " << Quote(unit) << "}, \"ratio\": ";
  if (baseline > 0.0 && std::isfinite(value / baseline))
  {
    o << value / baseline;
  }
  else
  {
    o << "null";
  }
  o << ", \"note\": " << Quote(note) << "}";
  return o.str();
}
}

int main(int argc, char* argv[])
{
  std::string folder = argc > 1 ? argv[1] : VTKBTF_BENCHMARK_OUTPUT;
  std::vector<std::string> patterns;
  for (int a = 2; a < argc; ++a)
  {
    patterns.emplace_back(argv[a]);
  }
  if (patterns.empty())
  {
    patterns = { "tube", "hole", "bean", "weave" };
  }
  const std::string loadBefore = LoadAverage();
  DefaultThreads = vtkSMPTools::GetEstimatedNumberOfThreads();
  std::cout << "SMP backend " << vtkSMPTools::GetBackend() << ", " << DefaultThreads << " threads, "
            << std::thread::hardware_concurrency() << " hardware threads, load average "
            << loadBefore << std::endl;

  std::vector<Run> defaults;
  for (const std::string& pattern : patterns)
  {
    Run run;
    run.Label = "default";
    run.Pattern = pattern;
    Generate(run);
    defaults.push_back(run);
  }
  std::vector<Run> exactDefaults;
  for (const std::string& pattern : patterns)
  {
    Run run;
    run.Label = "default_exact";
    run.Pattern = pattern;
    run.Mode = vtkBTFHeightFieldSource::Exact;
    Generate(run);
    exactDefaults.push_back(run);
  }
  const Run& exactDefault = exactDefaults.front();
  Run exactGrid2 = exactDefault;
  exactGrid2.Label = "default_exact_oversampling_2";
  exactGrid2.Oversampling = 2;
  Generate(exactGrid2);
  Run oneRay;
  oneRay.Label = "one_ray";
  oneRay.Pattern = patterns.front();
  oneRay.Rays = 1;
  Generate(oneRay);
  // The thread scaling on a sample a quarter of the default size.
  Run single, parallel;
  single.Label = "reduced_one_thread";
  parallel.Label = "reduced_all_threads";
  single.Pattern = parallel.Pattern = patterns.front();
  single.Size = parallel.Size = 64;
  single.Threads = 1;
  // Other work on the machine slows either run: keep the best of three,
  // alternating.
  // VTK 9.1's TBB backend may ignore the first LocalScope: a "one thread"
  // run that used more than one core's CPU time does not count.
  bool haveSingle = false;
  for (int repeat = 0; repeat < 3; ++repeat)
  {
    Run s = single, p = parallel;
    Generate(s);
    Generate(p);
    const bool oneCore = s.CpuSeconds < 1.3 * s.Seconds;
    if (oneCore && (!haveSingle || s.Seconds < single.Seconds))
    {
      single = s;
      haveSingle = true;
    }
    if (repeat == 0 || p.Seconds < parallel.Seconds)
    {
      parallel = p;
    }
  }

  // The error of each mode against the exact references, per pattern: the
  // converged one (oversampling 16) and the one on the default height grid
  // (oversampling 2: the renderer's own error, as compared from outside).
  AccuracyPairs pairs;
  Pairs = &pairs;
  struct Setting
  {
    const char* Label;
    int Mode, Normals, Oversampling, Rays;
    bool Jitter;
    const char* Baseline;
  };
  const Setting settings[] = {
    { "fast", vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Interpolated, 0, 4, true,
      "" },
    { "exact", vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Facet, 0, 4, true, "fast" },
    { "exact_interpolated", vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Interpolated,
      0, 4, true, "fast" },
    { "exact_os2", vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Facet, 2, 4, true,
      "fast" },
    { "fast_64_rays", vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Interpolated, 2, 64,
      false, "" },
    { "fast_os4_16_rays", vtkBTFHeightFieldSource::Fast, vtkBTFHeightFieldSource::Interpolated, 4,
      16, true, "" },
    { "exact_os4_16_rays", vtkBTFHeightFieldSource::Exact, vtkBTFHeightFieldSource::Facet, 4, 16,
      true, "fast_os4_16_rays" },
  };
  std::vector<Run> accuracy;
  for (const std::string& pattern : patterns)
  {
    Run reference;
    reference.Label = "reference";
    reference.Pattern = pattern;
    reference.Accuracy = true;
    reference.Mode = vtkBTFHeightFieldSource::Exact;
    reference.Oversampling = 16;
    reference.Rays = 64;
    reference.Jitter = false;
    Generate(reference);
    Run sameGrid = reference;
    sameGrid.Label = "same_grid_reference";
    sameGrid.Oversampling = 2;
    Generate(sameGrid);
    sameGrid.Converged = Compare(sameGrid, reference, "the converged reference");
    Run check = reference;
    check.Label = "reference_check";
    check.Oversampling = 8;
    check.Jitter = true;
    Generate(check);
    check.Converged = Compare(check, reference, "the converged reference");
    check.Values.clear();
    accuracy.push_back(check);
    for (const Setting& setting : settings)
    {
      Run run;
      run.Label = setting.Label;
      run.Pattern = pattern;
      run.Accuracy = true;
      run.Mode = setting.Mode;
      run.Normals = setting.Normals;
      run.Oversampling = setting.Oversampling;
      run.Rays = setting.Rays;
      run.Jitter = setting.Jitter;
      Generate(run);
      run.Converged = Compare(run, reference, "the converged reference");
      if (run.EffectiveOversampling == sameGrid.EffectiveOversampling)
      {
        run.SameGrid = Compare(run, sameGrid, "the same-grid reference");
      }
      run.Values.clear();
      accuracy.push_back(run);
    }
    reference.Values.clear();
    sameGrid.Values.clear();
    accuracy.push_back(reference);
    accuracy.push_back(sameGrid);
  }
  const std::string loadAfter = LoadAverage();

  // No qualifying one-thread run leaves single invalid, and the JSON says so.
  bool valid = oneRay.Valid && single.Valid && parallel.Valid && haveSingle;
  std::vector<std::string> figures;
  for (const Run& r : defaults)
  {
    valid &= r.Valid;
    figures.push_back(Figure("seconds_default_" + r.Pattern, r.Seconds, "s", "target", 60.0,
      "wall time of the default sample (128^2 x 8^4, 4 rays) against the 60 s target"));
    figures.push_back(Figure("rays_per_second_default_" + r.Pattern, r.RaysPerSecond(),
      "evaluations/s", "reduced_all_threads_" + parallel.Pattern, parallel.RaysPerSecond(),
      "(texel, view, light, ray) evaluations per second of the default sample against the 64^2 "
      "sample on the same threads (the cost of 4 times the texels per visibility map)"));
  }
  const Run& first = defaults.front();
  figures.push_back(Figure("seconds_default_4_rays_" + first.Pattern, first.Seconds, "s",
    "seconds_default_1_ray_" + first.Pattern, oneRay.Seconds,
    "cost of 4 rays per texel against 1 (4 would be proportional; the per-light visibility "
    "maps are shared)"));
  figures.push_back(Figure("seconds_all_threads_" + parallel.Pattern, parallel.Seconds, "s",
    "seconds_one_thread_" + single.Pattern, single.Seconds,
    "64^2 x 8^4 x 4 rays, best of 3 each, on " + std::to_string(parallel.Threads) +
      " threads against 1 (the ratio is the inverse of the parallel speed-up)"));
  for (size_t k = 0; k < exactDefaults.size(); ++k)
  {
    const Run& exact = exactDefaults[k];
    const Run& fast = defaults[k];
    valid &= exact.Valid;
    figures.push_back(Figure("seconds_default_exact_" + exact.Pattern, exact.Seconds, "s",
      "seconds_default_" + fast.Pattern, fast.Seconds,
      "the default sample in the exact mode (oversampling " +
        std::to_string(exact.EffectiveOversampling) +
        ", a shadow ray per evaluation) against the fast mode (oversampling " +
        std::to_string(fast.EffectiveOversampling) + ", visibility maps shared by the views)"));
    figures.push_back(Figure("cpu_seconds_default_exact_" + exact.Pattern, exact.CpuSeconds, "s",
      "cpu_seconds_default_" + fast.Pattern, fast.CpuSeconds,
      "CPU time of the default sample, exact against fast (less sensitive to other work on the "
      "machine than the wall time)"));
    figures.push_back(Figure("rays_per_second_default_exact_" + exact.Pattern,
      exact.RaysPerSecond(), "evaluations/s", "rays_per_second_default_" + fast.Pattern,
      fast.RaysPerSecond(), "evaluations per second of the default sample, exact against fast"));
  }
  valid &= exactGrid2.Valid;
  figures.push_back(
    Figure("cpu_seconds_default_exact_own_oversampling_" + first.Pattern, exactDefault.CpuSeconds,
      "s", "cpu_seconds_default_exact_oversampling_2_" + first.Pattern, exactGrid2.CpuSeconds,
      "CPU time of the default sample in the exact mode at its own oversampling (" +
        std::to_string(exactDefault.EffectiveOversampling) + ") against oversampling 2"));
  auto find = [&](const std::string& label, const std::string& pattern) -> const Run&
  {
    return *std::find_if(accuracy.begin(), accuracy.end(),
      [&](const Run& r) { return r.Label == label && r.Pattern == pattern; });
  };
  for (const std::string& pattern : patterns)
  {
    const Run& check = find("reference_check", pattern);
    valid &= check.Valid && find("reference", pattern).Valid;
    figures.push_back(
      Figure("psnr_reference_check_" + pattern, check.Converged.All, "dB", "target", 30.0,
        "an exact sample at oversampling 8 with 64 jittered rays against the converged reference "
        "(oversampling 16, 64 fixed rays): the reference's own error is below this"));
    const Run& sameGrid = find("same_grid_reference", pattern);
    valid &= sameGrid.Valid;
    figures.push_back(
      Figure("psnr_same_grid_reference_" + pattern, sameGrid.Converged.All, "dB", "target", 30.0,
        "the exact reference on the default height grid (oversampling 2, 64 fixed rays) against "
        "the converged one: what 2 height nodes per texel can reach"));
    for (const Setting& setting : settings)
    {
      const Run& run = find(setting.Label, pattern);
      valid &= run.Valid;
      const std::string what = std::string(setting.Label) + "_" + pattern;
      const std::string about =
        std::string(run.Mode == vtkBTFHeightFieldSource::Exact ? "exact mode" : "fast mode") +
        ", oversampling " + std::to_string(run.EffectiveOversampling) + ", " +
        std::to_string(run.Rays) + (run.Jitter ? " jittered" : " fixed") + " rays per texel";
      for (const auto& against : { std::make_tuple(&Run::Converged, "", "the converged reference"),
             std::make_tuple(&Run::SameGrid, "same_grid_", "the same-grid reference") })
      {
        const Error& error = run.*std::get<0>(against);
        if (!std::isfinite(error.All))
        {
          continue;
        }
        const std::string name = std::string("psnr_") + std::get<1>(against) + what;
        const std::string over = about + ": PSNR against " + std::get<2>(against) + " over the " +
          std::to_string(pairs.Class.size()) + " pairs";
        if (*setting.Baseline)
        {
          const Run& baseline = find(setting.Baseline, pattern);
          figures.push_back(Figure(name, error.All, "dB",
            std::string("psnr_") + std::get<1>(against) + setting.Baseline + "_" + pattern,
            (baseline.*std::get<0>(against)).All, over + ", against the fast mode"));
        }
        else
        {
          figures.push_back(Figure(name, error.All, "dB", "target", 30.0, over));
        }
        figures.push_back(Figure(std::string("psnr_worst_class_") + std::get<1>(against) + what,
          error.Worst(), "dB", "target", 30.0,
          over +
            ": the lowest of the four classes of (view, light) elevation (15 or 76 deg), "
            "against the 30 dB goal"));
      }
      if (*setting.Baseline)
      {
        const Run& baseline = find(setting.Baseline, pattern);
        figures.push_back(Figure("seconds_accuracy_" + what, run.Seconds, "s",
          "seconds_accuracy_" + std::string(setting.Baseline) + "_" + pattern, baseline.Seconds,
          about + ": wall time of the accuracy sample against the fast mode"));
        figures.push_back(Figure("cpu_seconds_accuracy_" + what, run.CpuSeconds, "s",
          "cpu_seconds_accuracy_" + std::string(setting.Baseline) + "_" + pattern,
          baseline.CpuSeconds, about + ": CPU time of the accuracy sample against the fast mode"));
      }
    }
  }
  figures.push_back(Figure("cpu_utilization_default_" + first.Pattern,
    first.CpuSeconds / first.Seconds, "cores", "threads", static_cast<double>(first.Threads),
    "CPU seconds per wall second during the default run"));

  mkdir(folder.c_str(), 0755);
  const std::string path = folder + "/heightfield_source.json";
  std::ofstream out(path);
  out << "{\n  \"benchmark\": \"heightfield_source\",\n  \"command\": "
      << Quote("vtkBTFBenchmarkHeightFieldSource " + folder)
      << ",\n  \"machine\": {\"backend\": " << Quote(vtkSMPTools::GetBackend())
      << ", \"threads\": " << first.Threads
      << ", \"hardware_threads\": " << std::thread::hardware_concurrency()
      << ", \"load_average_before\": " << Quote(loadBefore)
      << ", \"load_average_after\": " << Quote(loadAfter) << "},\n  \"figures\": [\n";
  for (size_t k = 0; k < figures.size(); ++k)
  {
    out << "    " << figures[k] << (k + 1 < figures.size() ? ",\n" : "\n");
  }
  out << "  ],\n  \"runs\": [\n";
  std::vector<const Run*> runs;
  for (const Run& r : defaults)
  {
    runs.push_back(&r);
  }
  for (const Run& r : exactDefaults)
  {
    runs.push_back(&r);
  }
  runs.push_back(&exactGrid2);
  runs.push_back(&oneRay);
  runs.push_back(&single);
  runs.push_back(&parallel);
  for (const Run& r : accuracy)
  {
    runs.push_back(&r);
  }
  for (size_t k = 0; k < runs.size(); ++k)
  {
    out << "    " << RunJson(*runs[k]) << (k + 1 < runs.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
  out.close();
  if (!out)
  {
    std::cerr << "could not write " << path << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << path << std::endl;
  return valid ? EXIT_SUCCESS : EXIT_FAILURE;
}

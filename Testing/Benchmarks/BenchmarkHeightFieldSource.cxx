// Benchmark of vtkBTFHeightFieldSource: the default sample (128 x 128
// texels, 8 x 8 x 8 x 8 = 4,096 images, 4 rays per texel) for each built-in
// pattern, against baselines measured in the same process: the same sample
// at 1 ray per texel, and a reduced sample on one thread versus all threads
// (best of three each). The machine's load average is recorded: other work
// on it lengthens the wall times, not the CPU times.
//
// Usage: vtkBTFBenchmarkHeightFieldSource [output folder] [pattern ...]
// Writes <output folder>/heightfield_source.json (default: build/benchmarks).
#include "vtkBTFHeightFieldSource.h"
#include "vtkBTFSample.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

namespace
{
struct Run
{
  std::string Label, Pattern;
  int Size = 128, Grid = 8, Rays = 4, Threads = 0;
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

void Generate(Run& run)
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternByName(run.Pattern.c_str());
  source->SetTextureSize(run.Size, run.Size);
  source->SetAngularResolution(run.Grid, run.Grid, run.Grid, run.Grid);
  source->SetRaysPerTexel(run.Rays);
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
  if (vtkFloatArray* btf = vtkBTFSample::GetBTFArray(sample))
  {
    const float* p = btf->GetPointer(0);
    double sum = 0.0;
    for (vtkIdType i = 0; i < 3 * btf->GetNumberOfTuples(); ++i)
    {
      sum += p[i];
    }
    run.Checksum = sum;
  }
  std::cout << std::fixed << std::setprecision(2) << run.Label << " " << run.Pattern << " "
            << run.Size << "^2 x " << run.Grid << "^4, " << run.Rays << " rays, " << run.Threads
            << " threads: " << run.Seconds << " s (cpu " << run.CpuSeconds << " s), "
            << std::setprecision(3) << run.RaysPerSecond() / 1e6 << " M rays/s"
            << (run.Valid ? "" : "  INVALID SAMPLE") << std::endl;
}

std::string Quote(const std::string& s)
{
  return "\"" + s + "\"";
}

std::string RunJson(const Run& r)
{
  std::ostringstream o;
  o << std::setprecision(6) << "{\"label\": " << Quote(r.Label)
    << ", \"pattern\": " << Quote(r.Pattern) << ", \"texels\": [" << r.Size << ", " << r.Size
    << "], \"grid\": [" << r.Grid << ", " << r.Grid << ", " << r.Grid << ", " << r.Grid
    << "], \"rays_per_texel\": " << r.Rays << ", \"threads\": " << r.Threads
    << ", \"seconds\": " << r.Seconds << ", \"cpu_seconds\": " << r.CpuSeconds
    << ", \"evaluations\": " << r.Evaluations << ", \"rays_per_second\": " << r.RaysPerSecond()
    << ", \"valid\": " << (r.Valid ? "true" : "false")
    << ", \"checksum\": " << std::setprecision(12) << r.Checksum << "}";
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
  runs.push_back(&oneRay);
  runs.push_back(&single);
  runs.push_back(&parallel);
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

#include "vtkBTFFuzzing.h"

#include "vtkLogger.h"
#include "vtkObject.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <time.h>

#include <unistd.h>

namespace vtkbtffuzz
{
namespace
{
std::string TheFolder;
double Slowest = 0.0;
double SlowestCPU = 0.0;

// CPU time of this thread (the readers run on it): on a shared machine an
// input's wall time also counts the time other processes had the CPU.
double ThreadSeconds()
{
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void Write(const std::string& file, const char* data, size_t size)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
}
}

//------------------------------------------------------------------------------
void Initialize()
{
  if (!TheFolder.empty())
  {
    return;
  }
  vtkObject::GlobalWarningDisplayOff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("vtkbtf-fuzz-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  TheFolder = folder.string();
  // The folder goes when the process ends normally (libFuzzer's time limit).
  std::atexit([] { std::filesystem::remove_all(TheFolder); });
}

//------------------------------------------------------------------------------
const std::string& Folder()
{
  return TheFolder;
}

//------------------------------------------------------------------------------
std::string Save(const uint8_t* data, size_t size, const std::string& name)
{
  const std::string file = TheFolder + "/" + name;
  Write(file, reinterpret_cast<const char*>(data), size);
  return file;
}

//------------------------------------------------------------------------------
void Timed(const uint8_t* data, size_t size, const std::function<void()>& read)
{
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = ThreadSeconds();
  read();
  const double cpu = ThreadSeconds() - cpuStart;
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const char* record = std::getenv("VTKBTF_FUZZ_SLOWEST");
  auto keep = [&](double value, const std::string& file)
  {
    const std::string text = std::to_string(value) + "\n";
    Write(file, text.data(), text.size());
    Write(file + ".input", reinterpret_cast<const char*>(data), size);
  };
  if (seconds > Slowest)
  {
    Slowest = seconds;
    if (record)
    {
      keep(seconds, record);
    }
  }
  if (cpu > SlowestCPU)
  {
    SlowestCPU = cpu;
    if (record)
    {
      keep(cpu, std::string(record) + ".cpu");
    }
  }
}
}

// Progress runs from 0 to 1 without going back, from the main thread; an
// abort from a progress observer stops the run with an empty output.
#include "BTFSourcesTestUtilities.h"
#include "vtkBTFHeightFieldSource.h"

#include <iostream>
#include <thread>
#include <vector>

namespace
{
class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    this->Values.push_back(*static_cast<double*>(data));
    this->MainThread &= std::this_thread::get_id() == this->Main;
    if (this->AbortAt >= 0.0 && this->Values.back() >= this->AbortAt)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  std::vector<double> Values;
  std::thread::id Main = std::this_thread::get_id();
  bool MainThread = true;
  double AbortAt = -1.0;
};
}

int TestBTFHeightFieldSourceProgress(int, char*[])
{
  bool ok = true;
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToHole();
  source->SetTextureSize(16, 16);
  source->SetAngularResolution(2, 2, 2, 2);
  source->SetRaysPerTexel(1);
  vtkNew<ProgressRecorder> progress;
  source->AddObserver(vtkCommand::ProgressEvent, progress);
  if (!btftest::Run(source))
  {
    std::cerr << "the run failed\n";
    return EXIT_FAILURE;
  }
  const auto& v = progress->Values;
  bool monotonic = true;
  for (size_t k = 1; k < v.size(); ++k)
  {
    monotonic &= v[k] >= v[k - 1];
  }
  std::cout << v.size() << " progress reports\n";
  // One report per light map and per view at least.
  if (v.size() < 8 || v.front() != 0.0 || v.back() != 1.0 || !monotonic || !progress->MainThread)
  {
    std::cerr << v.size() << " progress reports, not from 0 to 1 on the main thread\n";
    ok = false;
  }

  vtkNew<ProgressRecorder> aborter;
  aborter->AbortAt = 0.3;
  source->AddObserver(vtkCommand::ProgressEvent, aborter);
  btftest::Run(source);
  std::cout << "aborted after " << aborter->Values.size() << " reports at "
            << aborter->Values.back() << "\n";
  if (source->GetOutput()->GetNumberOfPoints() != 0 || aborter->Values.back() >= 1.0)
  {
    std::cerr << "the abort did not stop the run\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

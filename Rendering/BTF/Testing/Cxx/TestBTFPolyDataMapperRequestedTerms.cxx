// The mapper's MaximumNumberOfTerms asks its model producer for that many
// terms (vtkBTFModelAlgorithm::REQUESTED_TERMS): on a height-field source ->
// factorization -> quantization pipeline, each change of N = 5 -> 12 -> 5
// costs exactly one factorization and one quantization and no execution of
// the source, the source's output information never holds the request, the
// mapper uploads N terms, and after the renders a plain Update() of the
// factorization gives its own NumberOfTerms.
#include "BTFMapperTestUtilities.h"

#include "vtkBTFModelAlgorithm.h"
#include "vtkBTFQuantize.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"

namespace
{
class ExecutionCounter : public vtkCommand
{
public:
  static ExecutionCounter* New() { return new ExecutionCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Take()
  {
    const int count = this->Count;
    this->Count = 0;
    return count;
  }
  int Count = 0;
};
}

int TestBTFPolyDataMapperRequestedTerms(int, char*[])
{
  vtkNew<vtkBTFHeightFieldSource> source;
  source->SetPatternToHole();
  source->SetTextureSize(32, 32);
  source->SetAngularResolution(4, 4, 4, 4);
  source->SetRaysPerTexel(1);
  vtkNew<vtkBTFFactorize> factorize;
  factorize->SetInputConnection(source->GetOutputPort());
  factorize->SetNumberOfTerms(12);
  vtkNew<vtkBTFQuantize> quantize;
  quantize->SetInputConnection(factorize->GetOutputPort());
  vtkNew<ExecutionCounter> sources, factorizations, quantizations;
  source->AddObserver(vtkCommand::EndEvent, sources);
  factorize->AddObserver(vtkCommand::EndEvent, factorizations);
  quantize->AddObserver(vtkCommand::EndEvent, quantizations);

  auto surface = btfmapper::QuadricPatch(16, 1.0);
  btfmapper::Scene scene(surface, btfmapper::SmoothModel(), 64);
  scene.Mapper->SetModelConnection(quantize->GetOutputPort());
  scene.AddLight(-0.6, 0.8, 0.9);
  const double position[3] = { 0.8, -3.9, 4.7 }, focal[3] = { 0.0, 0.0, 0.25 },
               up[3] = { 0.0, 0.0, 1.0 };
  scene.SetCamera(position, focal, up);

  bool ok = true;
  bool first = true;
  for (int terms : { 5, 12, 5 })
  {
    scene.Mapper->SetMaximumNumberOfTerms(terms);
    scene.Window->Render();
    const int s = sources->Take(), f = factorizations->Take(), q = quantizations->Take();
    std::cout << "MaximumNumberOfTerms " << terms << ": " << s << " source, " << f
              << " factorization, " << q << " quantization executions; terms computed "
              << factorize->GetComputedTerms() << ", uploaded "
              << scene.Mapper->GetNumberOfUploadedTerms() << "\n";
    if (s != (first ? 1 : 0) || f != 1 || q != 1 || factorize->GetComputedTerms() != terms ||
      scene.Mapper->GetNumberOfUploadedTerms() != terms ||
      source->GetOutputInformation(0)->Has(vtkBTFModelAlgorithm::REQUESTED_TERMS()))
    {
      std::cerr << "asking for " << terms << " terms did not cost one factorization and "
                << "quantization and nothing upstream\n";
      ok = false;
    }
    first = false;
  }
  scene.Window->Render();
  if (sources->Take() + factorizations->Take() + quantizations->Take() != 0)
  {
    std::cerr << "a render with the same request executed the pipeline again\n";
    ok = false;
  }

  factorize->Update();
  const int s = sources->Take(), f = factorizations->Take();
  std::cout << "plain Update(): " << s << " source, " << f << " factorization executions, "
            << factorize->GetOutput()->GetNumberOfTerms() << " terms\n";
  if (s != 0 || f != 1 || factorize->GetOutput()->GetNumberOfTerms() != 12)
  {
    std::cerr << "a plain Update() after the renders did not give the factorization's own "
              << "12 terms\n";
    ok = false;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The image tests' last step: render a scene offscreen and compare it with
// the test's baseline (Testing/Data/Baseline/<TestName>.png).
#ifndef BTFImageTestUtilities_h
#define BTFImageTestUtilities_h

#include "vtkBTFOffscreenWindow.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <cstdlib>

namespace btfimage
{
// Renders `renderer` in a size x size window of the project's offscreen
// window factory and compares it with VTK's regression test (argc and argv
// carry the baseline's path). EXIT_FAILURE when no window can be made or the
// image differs.
inline int CompareWithBaseline(vtkRenderer* renderer, int argc, char* argv[], int size = 300)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow());
  if (!window)
  {
    return EXIT_FAILURE;
  }
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

#endif

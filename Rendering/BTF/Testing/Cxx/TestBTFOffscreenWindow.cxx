// vtkBTFOffscreenWindow: the kind of window it makes is the one its rule
// gives for this machine (EGL where vtkBTFEGLRenderWindow works, else VTK's
// X window where DISPLAY is set, else nullptr with an error naming both),
// and the window it makes renders offscreen: the pixels read back are the
// background and a red square where they were drawn. CMake runs it twice:
// with DISPLAY unset (EGL), and with EGL's vendors hidden from libglvnd
// (VTK's X window where DISPLAY is set, as under xvfb-run, else the error).
#include "vtkActor.h"
#include "vtkBTFOffscreenWindow.h"
#ifdef VTKBTF_HAVE_EGL
#include "vtkBTFEGLRenderWindow.h"
#endif
#include "vtkCamera.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
// The window's pixel (x, y) against an 8-bit colour, within one level.
bool PixelIs(vtkRenderWindow* window, int x, int y, const int rgb[3])
{
  vtkNew<vtkUnsignedCharArray> pixel;
  window->GetPixelData(x, y, x, y, 0, pixel);
  for (int c = 0; c < 3; ++c)
  {
    if (std::abs(pixel->GetValue(c) - rgb[c]) > 1)
    {
      std::cerr << "pixel (" << x << ", " << y << ") is (" << int(pixel->GetValue(0)) << ", "
                << int(pixel->GetValue(1)) << ", " << int(pixel->GetValue(2)) << "), expected ("
                << rgb[0] << ", " << rgb[1] << ", " << rgb[2] << ")\n";
      return false;
    }
  }
  return true;
}
}

int TestBTFOffscreenWindow(int, char*[])
{
  bool egl = false;
#ifdef VTKBTF_HAVE_EGL
  egl = vtkBTFEGLRenderWindow::IsAvailable();
#endif
  const char* display = std::getenv("DISPLAY");
  const bool x = display && *display;
  std::cout << "EGL " << (egl ? "available" : "unavailable") << ", DISPLAY "
            << (x ? display : "unset") << "\n";

  // The factory's messages, kept for the checks (an expected error is not
  // logged to stderr as well).
  vtkNew<vtkStringOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);
  if (!egl && !x)
  {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow());
  vtkOutputWindow::SetInstance(nullptr);
  const std::string message = messages->GetOutput();
  if (!egl && !x)
  {
    if (window)
    {
      std::cerr << "a " << window->GetClassName() << " without EGL and without X\n";
      return EXIT_FAILURE;
    }
    // An error that names both missing ways.
    if (message.find("ERROR") == std::string::npos ||
      message.find("DISPLAY is not set") == std::string::npos ||
      message.find("EGL") == std::string::npos)
    {
      std::cerr << "no error naming EGL and DISPLAY, got: " << message << "\n";
      return EXIT_FAILURE;
    }
    return EXIT_SUCCESS;
  }
  if (!window || !message.empty())
  {
    std::cerr << "no window, or messages: " << message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "window: " << window->GetClassName() << "\n";
  const char* expected = egl ? "vtkBTFEGLRenderWindow" : "vtkXOpenGLRenderWindow";
  if (!window->IsA(expected) || !window->GetOffScreenRendering())
  {
    std::cerr << "expected an offscreen " << expected << ", got a " << window->GetClassName()
              << " with OffScreenRendering " << window->GetOffScreenRendering() << "\n";
    return EXIT_FAILURE;
  }

  // The square [-1, 0] x [-1, 1] in red, unlit, seen straight on with a
  // parallel camera of height 2: the left half of the window.
  vtkNew<vtkPlaneSource> square;
  square->SetOrigin(-1, -1, 0);
  square->SetPoint1(0, -1, 0);
  square->SetPoint2(-1, 1, 0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(square->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(1, 0, 0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.0, 0.5, 1.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.0);
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
  window->SetSize(64, 64);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  const int red[3] = { 255, 0, 0 }, background[3] = { 0, 128, 255 };
  const bool ok = PixelIs(window, 8, 32, red) && PixelIs(window, 56, 32, background);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

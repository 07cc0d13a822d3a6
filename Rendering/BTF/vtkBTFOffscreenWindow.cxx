#include "vtkBTFOffscreenWindow.h"

#include "vtkAutoInit.h"
#ifdef VTKBTF_HAVE_EGL
#include "vtkBTFEGLRenderWindow.h"
#endif
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"

#include <cstdlib>
#include <sstream>
#include <string>

#ifdef VTKBTF_HAVE_X11
#include <X11/Xlib.h>
#endif

// vtkRenderWindow::New() needs the OpenGL2 factories, whoever the caller is.
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkBTFOffscreenWindow);

namespace
{
#ifdef VTKBTF_HAVE_X11
// One X connection for every X window the factory makes, opened on first
// success and kept: an X server resets when its last client disconnects
// (Xvfb under xvfb-run does), so a connection opened to test the display and
// closed again made the window's own connection fail at random ("bad X
// server connection") while the server was resetting. A failed open is
// tried again at the next call. Like VTK's X windows themselves, the
// windows are for one thread (XInitThreads is not called).
Display* SharedXDisplay()
{
  static Display* display = nullptr;
  if (!display)
  {
    display = XOpenDisplay(nullptr);
  }
  return display;
}
#endif

// Empty where the X display opens (then window, when given, uses the shared
// connection), else why VTK's X window cannot work.
std::string XDisplayProblem(vtkRenderWindow* window)
{
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
  {
    return "VTK's X window has no X display (DISPLAY is not set)";
  }
#ifdef VTKBTF_HAVE_X11
  if (Display* display = SharedXDisplay())
  {
    window->SetDisplayId(display);
    return std::string();
  }
  return std::string("VTK's X window has no X display (\"") + name + "\" does not open)";
#else
  (void)window;
  return std::string();
#endif
}
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkBTFOffscreenWindow::NewRenderWindow()
{
  std::string egl = "built without libEGL";
#ifdef VTKBTF_HAVE_EGL
  if (vtkBTFEGLRenderWindow::IsAvailable())
  {
    vtkRenderWindow* window = vtkBTFEGLRenderWindow::New();
    window->OffScreenRenderingOn();
    return window;
  }
  egl = "no surfaceless EGL context (Mesa's EGL_MESA_platform_surfaceless)";
#endif
  vtkRenderWindow* window = vtkRenderWindow::New();
  std::string x = window ? std::string() : "VTK's object factory makes no render window";
  if (window && window->IsA("vtkXOpenGLRenderWindow"))
  {
    x = XDisplayProblem(window);
  }
  if (x.empty())
  {
    window->OffScreenRenderingOn();
    return window;
  }
  if (window)
  {
    window->Delete();
  }
  if (vtkObject::GetGlobalWarningDisplay())
  {
    std::ostringstream message;
    message << "vtkBTFOffscreenWindow: no offscreen render window: " << egl << "; " << x;
    vtkOutputWindowDisplayErrorText(__FILE__, __LINE__, message.str().c_str(), nullptr);
  }
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkBTFOffscreenWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

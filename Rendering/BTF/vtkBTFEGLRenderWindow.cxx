#include "vtkBTFEGLRenderWindow.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <sstream>
#include <string>

vtkStandardNewMacro(vtkBTFEGLRenderWindow);

namespace
{
// The surfaceless display, initialized once per process (eglTerminate would
// end it for every window).
EGLDisplay SurfacelessDisplay()
{
  static EGLDisplay display = []()
  {
    EGLDisplay d = EGL_NO_DISPLAY;
    const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!extensions ||
      std::string(extensions).find("EGL_MESA_platform_surfaceless") == std::string::npos)
    {
      return d;
    }
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
    {
      return d;
    }
    d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor))
    {
      return EGL_NO_DISPLAY;
    }
    return d;
  }();
  return display;
}

EGLContext NewContext(EGLDisplay display)
{
  if (display == EGL_NO_DISPLAY || !eglBindAPI(EGL_OPENGL_API))
  {
    return EGL_NO_CONTEXT;
  }
  const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count < 1)
  {
    config = nullptr; // EGL_KHR_no_config_context
  }
  // The newest core profile VTK accepts (3.2 or later).
  for (const EGLint minor : { 5, 3, 2 })
  {
    const EGLint major = minor == 2 ? 3 : 4;
    const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, major,
      EGL_CONTEXT_MINOR_VERSION, minor, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context != EGL_NO_CONTEXT)
    {
      return context;
    }
  }
  return EGL_NO_CONTEXT;
}
}

//------------------------------------------------------------------------------
vtkBTFEGLRenderWindow::vtkBTFEGLRenderWindow()
{
  // No default framebuffer to blit to: the frame stays in VTK's own.
  this->FrameBlitMode = NoBlit;
  this->ReadyForRendering = true;
}

//------------------------------------------------------------------------------
vtkBTFEGLRenderWindow::~vtkBTFEGLRenderWindow()
{
  this->Finalize();
}

//------------------------------------------------------------------------------
bool vtkBTFEGLRenderWindow::IsAvailable()
{
  EGLDisplay display = SurfacelessDisplay();
  EGLContext context = NewContext(display);
  if (context == EGL_NO_CONTEXT)
  {
    return false;
  }
  eglDestroyContext(display, context);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBTFEGLRenderWindow::CreateContext()
{
  if (this->Context)
  {
    return true;
  }
  EGLDisplay display = SurfacelessDisplay();
  EGLContext context = NewContext(display);
  if (context == EGL_NO_CONTEXT)
  {
    vtkErrorMacro(<< "no surfaceless EGL OpenGL context (Mesa's EGL with "
                     "EGL_MESA_platform_surfaceless is needed)");
    return false;
  }
  this->Display = display;
  this->Context = context;
  return true;
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::DestroyContext()
{
  if (this->Context)
  {
    EGLDisplay display = static_cast<EGLDisplay>(this->Display);
    if (eglGetCurrentContext() == static_cast<EGLContext>(this->Context))
    {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display, static_cast<EGLContext>(this->Context));
  }
  this->Context = nullptr;
  this->Display = nullptr;
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::MakeCurrent()
{
  if (this->CreateContext() && eglGetCurrentContext() != static_cast<EGLContext>(this->Context))
  {
    eglMakeCurrent(static_cast<EGLDisplay>(this->Display), EGL_NO_SURFACE, EGL_NO_SURFACE,
      static_cast<EGLContext>(this->Context));
  }
}

//------------------------------------------------------------------------------
bool vtkBTFEGLRenderWindow::IsCurrent()
{
  return this->Context && eglGetCurrentContext() == static_cast<EGLContext>(this->Context);
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::ReleaseCurrent()
{
  if (this->IsCurrent())
  {
    eglMakeCurrent(
      static_cast<EGLDisplay>(this->Display), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::Initialize()
{
  if (!this->Initialized)
  {
    this->OpenGLInit();
  }
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::Finalize()
{
  if (this->Context)
  {
    this->MakeCurrent();
    this->ReleaseGraphicsResources(this);
    this->DestroyContext();
  }
  this->Initialized = false;
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::OpenGLInit()
{
  // The superclass renders before it makes the context current.
  this->MakeCurrent();
  if (this->IsCurrent())
  {
    this->Superclass::OpenGLInit();
  }
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::OpenGLInitContext()
{
  // vtkOpenGLRenderWindow::OpenGLInitContext, except that GLX's absence
  // (GLEW_ERROR_NO_GLX_DISPLAY from Debian's GLX-only GLEW, after it has
  // loaded the OpenGL entry points) is not an error.
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  const GLenum result = glewInit();
  this->GlewInitValid = result == GLEW_OK || result == GLEW_ERROR_NO_GLX_DISPLAY;
  if (!this->GlewInitValid)
  {
    vtkErrorMacro(<< "GLEW could not be initialized: "
                  << reinterpret_cast<const char*>(glewGetErrorString(result)));
    return;
  }
  if (!GLEW_VERSION_3_2 && !GLEW_VERSION_3_1)
  {
    vtkErrorMacro(<< "Unable to find a valid OpenGL 3.2 or later implementation.");
    this->GlewInitValid = false;
    return;
  }
  this->Initialized = true;
  GLfloat range[2] = { 1.0f, 1.0f };
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? range[1] : 1.0f;
}

//------------------------------------------------------------------------------
int vtkBTFEGLRenderWindow::SupportsOpenGL()
{
  return this->CreateContext() ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBTFEGLRenderWindow::IsDirect()
{
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkBTFEGLRenderWindow::ReportCapabilities()
{
  this->MakeCurrent();
  if (!this->IsCurrent())
  {
    return "no context";
  }
  std::ostringstream report;
  EGLDisplay display = static_cast<EGLDisplay>(this->Display);
  report << "EGL vendor string:  " << eglQueryString(display, EGL_VENDOR) << "\n"
         << "EGL version string:  " << eglQueryString(display, EGL_VERSION) << "\n"
         << "OpenGL vendor string:  " << reinterpret_cast<const char*>(glGetString(GL_VENDOR))
         << "\n"
         << "OpenGL renderer string:  " << reinterpret_cast<const char*>(glGetString(GL_RENDERER))
         << "\n"
         << "OpenGL version string:  " << reinterpret_cast<const char*>(glGetString(GL_VERSION))
         << "\n";
  delete[] this->Capabilities;
  const std::string text = report.str();
  this->Capabilities = new char[text.size() + 1];
  std::copy(text.c_str(), text.c_str() + text.size() + 1, this->Capabilities);
  return this->Capabilities;
}

//------------------------------------------------------------------------------
void vtkBTFEGLRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << this->Context << "\n";
}

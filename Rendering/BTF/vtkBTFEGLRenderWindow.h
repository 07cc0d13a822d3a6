/**
 * @class   vtkBTFEGLRenderWindow
 * @brief   A render window without any X server: a surfaceless EGL context
 *          (Mesa's EGL_MESA_platform_surfaceless) under VTK's framebuffers.
 *
 * Debian's VTK 9.1 is built for GLX only: it has neither
 * vtkEGLRenderWindow nor vtkOSOpenGLRenderWindow. This window creates its
 * own OpenGL core context through EGL on the surfaceless platform (no
 * display, no surface: VTK renders into its own framebuffer objects anyway)
 * and makes it current for VTK. Two things stand in the way and are dealt
 * with here:
 * - Debian's GLEW is built for GLX: glewInit() loads every OpenGL entry
 *   point (through libglvnd, which dispatches to the current EGL context)
 *   but then returns GLEW_ERROR_NO_GLX_DISPLAY from its GLX part, which
 *   vtkOpenGLRenderWindow::OpenGLInitContext treats as fatal. That one error
 *   is tolerated.
 * - There is no default framebuffer: the frame is not blitted to it (frame
 *   blit mode NoBlit); pixels are read from VTK's own framebuffers, so
 *   GetPixelData, GetZbufferData, vtkWindowToImageFilter and the regression
 *   test harness work as with any window.
 * (An OSMesa context fails earlier, in glewInit itself: "Missing GL
 * version", Debian's GLEW resolving the version through GLX.)
 *
 * There are no events and no interactor: it is for offscreen rendering,
 * tests and benchmarks. IsAvailable() tells whether a context can be made
 * on this machine (Mesa's EGL with the surfaceless platform).
 */

#ifndef vtkBTFEGLRenderWindow_h
#define vtkBTFEGLRenderWindow_h

#include "vtkBTFRenderingModule.h" // For export macro
#include "vtkGenericOpenGLRenderWindow.h"

class VTKBTFRENDERING_EXPORT vtkBTFEGLRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkBTFEGLRenderWindow* New();
  vtkTypeMacro(vtkBTFEGLRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Whether a surfaceless EGL OpenGL context can be created here.
   */
  static bool IsAvailable();

  /**
   * Creates the context on first use.
   */
  void MakeCurrent() override;
  bool IsCurrent() override;
  void ReleaseCurrent() override;
  void Initialize() override;
  void Finalize() override;
  void OpenGLInit() override;
  void OpenGLInitContext() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override;
  const char* ReportCapabilities() override;

protected:
  vtkBTFEGLRenderWindow();
  ~vtkBTFEGLRenderWindow() override;

  bool CreateContext();
  void DestroyContext();

  void* Display = nullptr; // EGLDisplay
  void* Context = nullptr; // EGLContext

private:
  vtkBTFEGLRenderWindow(const vtkBTFEGLRenderWindow&) = delete;
  void operator=(const vtkBTFEGLRenderWindow&) = delete;
};

#endif

/**
 * @class   vtkBTFOffscreenWindow
 * @brief   The project's one way to make an offscreen render window.
 *
 * NewRenderWindow() returns a new render window that renders offscreen:
 * - a vtkBTFEGLRenderWindow, with no X server at all, where the module was
 *   built with libEGL and vtkBTFEGLRenderWindow::IsAvailable() (Mesa's
 *   surfaceless EGL platform);
 * - else VTK's own window (vtkRenderWindow::New()) with OffScreenRendering
 *   on. Debian's VTK 9.1 makes a vtkXOpenGLRenderWindow, which needs an X
 *   server even offscreen (and crashes without one): it is returned only
 *   when the X display ($DISPLAY) opens, and all such windows share one
 *   X connection that the factory keeps open;
 * - else nullptr, with an error that says why.
 *
 * Tests, benchmarks and the Python package create their windows here, so
 * that all of them run without a display where EGL works.
 *
 * In C++:
 * @code
 * vtkSmartPointer<vtkRenderWindow> window =
 *   vtkSmartPointer<vtkRenderWindow>::Take(vtkBTFOffscreenWindow::NewRenderWindow());
 * @endcode
 * In Python: `window = vtkbtf.vtkBTFOffscreenWindow.NewRenderWindow()`.
 */

#ifndef vtkBTFOffscreenWindow_h
#define vtkBTFOffscreenWindow_h

#include "vtkBTFRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkWrappingHints.h" // For VTK_NEWINSTANCE

class vtkRenderWindow;

class VTKBTFRENDERING_EXPORT vtkBTFOffscreenWindow : public vtkObject
{
public:
  static vtkBTFOffscreenWindow* New();
  vtkTypeMacro(vtkBTFOffscreenWindow, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * A new offscreen render window (the caller owns the reference), or
   * nullptr with an error where neither EGL nor an X display is there.
   */
  VTK_NEWINSTANCE
  static vtkRenderWindow* NewRenderWindow();

protected:
  vtkBTFOffscreenWindow() = default;
  ~vtkBTFOffscreenWindow() override = default;

private:
  vtkBTFOffscreenWindow(const vtkBTFOffscreenWindow&) = delete;
  void operator=(const vtkBTFOffscreenWindow&) = delete;
};

#endif

set(classes
  vtkBTFOffscreenWindow
  vtkBTFPolyDataMapper
  vtkBTFSoftwareRenderer
  vtkBTFVertexShading)

# Rendering without an X server: a surfaceless EGL context (Mesa) under a
# generic VTK window, when libEGL is there.
find_package(OpenGL QUIET COMPONENTS EGL)
if (OpenGL_EGL_FOUND)
  list(APPEND classes vtkBTFEGLRenderWindow)
endif ()

# The mapper's GLSL, encoded as C strings (as VTK's Rendering/OpenGL2 does).
set(shader_files
  glsl/vtkBTFMapperDeclarations.glsl
  glsl/vtkBTFMapperPerPixelFS.glsl
  glsl/vtkBTFMapperPerVertexFS.glsl
  glsl/vtkBTFMapperPerVertexVS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_HEADER "vtkBTFRenderingModule.h"
    EXPORT_SYMBOL "VTKBTFRENDERING_NO_EXPORT"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(vtkbtf::RenderingBTF
  CLASSES ${classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS vtkBTFSceneLights.h vtkBTFShadingKernel.h ${shader_headers})

if (OpenGL_EGL_FOUND)
  vtk_module_link(vtkbtf::RenderingBTF PRIVATE OpenGL::EGL)
  if (TARGET OpenGL::OpenGL)
    vtk_module_link(vtkbtf::RenderingBTF PRIVATE OpenGL::OpenGL)
  endif ()
  vtk_module_definitions(vtkbtf::RenderingBTF PUBLIC VTKBTF_HAVE_EGL=1)
endif ()

# vtkBTFOffscreenWindow checks that the X display opens before it hands out
# VTK's X window (which crashes without one).
find_package(X11 QUIET)
if (TARGET X11::X11)
  vtk_module_link(vtkbtf::RenderingBTF PRIVATE X11::X11)
  vtk_module_definitions(vtkbtf::RenderingBTF PRIVATE VTKBTF_HAVE_X11=1)
endif ()

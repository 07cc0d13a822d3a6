vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFOffscreenWindow.cxx
  TestBTFPolyDataMapperColorModels.cxx
  TestBTFPolyDataMapperLayers.cxx
  TestBTFPolyDataMapperModes.cxx
  TestBTFPolyDataMapperRequestedTerms.cxx
  TestBTFSoftwareRenderer.cxx
  TestBTFVertexShading.cxx)
# Image tests against Testing/Data/Baseline.
vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA
  TestBTFPolyDataMapper.cxx
  TestBTFPolyDataMapperGrazing.cxx
  TestBTFPolyDataMapperInverseOmega.cxx
  TestBTFPolyDataMapperLights.cxx
  TestBTFPolyDataMapperProgressive.cxx
  TestBTFPolyDataMapperQuantized.cxx
  TestBTFPolyDataMapperSphere.cxx
  TestBTFPolyDataMapperTorus.cxx
  TestBTFSoftwareRendererImage.cxx
  TestBTFVertexShadingImage.cxx)
vtk_test_cxx_executable(vtkBTFRenderingCxxTests tests)
# The error catcher shared with the Sources tests.
target_include_directories(vtkBTFRenderingCxxTests
  PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Sources/Testing/Cxx")
# Every window comes from vtkBTFOffscreenWindow: with vtkBTFEGLRenderWindow
# the tests need no X server, so they run with DISPLAY unset (a fallback to
# X would fail them).
if (TARGET OpenGL::EGL)
  foreach (test IN LISTS tests)
    get_filename_component(name "${test}" NAME_WE)
    set_property(TEST "${_vtk_build_test}Cxx-${name}" APPEND PROPERTY ENVIRONMENT "DISPLAY=")
  endforeach ()
endif ()
# The factory once more with EGL's vendors hidden from libglvnd (a vendor
# file that does not exist): VTK's X window where DISPLAY opens, as under
# xvfb-run, else its error.
add_test(NAME "${_vtk_build_test}Cxx-TestBTFOffscreenWindowWithoutEGL"
  COMMAND vtkBTFRenderingCxxTests TestBTFOffscreenWindow)
set_property(TEST "${_vtk_build_test}Cxx-TestBTFOffscreenWindowWithoutEGL"
  PROPERTY ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-egl-vendor.json")
get_test_property("${_vtk_build_test}Cxx-TestBTFOffscreenWindow" FAIL_REGULAR_EXPRESSION fail)
set_tests_properties("${_vtk_build_test}Cxx-TestBTFOffscreenWindowWithoutEGL"
  PROPERTIES
    LABELS "${_vtk_build_test_labels}"
    FAIL_REGULAR_EXPRESSION "${fail}")

vtk_add_test_cxx(vtkBTFCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFConcentricMap.cxx
  TestBTFAngularGrid.cxx
  TestBTFSample.cxx
  TestBTFModel.cxx)
# The rendering harness: a plain VTK scene against Testing/Data/Baseline, in
# a window of vtkBTFOffscreenWindow (no X server needed with EGL: DISPLAY
# unset, as in Rendering/BTF).
vtk_add_test_cxx(vtkBTFCoreCxxTests tests
  NO_DATA
  TestBTFConcentricMapImage.cxx)
vtk_test_cxx_executable(vtkBTFCoreCxxTests tests)
# The image test's render-and-compare step is shared with Rendering/BTF's.
target_include_directories(vtkBTFCoreCxxTests
  PRIVATE "${CMAKE_SOURCE_DIR}/Rendering/BTF/Testing/Cxx")
if (TARGET OpenGL::EGL)
  set_property(TEST "${_vtk_build_test}Cxx-TestBTFConcentricMapImage"
    APPEND PROPERTY ENVIRONMENT "DISPLAY=")
endif ()

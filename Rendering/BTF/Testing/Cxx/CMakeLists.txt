vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFSoftwareRenderer.cxx)
vtk_test_cxx_executable(vtkBTFRenderingCxxTests tests)

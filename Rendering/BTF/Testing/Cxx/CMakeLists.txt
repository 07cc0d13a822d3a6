vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFSoftwareRenderer.cxx)
# The GPU mapper: image tests against Testing/Data/Baseline (the display
# comes from the test command, see scripts/test.sh).
vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA
  TestBTFPolyDataMapper.cxx)
vtk_test_cxx_executable(vtkBTFRenderingCxxTests tests)

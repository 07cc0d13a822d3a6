vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFSoftwareRenderer.cxx)
# The GPU mapper: image tests against Testing/Data/Baseline (the display
# comes from the test command, see scripts/test.sh).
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
  TestBTFSoftwareRendererImage.cxx)
vtk_test_cxx_executable(vtkBTFRenderingCxxTests tests)

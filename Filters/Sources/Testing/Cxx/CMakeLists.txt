vtk_add_test_cxx(vtkBTFSourcesCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFHeightFieldSourceFlat.cxx
  TestBTFHeightFieldSourceShadow.cxx
  TestBTFHeightFieldSourceMasking.cxx
  TestBTFHeightFieldSourceDeterminism.cxx
  TestBTFHeightFieldSourceDirections.cxx
  TestBTFHeightFieldSourceBadInput.cxx
  TestBTFHeightFieldSourceExact.cxx
  TestBTFHeightFieldSourcePatterns.cxx
  TestBTFHeightFieldSourceProgress.cxx
  TestBTFParametricQuadricPatch.cxx
  TestBTFSurfaceFrames.cxx)
vtk_test_cxx_executable(vtkBTFSourcesCxxTests tests)

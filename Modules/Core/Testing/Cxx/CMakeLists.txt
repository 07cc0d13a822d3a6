vtk_add_test_cxx(vtkBTFCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFConcentricMap.cxx
  TestBTFAngularGrid.cxx
  TestBTFSample.cxx
  TestBTFModel.cxx)
# The rendering harness: a plain VTK scene against Testing/Data/Baseline.
vtk_add_test_cxx(vtkBTFCoreCxxTests tests
  NO_DATA
  TestBTFConcentricMapImage.cxx)
vtk_test_cxx_executable(vtkBTFCoreCxxTests tests)

vtk_add_test_cxx(vtkBTFCoreCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFConcentricMap.cxx
  TestBTFAngularGrid.cxx
  TestBTFSample.cxx)
vtk_test_cxx_executable(vtkBTFCoreCxxTests tests)

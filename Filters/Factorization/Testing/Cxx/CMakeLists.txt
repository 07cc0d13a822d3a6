vtk_add_test_cxx(vtkBTFFactorizationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFFactorize.cxx
  TestBTFReparameterize.cxx)
vtk_test_cxx_executable(vtkBTFFactorizationCxxTests tests)

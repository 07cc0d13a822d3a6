vtk_add_test_cxx(vtkBTFIOCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFImageFolderReader.cxx
  TestBTFSampleFile.cxx
  TestBTFUBO2014Reader.cxx)
vtk_test_cxx_executable(vtkBTFIOCxxTests tests)

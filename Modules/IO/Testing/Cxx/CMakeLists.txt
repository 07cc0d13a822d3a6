# The tests write their files into ctest's temporary folder (-T).
vtk_add_test_cxx(vtkBTFIOCxxTests tests
  NO_DATA NO_VALID
  TestBTFImageFolderReader.cxx
  TestBTFModelFile.cxx
  TestBTFSampleFile.cxx
  TestBTFUBO2014Reader.cxx)
vtk_test_cxx_executable(vtkBTFIOCxxTests tests)

# The tests write their own PNG and OpenEXR files with the libraries.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../vtkbtfIODependencies.cmake")
target_link_libraries(vtkBTFIOCxxTests PRIVATE OpenEXR::OpenEXR OpenImageIO::OpenImageIO)

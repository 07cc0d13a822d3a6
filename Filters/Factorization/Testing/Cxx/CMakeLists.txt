vtk_add_test_cxx(vtkBTFFactorizationCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFFactorize.cxx
  TestBTFQuantize.cxx
  TestBTFReparameterize.cxx)
vtk_test_cxx_executable(vtkBTFFactorizationCxxTests tests)
find_package(Eigen3 3.3 REQUIRED CONFIG)
target_link_libraries(vtkBTFFactorizationCxxTests PRIVATE Eigen3::Eigen)
target_include_directories(vtkBTFFactorizationCxxTests
  PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Sources/Testing/Cxx")

vtk_add_test_cxx(vtkBTFSynthesisCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFFilterBank.cxx
  TestBTFSurfaceSynthesis.cxx
  TestBTFTextonAnalysis.cxx)
vtk_test_cxx_executable(vtkBTFSynthesisCxxTests tests)
find_package(Eigen3 3.3 REQUIRED CONFIG)
target_link_libraries(vtkBTFSynthesisCxxTests PRIVATE Eigen3::Eigen)
# The error catcher and image helpers shared with the Sources tests.
target_include_directories(vtkBTFSynthesisCxxTests
  PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Sources/Testing/Cxx")

vtk_add_test_cxx(vtkBTFAtlasCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFAtlas.cxx
  TestBTFSplatGeometryMaps.cxx
  TestBTFTransferOrientation.cxx)
vtk_test_cxx_executable(vtkBTFAtlasCxxTests tests)
# The error catcher and surface helpers of the Sources and Synthesis tests.
target_include_directories(vtkBTFAtlasCxxTests
  PRIVATE
    "${CMAKE_SOURCE_DIR}/Filters/Sources/Testing/Cxx"
    "${CMAKE_SOURCE_DIR}/Filters/Synthesis/Testing/Cxx")
# Where the Synthesis tests' fixture extracts libcgal-demo's meshes (the
# surface helpers name them).
target_compile_definitions(vtkBTFAtlasCxxTests
  PRIVATE "VTKBTF_CGAL_MESHES=\"${CMAKE_BINARY_DIR}/Testing/Temporary/cgal-meshes/data/meshes\"")

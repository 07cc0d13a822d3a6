vtk_add_test_cxx(vtkBTFSynthesisCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFCleanSurface.cxx
  TestBTFFilterBank.cxx
  TestBTFOrientationField.cxx
  TestBTFRetile.cxx
  TestBTFSurfaceSynthesis.cxx
  TestBTFTextonAnalysis.cxx)
vtk_test_cxx_executable(vtkBTFSynthesisCxxTests tests)
find_package(Eigen3 3.3 REQUIRED CONFIG)
target_link_libraries(vtkBTFSynthesisCxxTests PRIVATE Eigen3::Eigen)
# The error catcher and image helpers shared with the Sources tests.
target_include_directories(vtkBTFSynthesisCxxTests
  PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Sources/Testing/Cxx")

# The meshes of libcgal-demo (CC0) that the surface tests read, extracted
# from its archive at test time by a fixture.
set(vtkbtf_cgal_data "/usr/share/doc/libcgal-dev/data.tar.gz")
set(vtkbtf_cgal_meshes_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/cgal-meshes")
file(MAKE_DIRECTORY "${vtkbtf_cgal_meshes_dir}")
set(vtkbtf_cgal_meshes
  3torus.off blobby-shuffled.off blobby_3cc.off boeing.off cube-ouvert.off cube-shuffled.off
  degtri_sliding.off elephant-with-holes.off ellipe0.003.off holes.off prim.off
  quads_to_stitch.off tet-shuffled.off tetra_intersected_by_triangle.off tetrahedron.off)
list(TRANSFORM vtkbtf_cgal_meshes PREPEND "data/meshes/")
add_test(NAME vtkbtf::SynthesisCxx-ExtractCGALMeshes
  COMMAND "${CMAKE_COMMAND}" -E chdir "${vtkbtf_cgal_meshes_dir}"
          "${CMAKE_COMMAND}" -E tar xzf "${vtkbtf_cgal_data}" ${vtkbtf_cgal_meshes})
set_tests_properties(vtkbtf::SynthesisCxx-ExtractCGALMeshes PROPERTIES
  FIXTURES_SETUP vtkbtf-cgal-meshes)
set_tests_properties(
  vtkbtf::SynthesisCxx-TestBTFCleanSurface
  vtkbtf::SynthesisCxx-TestBTFOrientationField
  vtkbtf::SynthesisCxx-TestBTFRetile
  PROPERTIES FIXTURES_REQUIRED vtkbtf-cgal-meshes)
target_compile_definitions(vtkBTFSynthesisCxxTests
  PRIVATE "VTKBTF_CGAL_MESHES=\"${vtkbtf_cgal_meshes_dir}/data/meshes\"")

vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestBTFPolyDataMapperColorModels.cxx
  TestBTFPolyDataMapperRequestedTerms.cxx
  TestBTFSoftwareRenderer.cxx)
# The GPU mapper: image tests against Testing/Data/Baseline (the display
# comes from the test command, see scripts/test.sh).
vtk_add_test_cxx(vtkBTFRenderingCxxTests tests
  NO_DATA
  TestBTFPolyDataMapper.cxx
  TestBTFPolyDataMapperGrazing.cxx
  TestBTFPolyDataMapperInverseOmega.cxx
  TestBTFPolyDataMapperLights.cxx
  TestBTFPolyDataMapperProgressive.cxx
  TestBTFPolyDataMapperQuantized.cxx
  TestBTFPolyDataMapperSphere.cxx
  TestBTFPolyDataMapperTorus.cxx
  TestBTFSoftwareRendererImage.cxx)
vtk_test_cxx_executable(vtkBTFRenderingCxxTests tests)
# With vtkBTFEGLRenderWindow the mapper tests need no X server: they run
# with DISPLAY unset, so that a fallback to X would fail them.
if (TARGET OpenGL::EGL)
  foreach (name IN ITEMS
      TestBTFPolyDataMapper TestBTFPolyDataMapperGrazing TestBTFPolyDataMapperInverseOmega
      TestBTFPolyDataMapperLights TestBTFPolyDataMapperProgressive
      TestBTFPolyDataMapperQuantized TestBTFPolyDataMapperSphere TestBTFPolyDataMapperTorus)
    set_property(TEST "${_vtk_build_test}Cxx-${name}" APPEND PROPERTY ENVIRONMENT "DISPLAY=")
  endforeach ()
endif ()

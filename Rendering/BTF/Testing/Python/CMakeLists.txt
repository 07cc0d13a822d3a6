vtkbtf_add_python_tests(
  test_polydata_mapper.py
  test_software_renderer.py
  test_vertex_shading.py)
# No X server needed with vtkBTFEGLRenderWindow (see ../Cxx/CMakeLists.txt).
if (TARGET OpenGL::EGL)
  set_property(TEST "${_vtk_build_test}Python-test_polydata_mapper"
    APPEND PROPERTY ENVIRONMENT "DISPLAY=")
endif ()

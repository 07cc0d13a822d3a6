# The pure-Python part of the vtkbtf package: __init__.py imports every
# wrapped module, the rest is the command line, its figures and the numpy
# helpers; bin/vtkbtf runs the command line.
set(vtkbtf_python_libraries)
foreach (module IN LISTS vtkbtf_modules)
  vtk_module_get_property("${module}"
    PROPERTY "INTERFACE_vtk_module_library_name"
    VARIABLE library_name)
  list(APPEND vtkbtf_python_libraries "${library_name}")
endforeach ()
list(JOIN vtkbtf_python_libraries "\", \"" vtkbtf_python_libraries_string)

# The VTK the compiled modules link to: __init__.py refuses another one.
set(vtkbtf_vtkmodules_dir "${VTK_PREFIX_PATH}/${VTK_PYTHONPATH}/vtkmodules")
configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkbtf/__init__.py.in"
  "${vtkbtf_python_build_dir}/vtkbtf/__init__.py"
  @ONLY)

set(vtkbtf_python_files
  __main__.py
  arrays.py
  cli.py
  commands.py
  evaluation.py
  main_job.py
  meshes.py
  progress.py
  pyvista.py
  rendering.py
  sheets.py
  synthesis.py)
foreach (file IN LISTS vtkbtf_python_files)
  configure_file(
    "${CMAKE_CURRENT_SOURCE_DIR}/vtkbtf/${file}"
    "${vtkbtf_python_build_dir}/vtkbtf/${file}"
    COPYONLY)
  list(APPEND vtkbtf_python_installed "${vtkbtf_python_build_dir}/vtkbtf/${file}")
endforeach ()

install(
  FILES "${vtkbtf_python_build_dir}/vtkbtf/__init__.py" ${vtkbtf_python_installed}
  DESTINATION "${vtkbtf_python_destination}/vtkbtf")

# bin/vtkbtf: the package sits at the same place relative to bin/ in the
# build tree and in an install prefix.
file(RELATIVE_PATH vtkbtf_script_to_package
  "/${CMAKE_INSTALL_BINDIR}" "/${vtkbtf_python_destination}")
configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkbtf.in"
  "${CMAKE_CURRENT_BINARY_DIR}/script/vtkbtf"
  @ONLY)
file(COPY "${CMAKE_CURRENT_BINARY_DIR}/script/vtkbtf"
  DESTINATION "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                   WORLD_READ WORLD_EXECUTE)
install(
  PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/script/vtkbtf"
  DESTINATION "${CMAKE_INSTALL_BINDIR}")

if (BUILD_TESTING)
  set(_vtk_build_test "vtkbtf")
  vtkbtf_add_python_tests(
    Testing/test_command_line.py
    Testing/test_cli.py
    Testing/test_arrays.py
    Testing/test_import_check.py
    Testing/test_pyvista.py
    Testing/test_synthesize.py)
  set_property(TEST vtkbtfPython-test_cli vtkbtfPython-test_import_check APPEND PROPERTY
    ENVIRONMENT "VTKBTF_SCRIPT=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/vtkbtf")
  # Without pyvista (never a dependency) pytest skips the whole file and
  # exits with 5: ctest reports the test as skipped.
  set_property(TEST vtkbtfPython-test_pyvista PROPERTY SKIP_RETURN_CODE 5)
endif ()

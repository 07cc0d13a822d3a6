# The pure-Python part of the vtkbtf package: __init__.py imports every
# wrapped module, the rest is the command line and its figures.
set(vtkbtf_python_libraries)
foreach (module IN LISTS vtkbtf_modules)
  _vtk_module_get_module_property("${module}"
    PROPERTY "library_name"
    VARIABLE library_name)
  list(APPEND vtkbtf_python_libraries "${library_name}")
endforeach ()
list(JOIN vtkbtf_python_libraries "\", \"" vtkbtf_python_libraries_string)

configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkbtf/__init__.py.in"
  "${vtkbtf_python_build_dir}/vtkbtf/__init__.py"
  @ONLY)

set(vtkbtf_python_files
  __main__.py
  evaluation.py
  plots.py
  rendering.py
  sheets.py)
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

if (BUILD_TESTING)
  set(_vtk_build_test "vtkbtf")
  vtkbtf_add_python_tests(Testing/test_command_line.py)
endif ()

# Project-wide tests: the Python package as a whole, and the install tree.
add_test(NAME vtkbtf-python-import-build
  COMMAND "${Python3_EXECUTABLE}" -c "import vtkbtf, sys; sys.exit(0 if vtkbtf.vtkBTFConcentricMap else 1)")
set_tests_properties(vtkbtf-python-import-build PROPERTIES
  ENVIRONMENT "PYTHONPATH=${vtkbtf_python_build_dir}")

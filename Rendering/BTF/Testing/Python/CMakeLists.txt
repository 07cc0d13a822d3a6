vtkbtf_add_python_tests(
  test_software_renderer.py)

vtkbtf_add_python_tests(
  test_surface_synthesis.py
  test_texton_analysis.py)

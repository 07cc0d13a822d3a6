vtkbtf_add_python_tests(
  test_texton_analysis.py)

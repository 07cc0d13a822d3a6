vtkbtf_add_python_tests(
  test_atlas.py
  test_splat.py)

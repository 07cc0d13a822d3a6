vtkbtf_add_python_tests(
  test_atlas.py
  test_splat.py
  test_weave_seams.py)

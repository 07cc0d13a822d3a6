vtkbtf_add_python_tests(
  test_orientation_field.py
  test_retile.py
  test_surface_synthesis.py
  test_surface_synthesis_flat.py
  test_texton_analysis.py)

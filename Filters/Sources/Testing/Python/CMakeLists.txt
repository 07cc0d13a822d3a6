vtkbtf_add_python_tests(
  test_height_field_source.py
  test_parametric_quadric_patch.py
  test_surface_frames.py)

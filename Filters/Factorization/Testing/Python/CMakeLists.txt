vtkbtf_add_python_tests(
  test_factorize.py
  test_progress.py
  test_reparameterize.py
  test_requested_terms.py)

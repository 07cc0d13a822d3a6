vtkbtf_add_python_tests(
  test_image_folder_reader.py
  test_model_file.py
  test_sample_file.py
  test_ubo2014_model_reader.py
  test_ubo2014_reader.py)

# Project-wide tests: the Python package from the build tree and from an
# install prefix.
add_test(NAME vtkbtf-python-import-build
  COMMAND "${Python3_EXECUTABLE}" -c "import vtkbtf; vtkbtf.vtkBTFConcentricMap()")
set_tests_properties(vtkbtf-python-import-build PROPERTIES
  ENVIRONMENT "PYTHONPATH=${vtkbtf_python_build_dir}")

add_test(NAME vtkbtf-install
  COMMAND "${CMAKE_COMMAND}"
          "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
          "-DPREFIX=${CMAKE_BINARY_DIR}/Testing/install-prefix"
          "-DPYTHON=${Python3_EXECUTABLE}"
          "-DPYTHON_DESTINATION=${vtkbtf_python_destination}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")

# C++ projects outside vtkbtf configured, built and run against a fresh
# install prefix through find_package(vtkbtf).
add_test(NAME vtkbtf-install-cxx
  COMMAND "${CMAKE_COMMAND}"
          "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
          "-DPREFIX=${CMAKE_BINARY_DIR}/Testing/install-prefix-cxx"
          "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/install-consumer"
          "-DGENERATOR=${CMAKE_GENERATOR}"
          "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/Install/TestConsumer.cmake")

# The README's Python examples run as written, and its links resolve.
add_test(NAME vtkbtf-readme
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/test_readme.py")
set_tests_properties(vtkbtf-readme PROPERTIES
  ENVIRONMENT "PYTHONPATH=${vtkbtf_python_build_dir}")

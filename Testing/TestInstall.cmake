# Install into a fresh prefix and import every wrapped class from there,
# with the build tree out of the way.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result
  OUTPUT_QUIET)
if (result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif ()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PREFIX}/${PYTHON_DESTINATION}"
          "${PYTHON}" -c
          "import vtkbtf, os; assert os.path.realpath(vtkbtf.__file__).startswith(os.path.realpath('${PREFIX}')), vtkbtf.__file__; names = [n for n in dir(vtkbtf) if n.startswith('vtkBTF')]; classes = [getattr(vtkbtf, n) for n in names if isinstance(getattr(vtkbtf, n), type)]; [c() for c in classes]; print(len(classes), 'classes')"
  WORKING_DIRECTORY "${PREFIX}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
message(STATUS "${output}")
if (result)
  message(FATAL_ERROR "importing vtkbtf from the install prefix failed")
endif ()

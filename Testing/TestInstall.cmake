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
          "import vtkbtf, os, sys
import vtkbtf.__main__, vtkbtf.evaluation, vtkbtf.plots, vtkbtf.rendering, vtkbtf.sheets
assert os.path.realpath(vtkbtf.__file__).startswith(os.path.realpath('${PREFIX}')), vtkbtf.__file__
classes = [getattr(vtkbtf, n) for n in dir(vtkbtf) if n.startswith('vtkBTF') and isinstance(getattr(vtkbtf, n), type)]
made = 0
for c in classes:
    try:
        c()
        made += 1
    except TypeError as e:
        if 'abstract' not in str(e):
            raise
print(len(classes), 'classes,', made, 'instantiated')
sys.exit(0 if made > 0 else 1)"
  WORKING_DIRECTORY "${PREFIX}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
message(STATUS "${output}")
if (result)
  message(FATAL_ERROR "importing vtkbtf from the install prefix failed")
endif ()

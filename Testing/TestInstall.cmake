# Install into a fresh prefix and import every wrapped class from there,
# with the build tree out of the way.
include("${CMAKE_CURRENT_LIST_DIR}/Install/InstallPrefix.cmake")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PREFIX}/${PYTHON_DESTINATION}"
          "${PYTHON}" -c
          "import vtkbtf, os, sys
import vtkbtf.__main__, vtkbtf.evaluation, vtkbtf.rendering, vtkbtf.sheets, vtkbtf.synthesis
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

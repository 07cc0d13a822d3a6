# Install into a fresh prefix, then configure, build and run the C++
# projects of Testing/Install against that prefix alone
# (CMAKE_PREFIX_PATH=PREFIX): Components checks what find_package(vtkbtf)
# finds, Consumer builds a program on four modules and runs it.
include("${CMAKE_CURRENT_LIST_DIR}/InstallPrefix.cmake")
file(REMOVE_RECURSE "${WORK_DIR}")

function (run_step what)
  execute_process(
    COMMAND ${ARGN}
    RESULT_VARIABLE result
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if (result)
    message(FATAL_ERROR "${what} failed (${result}):\n${output}")
  endif ()
  message(STATUS "${what}: ok")
  set(output "${output}" PARENT_SCOPE)
endfunction ()

foreach (project IN ITEMS Components Consumer)
  run_step("configuring ${project}"
    "${CMAKE_COMMAND}"
      -S "${CMAKE_CURRENT_LIST_DIR}/${project}"
      -B "${WORK_DIR}/${project}"
      -G "${GENERATOR}"
      "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
      -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_PREFIX_PATH=${PREFIX}"
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  # The package came from the prefix, not from the build tree.
  file(STRINGS "${WORK_DIR}/${project}/CMakeCache.txt" vtkbtf_dir REGEX "^vtkbtf_DIR:")
  file(REAL_PATH "${PREFIX}/lib/cmake/vtkbtf" expected_dir)
  if (NOT vtkbtf_dir MATCHES "=${expected_dir}$")
    message(FATAL_ERROR "${project} found vtkbtf elsewhere: ${vtkbtf_dir}")
  endif ()
endforeach ()

run_step("building Consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/Consumer")
run_step("running Consumer" "${WORK_DIR}/Consumer/vtkbtf_consumer" "${WORK_DIR}/model.exr")
message(STATUS "${output}")

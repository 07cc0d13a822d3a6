# Included by the install tests: install BUILD_DIR into a fresh PREFIX.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result
  OUTPUT_QUIET)
if (result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif ()

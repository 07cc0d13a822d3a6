add_subdirectory(Cxx)
add_subdirectory(Python)

# A short run of each reader's libFuzzer target (Testing/Fuzzing), when the
# fuzz build of scripts/fuzz.sh exists (it needs clang); fuzz.sh rebuilds the
# target there first. Long runs are scripts/fuzz.sh TARGET SECONDS.
set(VTKBTF_FUZZ_BUILD_DIR "${CMAKE_SOURCE_DIR}/build-fuzz" CACHE PATH
  "The fuzz build of scripts/fuzz.sh, whose targets ctest runs for 10 s each when it exists")
if (EXISTS "${VTKBTF_FUZZ_BUILD_DIR}/build.ninja")
  include("${CMAKE_SOURCE_DIR}/Testing/Fuzzing/vtkbtfFuzzTargets.cmake")
  foreach (name IN LISTS vtkbtf_fuzz_targets)
    add_test(NAME "vtkbtf::IOFuzz-${name}"
      COMMAND "${CMAKE_SOURCE_DIR}/scripts/fuzz.sh" "${name}" 10
              "${CMAKE_BINARY_DIR}/Testing/Temporary/fuzz_${name}.json")
    set_tests_properties("vtkbtf::IOFuzz-${name}" PROPERTIES
      ENVIRONMENT "VTKBTF_BUILD_DIR=${CMAKE_BINARY_DIR};VTKBTF_FUZZ_BUILD_DIR=${VTKBTF_FUZZ_BUILD_DIR}"
      LABELS "vtkbtf::IO;fuzz"
      # The run itself is 10 s; a rebuild of Core and IO takes minutes.
      TIMEOUT 1200)
  endforeach ()
endif ()

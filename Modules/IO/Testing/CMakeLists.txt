add_subdirectory(Cxx)
add_subdirectory(Python)

# A short run of each reader's libFuzzer target (Testing/Fuzzing) in the
# clang fuzz build of scripts/fuzz.sh; the fixture installs clang when it is
# missing, builds the targets there (minutes, the first time) and takes their
# seeds from this build's IO tests (skipped, status 77, where clang cannot be
# installed; label fuzz only, so that -L vtkbtf::IO starts no clang build).
# Long runs are scripts/fuzz.sh TARGET SECONDS.
option(VTKBTF_FUZZ_TESTS "Run each reader's libFuzzer target for 10 s under ctest (needs clang)" ON)
set(VTKBTF_FUZZ_BUILD_DIR "${CMAKE_SOURCE_DIR}/build-fuzz" CACHE PATH
  "The fuzz build of scripts/fuzz.sh, whose targets ctest runs for 10 s each")
if (VTKBTF_FUZZ_TESTS)
  set(environment
    "VTKBTF_BUILD_DIR=${CMAKE_BINARY_DIR};VTKBTF_FUZZ_BUILD_DIR=${VTKBTF_FUZZ_BUILD_DIR}")
  add_test(NAME "vtkbtf::IOFuzz-build" COMMAND "${CMAKE_SOURCE_DIR}/scripts/fuzz.sh" --build)
  set_tests_properties("vtkbtf::IOFuzz-build" PROPERTIES
    ENVIRONMENT "${environment}"
    LABELS fuzz
    SKIP_RETURN_CODE 77
    FIXTURES_SETUP vtkbtf_fuzz_build
    # An ASan build of Core, IO and the targets with clang.
    TIMEOUT 2400)
  include("${CMAKE_SOURCE_DIR}/Testing/Fuzzing/vtkbtfFuzzTargets.cmake")
  foreach (name IN LISTS vtkbtf_fuzz_targets)
    add_test(NAME "vtkbtf::IOFuzz-${name}"
      COMMAND "${CMAKE_SOURCE_DIR}/scripts/fuzz.sh" "${name}" 10
              "${CMAKE_BINARY_DIR}/Testing/Temporary/fuzz_${name}.json")
    set_tests_properties("vtkbtf::IOFuzz-${name}" PROPERTIES
      ENVIRONMENT "${environment}"
      LABELS fuzz
      SKIP_RETURN_CODE 77
      FIXTURES_REQUIRED vtkbtf_fuzz_build
      TIMEOUT 300)
  endforeach ()
endif ()

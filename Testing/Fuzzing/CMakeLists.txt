# libFuzzer targets of the readers (see vtkbtfFuzzTargets.cmake). They need
# clang and a tree built with -fsanitize=fuzzer-no-link,address,undefined:
# scripts/fuzz.sh configures such a build (build-fuzz/) with VTKBTF_FUZZING
# on, builds only these targets and what they need (Core and IO), and runs
# one.
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VTKBTF_FUZZING needs clang's libFuzzer, not ${CMAKE_CXX_COMPILER_ID}: "
    "configure with CMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
endif ()
include("${CMAKE_CURRENT_SOURCE_DIR}/vtkbtfFuzzTargets.cmake")
# For the image folder's target, which sets OpenImageIO's threads.
include("${CMAKE_SOURCE_DIR}/Modules/IO/vtkbtfIODependencies.cmake")

add_library(vtkbtf_fuzzing STATIC vtkBTFFuzzing.cxx)
target_link_libraries(vtkbtf_fuzzing PUBLIC VTK::CommonCore)
foreach (name IN LISTS vtkbtf_fuzz_targets)
  add_executable(vtkbtf_fuzz_${name} fuzz_${name}.cxx)
  target_link_libraries(vtkbtf_fuzz_${name} PRIVATE vtkbtf_fuzzing vtkbtf::IO vtkbtf::Core
    VTK::CommonCore VTK::CommonExecutionModel OpenImageIO::OpenImageIO)
  target_compile_options(vtkbtf_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(vtkbtf_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach ()

# Benchmarks: one executable each, run by one command each (see README).
# Each writes its figures as JSON into ${CMAKE_BINARY_DIR}/benchmarks, every
# figure against a baseline measured in the same process.
set(vtkbtf_benchmark_output "${CMAKE_BINARY_DIR}/benchmarks")

# The ray-traced height-field source: the default 128^2 x 8^4 sample.
if (TARGET vtkbtf::Sources)
  add_executable(vtkBTFBenchmarkHeightFieldSource BenchmarkHeightFieldSource.cxx)
  target_link_libraries(vtkBTFBenchmarkHeightFieldSource
    PRIVATE
      vtkbtf::Sources
      vtkbtf::Core
      VTK::CommonCore
      VTK::CommonDataModel)
  target_compile_definitions(vtkBTFBenchmarkHeightFieldSource
    PRIVATE
      "VTKBTF_BENCHMARK_OUTPUT=\"${vtkbtf_benchmark_output}\"")
endif ()

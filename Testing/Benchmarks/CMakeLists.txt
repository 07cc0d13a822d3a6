# Benchmarks: one executable each, run by one command each (see README).
# Each writes its figures as JSON into ${CMAKE_BINARY_DIR}/benchmarks, every
# figure against a baseline measured in the same process.
set(vtkbtf_benchmark_output "${CMAKE_BINARY_DIR}/benchmarks")

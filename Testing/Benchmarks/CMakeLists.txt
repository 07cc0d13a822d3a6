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

# The GPU mapper's modes against a plain textured mapper (800 x 600
# offscreen, without X where EGL works). The plot uses VTK's charts.
find_package(VTK 9.1 QUIET COMPONENTS ChartsCore ViewsContext2D RenderingContextOpenGL2)
if (TARGET vtkbtf::RenderingBTF AND TARGET vtkbtf::Sources AND TARGET vtkbtf::Factorization AND
    TARGET VTK::ChartsCore AND TARGET VTK::ViewsContext2D AND TARGET VTK::RenderingContextOpenGL2)
  add_executable(vtkBTFBenchmarkMapper BenchmarkMapper.cxx)
  target_link_libraries(vtkBTFBenchmarkMapper
    PRIVATE
      vtkbtf::RenderingBTF
      vtkbtf::Sources
      vtkbtf::Factorization
      vtkbtf::Core
      VTK::ChartsCore
      VTK::CommonColor
      VTK::CommonComputationalGeometry
      VTK::FiltersSources
      VTK::InteractionStyle
      VTK::IOImage
      VTK::RenderingContextOpenGL2
      VTK::RenderingFreeType
      VTK::RenderingOpenGL2
      VTK::ViewsContext2D)
  vtk_module_autoinit(
    TARGETS vtkBTFBenchmarkMapper
    MODULES VTK::InteractionStyle VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
      VTK::RenderingOpenGL2)
  target_compile_definitions(vtkBTFBenchmarkMapper
    PRIVATE
      "VTKBTF_BENCHMARK_OUTPUT=\"${vtkbtf_benchmark_output}\"")
  # Captures, PSNR and test surfaces shared with the mapper's tests.
  target_include_directories(vtkBTFBenchmarkMapper
    PRIVATE "${CMAKE_SOURCE_DIR}/Rendering/BTF/Testing/Cxx")
endif ()

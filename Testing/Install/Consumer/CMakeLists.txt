# A project outside vtkbtf, as a C++ user writes it: vtkbtf comes from
# find_package alone (CMAKE_PREFIX_PATH=<install prefix>), VTK through it.
cmake_minimum_required(VERSION 3.16)
project(vtkbtfConsumer LANGUAGES CXX)

find_package(vtkbtf 0.1 REQUIRED COMPONENTS Core Sources Factorization IO)

add_executable(vtkbtf_consumer main.cxx)
target_compile_features(vtkbtf_consumer PRIVATE cxx_std_17)
target_link_libraries(vtkbtf_consumer PRIVATE ${vtkbtf_LIBRARIES})

cmake_minimum_required(VERSION 3.16)
project(vtkbtf VERSION 0.1.0 LANGUAGES C CXX)

# CGAL's config forces BUILD_TESTING off, so CTest must be included first.
include(CTest)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# vtk_module_build makes static libraries unless this is on; the Python
# wrapping needs shared ones.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Relative, so that an install tree works wherever it is copied: libraries
# find each other in lib/, the Python modules in lib/python3/dist-packages/vtkbtf
# find them three levels up.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../../..")

# Debian's VTK is wrapped for /usr/bin/python3; another python3 earlier on
# PATH cannot import it.
set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python used for wrapping and tests")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonColor
  CommonComputationalGeometry
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonMath
  CommonSystem
  CommonTransforms
  FiltersCore
  FiltersGeneral
  FiltersSources
  FiltersTexture
  ImagingCore
  IOImage
  InteractionStyle
  Python
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  TestingCore
  TestingRendering
  WrappingPythonCore)

# Baselines live in the source tree, so ExternalData only links them; it
# needs an object store all the same.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")

# pytest files of a module run under ctest with the build tree's package
# and the tests' shared helpers (Testing/Python/btftesting.py, a plugin).
function (vtkbtf_add_python_tests)
  foreach (test_file IN LISTS ARGN)
    get_filename_component(test_name "${test_file}" NAME_WE)
    add_test(NAME "${_vtk_build_test}Python-${test_name}"
      COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider -p btftesting
              "${CMAKE_CURRENT_SOURCE_DIR}/${test_file}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties("${_vtk_build_test}Python-${test_name}" PROPERTIES
      ENVIRONMENT "PYTHONPATH=${vtkbtf_python_build_dir}:${CMAKE_SOURCE_DIR}/Testing/Python;VTKBTF_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
  endforeach ()
endfunction ()

vtk_module_python_default_destination(vtkbtf_python_destination)
set(vtkbtf_python_build_dir "${CMAKE_BINARY_DIR}/${vtkbtf_python_destination}")

vtk_module_find_modules(vtkbtf_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES ${vtkbtf_module_files}
  WANT_BY_DEFAULT ON
  PROVIDES_MODULES vtkbtf_modules
  ENABLE_TESTS "${BUILD_TESTING}")

set(vtkbtf_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/vtkbtf")
vtk_module_build(
  MODULES ${vtkbtf_modules}
  PACKAGE vtkbtf
  INSTALL_EXPORT vtkbtf
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkbtf"
  CMAKE_DESTINATION "${vtkbtf_cmake_destination}"
  TEST_DIRECTORY_NAME Testing
  TEST_DATA_TARGET vtkbtf-data
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

# The CMake package, for find_package(vtkbtf COMPONENTS Core IO ...) from an
# install prefix (or from the build tree, with vtkbtf_DIR set to
# build/lib/cmake/vtkbtf): a config around the targets and module properties
# that vtk_module_build exports, and VTK's file of the packages the modules
# find with vtk_module_find_package.
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${vtkbtf_cmake_destination}"
  FILE_NAME "vtkbtf-vtk-module-find-packages.cmake"
  MODULES ${vtkbtf_modules})
string(REPLACE "vtkbtf::" "" vtkbtf_components "${vtkbtf_modules}")
string(REPLACE ";" ", " vtkbtf_components_doc "${vtkbtf_components}")
set(vtkbtf_vtk_version "${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}")
configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/vtkbtf-config.cmake.in"
  "${CMAKE_BINARY_DIR}/${vtkbtf_cmake_destination}/vtkbtf-config.cmake"
  @ONLY)
include(CMakePackageConfigHelpers)
# Before 1.0 a minor version may change the API.
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${vtkbtf_cmake_destination}/vtkbtf-config-version.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${vtkbtf_cmake_destination}/vtkbtf-config.cmake"
    "${CMAKE_BINARY_DIR}/${vtkbtf_cmake_destination}/vtkbtf-config-version.cmake"
  DESTINATION "${vtkbtf_cmake_destination}"
  COMPONENT development)

vtk_module_wrap_python(
  MODULES ${vtkbtf_modules}
  TARGET vtkbtf::Python
  INSTALL_EXPORT vtkbtfPython
  PYTHON_PACKAGE "vtkbtf"
  MODULE_DESTINATION "${vtkbtf_python_destination}"
  CMAKE_DESTINATION "${vtkbtf_cmake_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)

add_subdirectory(Wrapping/Python)
add_subdirectory(Testing/Benchmarks)
if (VTKBTF_FUZZING) # the readers' libFuzzer targets (clang): scripts/fuzz.sh
  add_subdirectory(Testing/Fuzzing)
endif ()

if (BUILD_TESTING)
  include(ExternalData)
  ExternalData_Add_Target(vtkbtf-data)
  add_subdirectory(Testing)
endif ()

# Configure-only checks of vtkbtf-config.cmake against an install prefix:
# components find the VTK modules their modules depend on, a caller's own
# VTK_LIBRARIES is kept, an unknown required component makes the package
# not found with a message naming it (an optional one does not), and no
# COMPONENTS means all of them.
cmake_minimum_required(VERSION 3.16)
project(vtkbtfComponents LANGUAGES CXX)

find_package(VTK REQUIRED COMPONENTS CommonCore)
set(vtk_libraries "${VTK_LIBRARIES}")

# VTK imports all its targets at once, but finds the packages of a module
# only for the components asked for: those of the public and private
# dependencies of the requested modules, and no others.
find_package(vtkbtf REQUIRED COMPONENTS Sources)
if (NOT vtkbtf_LIBRARIES STREQUAL "vtkbtf::Sources" OR NOT vtkbtf_Sources_FOUND)
  message(FATAL_ERROR "COMPONENTS Sources gave vtkbtf_LIBRARIES '${vtkbtf_LIBRARIES}'")
endif ()
if (NOT VTK_CommonComputationalGeometry_FOUND OR NOT VTK_FiltersCore_FOUND OR
    DEFINED VTK_RenderingOpenGL2_FOUND)
  message(FATAL_ERROR "COMPONENTS Sources: VTK CommonComputationalGeometry "
    "'${VTK_CommonComputationalGeometry_FOUND}', FiltersCore '${VTK_FiltersCore_FOUND}', "
    "RenderingOpenGL2 '${VTK_RenderingOpenGL2_FOUND}' (expected 1, 1, unset)")
endif ()
find_package(vtkbtf REQUIRED COMPONENTS RenderingBTF)
if (NOT vtkbtf_LIBRARIES STREQUAL "vtkbtf::RenderingBTF" OR NOT VTK_RenderingOpenGL2_FOUND)
  message(FATAL_ERROR "COMPONENTS RenderingBTF gave vtkbtf_LIBRARIES '${vtkbtf_LIBRARIES}', "
    "VTK RenderingOpenGL2 '${VTK_RenderingOpenGL2_FOUND}'")
endif ()
if (NOT VTK_LIBRARIES STREQUAL vtk_libraries)
  message(FATAL_ERROR "find_package(vtkbtf) changed VTK_LIBRARIES to '${VTK_LIBRARIES}'")
endif ()

find_package(vtkbtf QUIET COMPONENTS Core NoSuchModule)
if (vtkbtf_FOUND OR NOT vtkbtf_NOT_FOUND_MESSAGE MATCHES "NoSuchModule component is not recognized")
  message(FATAL_ERROR "COMPONENTS NoSuchModule: found '${vtkbtf_FOUND}', message '${vtkbtf_NOT_FOUND_MESSAGE}'")
endif ()
find_package(vtkbtf QUIET COMPONENTS Core OPTIONAL_COMPONENTS NoSuchModule)
if (NOT vtkbtf_FOUND OR vtkbtf_NoSuchModule_FOUND OR NOT vtkbtf_LIBRARIES STREQUAL "vtkbtf::Core")
  message(FATAL_ERROR "OPTIONAL_COMPONENTS NoSuchModule: found '${vtkbtf_FOUND}', '${vtkbtf_LIBRARIES}'")
endif ()
find_package(vtkbtf REQUIRED)
list(TRANSFORM vtkbtf_AVAILABLE_COMPONENTS PREPEND "vtkbtf::" OUTPUT_VARIABLE all_targets)
if (NOT vtkbtf_LIBRARIES STREQUAL all_targets OR NOT "IO" IN_LIST vtkbtf_AVAILABLE_COMPONENTS)
  message(FATAL_ERROR "no COMPONENTS gave vtkbtf_LIBRARIES '${vtkbtf_LIBRARIES}'")
endif ()
message(STATUS "vtkbtf components: ok")

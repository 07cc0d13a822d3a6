# OpenEXR and OpenImageIO as Debian 12 ships them. Included by this module's
# CMakeLists.txt and by its C++ tests, which write images with both libraries
# (the tests are configured from the top-level directory, so the imported
# targets found here are not visible there).
find_package(OpenEXR 3 CONFIG REQUIRED)
# Its config also checks that the openimageio-tools binaries exist.
find_package(OpenImageIO 2.4 CONFIG REQUIRED)

# Debian's OpenImageIO target lists /usr/include/opencv4, which does not
# exist without OpenCV and makes CMake reject the target; no header here
# needs it.
if (TARGET OpenImageIO::OpenImageIO)
  foreach (_vtkbtf_prop IN ITEMS INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(_vtkbtf_dirs OpenImageIO::OpenImageIO "${_vtkbtf_prop}")
    if (_vtkbtf_dirs)
      list(FILTER _vtkbtf_dirs EXCLUDE REGEX "opencv4")
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
        "${_vtkbtf_prop}" "${_vtkbtf_dirs}")
    endif ()
  endforeach ()
  unset(_vtkbtf_dirs)
  unset(_vtkbtf_prop)
endif ()

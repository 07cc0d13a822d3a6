include("${CMAKE_CURRENT_SOURCE_DIR}/vtkbtfIODependencies.cmake")

set(classes
  vtkBTFImageFolderReader
  vtkBTFModelReader
  vtkBTFModelWriter
  vtkBTFSampleReader
  vtkBTFSampleWriter
  vtkBTFUBO2014ModelReader
  vtkBTFUBO2014Reader)

vtk_module_add_module(vtkbtf::IO
  CLASSES ${classes}
  SOURCES
    vtkBTFIOUtilities.cxx
    vtkBTFOpenEXRHelpers.cxx
  PRIVATE_HEADERS
    vtkBTFIOUtilities.h
    vtkBTFModelFileFormat.h
    vtkBTFOpenEXRHelpers.h
    vtkBTFSampleFileFormat.h)

# Private: no public header of this module includes OpenEXR or OpenImageIO.
vtk_module_link(vtkbtf::IO
  PRIVATE
    OpenEXR::OpenEXR
    OpenImageIO::OpenImageIO)

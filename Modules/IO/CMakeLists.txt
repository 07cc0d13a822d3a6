set(classes
  vtkBTFImageFolderReader
  vtkBTFSampleReader
  vtkBTFSampleWriter
  vtkBTFUBO2014Reader)

vtk_module_add_module(vtkbtf::IO
  CLASSES ${classes})

set(classes
  vtkBTFPolyDataMapper
  vtkBTFSoftwareRenderer)

vtk_module_add_module(vtkbtf::RenderingBTF
  CLASSES ${classes})

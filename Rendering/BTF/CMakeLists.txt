set(classes
  vtkBTFSoftwareRenderer)

vtk_module_add_module(vtkbtf::RenderingBTF
  CLASSES ${classes})

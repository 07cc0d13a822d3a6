set(classes
  vtkBTFAngularGrid
  vtkBTFConcentricMap
  vtkBTFSample)

vtk_module_add_module(vtkbtf::Core
  CLASSES ${classes})

set(classes
  vtkBTFAngularGrid
  vtkBTFConcentricMap
  vtkBTFModel
  vtkBTFSample)

vtk_module_add_module(vtkbtf::Core
  CLASSES ${classes})

set(classes
  vtkBTFHeightFieldSource
  vtkBTFParametricQuadricPatch
  vtkBTFSurfaceFrames)

vtk_module_add_module(vtkbtf::Sources
  CLASSES ${classes})

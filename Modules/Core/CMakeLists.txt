set(classes
  vtkBTFAngularGrid
  vtkBTFConcentricMap
  vtkBTFModel
  vtkBTFModelAlgorithm
  vtkBTFSample)

vtk_module_add_module(vtkbtf::Core
  CLASSES ${classes}
  NOWRAP_HEADERS vtkBTFMetrics.h vtkBTFVocabulary.h)

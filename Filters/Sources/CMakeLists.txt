set(classes
  vtkBTFHeightFieldSource
  vtkBTFParametricQuadricPatch
  vtkBTFSurfaceFrames)

# Not wrapped: a C++ helper of the filters that need triangles.
vtk_module_add_module(vtkbtf::Sources
  CLASSES ${classes}
  NOWRAP_CLASSES vtkBTFTriangleSurface)

# Embree for the exact mode's ray casting against the height field's
# triangles (private: no public header includes it).
find_package(embree 3 REQUIRED CONFIG)
vtk_module_link(vtkbtf::Sources
  PRIVATE
    embree)

set(classes
  vtkBTFAtlas
  vtkBTFSplatGeometryMaps
  vtkBTFTransferOrientation)

vtk_module_add_module(vtkbtf::Atlas
  CLASSES ${classes}
  PRIVATE_HEADERS BTFTriangleTree.h)

# CGAL (header-only; its kernels need GMP and MPFR) for the chart
# parameterizations of vtkBTFAtlas (Surface_mesh_parameterization: LSCM and
# ARAP), which solve with Eigen's sparse solvers (CGAL_EIGEN3_ENABLED).
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(CGAL REQUIRED CONFIG)
vtk_module_link(vtkbtf::Atlas
  PRIVATE
    CGAL::CGAL
    Eigen3::Eigen)
vtk_module_definitions(vtkbtf::Atlas
  PRIVATE
    CGAL_EIGEN3_ENABLED)

set(classes
  vtkBTFFactorize
  vtkBTFModelError
  vtkBTFQuantize
  vtkBTFReparameterize)

vtk_module_add_module(vtkbtf::Factorization
  CLASSES ${classes})

# Eigen for the dense algebra, routed to OpenBLAS (multi-threaded GEMM) and
# its LAPACK (dgesdd, dsyevd) for the large products and decompositions.
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(OpenBLAS REQUIRED CONFIG)
vtk_module_link(vtkbtf::Factorization
  PRIVATE
    Eigen3::Eigen
    "${OpenBLAS_LIBRARIES}")
vtk_module_include(vtkbtf::Factorization
  PRIVATE
    "${OpenBLAS_INCLUDE_DIRS}")
vtk_module_definitions(vtkbtf::Factorization
  PRIVATE
    EIGEN_USE_BLAS)

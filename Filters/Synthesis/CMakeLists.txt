set(classes
  vtkBTFCleanSurface
  vtkBTFFilterBank
  vtkBTFOrientationField
  vtkBTFRetile
  vtkBTFSurfaceSynthesis
  vtkBTFTextonAnalysis)

vtk_module_add_module(vtkbtf::Synthesis
  CLASSES ${classes})

# Eigen for the FFTs of the filter bank (its unsupported FFT module, kissfft);
# FLANN (header templates; its library and LZ4 for its serialization) for the
# nearest-texton searches.
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(flann REQUIRED CONFIG)
vtk_module_link(vtkbtf::Synthesis
  PRIVATE
    Eigen3::Eigen
    flann::flann_cpp)

# CGAL (header-only; Epick needs GMP and MPFR) for the surface repairs, the
# isotropic remeshing and the Hausdorff distances of vtkBTFCleanSurface and
# vtkBTFRetile, with TBB (which Debian's VTK brings) for the parallel
# Hausdorff sampling; Eigen's sparse LDL^T for vtkBTFOrientationField.
find_package(CGAL REQUIRED CONFIG)
include(CGAL_TBB_support)
vtk_module_link(vtkbtf::Synthesis
  PRIVATE
    CGAL::CGAL)
if (TARGET CGAL::TBB_support)
  vtk_module_link(vtkbtf::Synthesis
    PRIVATE
      CGAL::TBB_support)
endif ()

set(classes
  vtkBTFFilterBank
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

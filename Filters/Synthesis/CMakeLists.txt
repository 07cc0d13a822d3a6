set(classes
  vtkBTFFilterBank)

vtk_module_add_module(vtkbtf::Synthesis
  CLASSES ${classes})

# Eigen for the FFTs of the filter bank (its unsupported FFT module, kissfft).
find_package(Eigen3 3.3 REQUIRED CONFIG)
vtk_module_link(vtkbtf::Synthesis
  PRIVATE
    Eigen3::Eigen)

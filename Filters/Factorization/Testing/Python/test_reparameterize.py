"""vtkBTFReparameterize from Python: directions given as numpy arrays."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf


def test_light_only_function_is_interpolated_within_the_hull():
    rng = np.random.default_rng(5)
    # 600 random directions up to 70 degrees, plus the pole.
    theta = np.radians(70.0) * np.sqrt(rng.random(600))
    phi = 2 * np.pi * rng.random(600)
    dirs = np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
    dirs = np.vstack([[0.0, 0.0, 1.0], dirs])
    m = len(dirs)
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, 1, 1, m)
    views = numpy_support.numpy_to_vtk(np.tile([0.0, 0.0, 1.0], (m, 1)), deep=True)
    views.SetName("ViewDirections")
    lights = numpy_support.numpy_to_vtk(dirs, deep=True)
    lights.SetName("LightDirections")
    sample.GetFieldData().AddArray(views)
    sample.GetFieldData().AddArray(lights)
    # z = 1 - rho^2 is quadratic in (s, t): linear interpolation over
    # triangles of about 0.05 on a side is within 0.03 of it.
    values = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))
    values[:] = (0.2 + dirs[:, 2:3]) * np.array([1.0, 0.5, 0.25])
    reparameterize = vtkbtf.vtkBTFReparameterize()
    reparameterize.SetInputData(sample)
    reparameterize.SetResolution(4)
    reparameterize.Update()
    output = reparameterize.GetOutput()
    assert vtkbtf.vtkBTFSample.Validate(output) == ""
    assert output.GetDimensions() == (1, 1, 256)
    out = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(output))
    out_lights = numpy_support.vtk_to_numpy(output.GetFieldData().GetArray("LightDirections"))
    inside = out_lights[:, 2] > np.cos(np.radians(55.0))
    expected = (0.2 + out_lights[:, 2:3]) * np.array([1.0, 0.5, 0.25])
    assert inside.sum() > 0
    assert np.abs(out[inside] - expected[inside]).max() < 0.03
    # Every view of the output grid sees the same (view-independent) values.
    grid = vtkbtf.vtkBTFAngularGrid()
    assert grid.ReadFrom(output)
    per_light = out.reshape(16, 16, 3)  # lights x views
    assert np.allclose(per_light, per_light[:, :1, :])

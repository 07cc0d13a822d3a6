"""vtkBTFParametricQuadricPatch from Python: the patch and its source mesh."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource

import vtkbtf


def test_evaluate_point_and_derivatives():
    patch = vtkbtf.vtkBTFParametricQuadricPatch()
    patch.SetA(1.5)
    patch.SetB(0.25)
    assert patch.GetDimension() == 2
    for u, v in [(-1.0, -1.0), (0.3, -0.6), (0.0, 0.0), (1.0, 0.5)]:
        point, derivatives = [0.0] * 3, [0.0] * 9
        patch.Evaluate([u, v, 0.0], point, derivatives)
        assert point == [u, v, 1.5 * u * u + 0.25 * v * v]
        assert np.allclose(derivatives, [1, 0, 3.0 * u, 0, 1, 0.5 * v, 0, 0, 0])


def test_source_normals_and_texture_coordinates():
    patch = vtkbtf.vtkBTFParametricQuadricPatch()
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(patch)
    source.SetUResolution(10)
    source.SetVResolution(7)
    source.GenerateTextureCoordinatesOn()
    source.Update()
    mesh = source.GetOutput()
    points = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData())
    normals = numpy_support.vtk_to_numpy(mesh.GetPointData().GetNormals())
    tcoords = numpy_support.vtk_to_numpy(mesh.GetPointData().GetTCoords())
    a, b = patch.GetA(), patch.GetB()
    assert np.allclose(points[:, 2], a * points[:, 0] ** 2 + b * points[:, 1] ** 2, atol=1e-6)
    expected = np.stack([-2 * a * points[:, 0], -2 * b * points[:, 1], np.ones(len(points))], 1)
    expected /= np.linalg.norm(expected, axis=1, keepdims=True)
    unit = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    assert np.allclose(unit, expected, atol=1e-6)
    assert np.allclose(tcoords[:, 0], (points[:, 0] + 1) / 2, atol=1e-6)
    # Triangles wound with the (upward) normals.
    triangles = numpy_support.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    p0, p1, p2 = (points[triangles[:, k]] for k in range(3))
    assert (np.cross(p1 - p0, p2 - p0)[:, 2] > 0).all()

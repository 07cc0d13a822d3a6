"""vtkBTFRetile and vtkBTFCleanSurface from Python: the quadric patch retiled
to a vertex count, its vertices on z = x^2 / 2 + y^2 / 4, its angles, area
and normals measured with numpy against the field data; bad surfaces fail
with their message."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource

import vtkbtf
from btftesting import run_catching_errors


def arrays(surface):
    points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    triangles = numpy_support.vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return points, triangles


def field(surface, name):
    return numpy_support.vtk_to_numpy(surface.GetFieldData().GetArray(name))


def area(points, triangles):
    p = points[triangles]
    return 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()


@pytest.fixture(scope="module")
def patch():
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(vtkbtf.vtkBTFParametricQuadricPatch())
    source.SetUResolution(48)
    source.SetVResolution(48)
    source.Update()
    return source.GetOutput()


def test_quadric_patch_to_a_vertex_count(patch):
    retile = vtkbtf.vtkBTFRetile()
    retile.SetInputData(patch)
    retile.SetTargetNumberOfVertices(2500)
    retile.Update()
    out = retile.GetOutput()
    points, triangles = arrays(out)
    assert abs(len(points) / 2500 - 1) < 0.05
    assert field(out, "RetileVertexCount")[0] == len(points)
    # On the surface (the input's facets are within 4e-4 of it).
    height = 0.5 * points[:, 0] ** 2 + 0.25 * points[:, 1] ** 2
    assert np.abs(points[:, 2] - height).max() < 4e-4
    # The smallest angle, measured here.
    p = points[triangles]
    angles = []
    for k in range(3):
        a = p[:, (k + 1) % 3] - p[:, k]
        b = p[:, (k + 2) % 3] - p[:, k]
        cosine = np.einsum("ij,ij->i", a, b) / np.linalg.norm(a, axis=1) / np.linalg.norm(b, axis=1)
        angles.append(np.degrees(np.arccos(np.clip(cosine, -1, 1))))
    smallest = np.min(angles)
    assert smallest > 20
    assert field(out, "RetileMinimumAngle")[0] == pytest.approx(smallest, abs=1e-6)
    # The area and the shape.
    input_points, input_triangles = arrays(patch)
    assert area(points, triangles) == pytest.approx(area(input_points, input_triangles), rel=5e-3)
    assert field(out, "RetileHausdorffDistance")[0] < 1e-3
    spread = field(out, "RetileEdgeLengthSpread")
    spread = spread.ravel()
    assert spread.shape == (3,) and spread[1] < 1 < spread[2]
    normals = numpy_support.vtk_to_numpy(out.GetPointData().GetNormals())
    assert np.allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-5)
    assert (normals[:, 2] > 0).all()


def soup(points, triangles):
    surface = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_support.numpy_to_vtk(np.asarray(points, dtype=float), deep=True))
    surface.SetPoints(vtk_points)
    cells = vtkCellArray()
    for t in triangles:
        cells.InsertNextCell(len(t), t)
    surface.SetPolys(cells)
    return surface


@pytest.mark.parametrize("surface, words", [
    (vtkPolyData(), "empty"),
    (soup([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]],
          [[0, 1, 2], [1, 0, 3], [0, 1, 4]]), "1 non-manifold edges"),
    (soup([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]]), "no triangle of nonzero area"),
])
def test_bad_surfaces_fail_with_their_message(surface, words):
    for algorithm in (vtkbtf.vtkBTFCleanSurface(), vtkbtf.vtkBTFRetile(),
                      vtkbtf.vtkBTFOrientationField()):
        algorithm.SetInputData(surface)
        ok, message = run_catching_errors(algorithm)
        assert not ok and words in message, (algorithm.GetClassName(), message)


def test_clean_surface_repairs_are_counted():
    # Two triangles sharing an edge through duplicated points, one flipped,
    # and an unused point.
    surface = soup([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [5, 5, 5]],
                   [[0, 1, 2], [3, 4, 5]])
    clean = vtkbtf.vtkBTFCleanSurface()
    clean.SetInputData(surface)
    clean.Update()
    out = clean.GetOutput()
    assert out.GetNumberOfPoints() == 4 and out.GetNumberOfPolys() == 2
    assert clean.GetNumberOfMergedPoints() == 2
    assert clean.GetNumberOfUnreferencedPoints() == 1
    assert clean.GetNumberOfFlippedTriangles() == 1
    assert field(out, "CleanBorderEdges")[0] == 4
    points, triangles = arrays(out)
    normals = np.cross(points[triangles[:, 1]] - points[triangles[:, 0]],
                       points[triangles[:, 2]] - points[triangles[:, 0]])
    assert (normals[:, 2] > 0).all()

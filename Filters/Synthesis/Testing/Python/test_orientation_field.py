"""vtkBTFOrientationField from Python: on a torus the frames are
orthonormal, the indices sum to the Euler characteristic that numpy counts
(V - E + F = 0) and the smoothness in the field data is the mean transported
angle that numpy measures; on a sphere a 4-direction field has indices in
quarters summing to 2; without relaxation the tangents are the projected
direction."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource, vtkSphereSource

import vtkbtf


def get(array):
    return numpy_support.vtk_to_numpy(array).astype(float)


def run(source, **settings):
    field = vtkbtf.vtkBTFOrientationField()
    field.SetInputConnection(source.GetOutputPort())
    for name, value in settings.items():
        getattr(field, "Set" + name)(value)
    field.Update()
    out = field.GetOutput()
    pd = out.GetPointData()
    triangles = get(out.GetPolys().GetConnectivityArray()).astype(int).reshape(-1, 3)
    return {
        "out": out,
        "points": get(out.GetPoints().GetData()),
        "triangles": triangles,
        "normals": get(pd.GetNormals()),
        "tangents": get(pd.GetTangents()),
        "bitangents": get(pd.GetArray("Bitangents")),
        "indices": get(out.GetCellData().GetArray("SingularityIndex")),
        "value": lambda name: out.GetFieldData().GetArray(name).GetValue(0),
    }


def edges_of(triangles):
    e = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    return np.unique(np.sort(e, axis=1), axis=0)


def transported_angles(f, n):
    """Angle between T_j and T_i turned by the smallest rotation N_i -> N_j."""
    e = edges_of(f["triangles"])
    a, b = f["normals"][e[:, 0]], f["normals"][e[:, 1]]
    t, u = f["tangents"][e[:, 0]], f["tangents"][e[:, 1]]
    axis = np.cross(a, b)
    s = np.linalg.norm(axis, axis=1)
    c = np.einsum("ij,ij->i", a, b)
    axis = axis / np.where(s > 0, s, 1)[:, None]
    angle = np.arctan2(s, c)[:, None]
    moved = (t * np.cos(angle) + np.cross(axis, t) * np.sin(angle)
             + axis * np.einsum("ij,ij->i", axis, t)[:, None] * (1 - np.cos(angle)))
    turn = np.arctan2(np.einsum("ij,ij->i", np.cross(moved, u), b), np.einsum("ij,ij->i", moved, u))
    return np.abs(np.remainder(n * turn + np.pi, 2 * np.pi) - np.pi) / n


@pytest.fixture(scope="module")
def torus():
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(vtkParametricTorus())
    source.SetUResolution(48)
    source.SetVResolution(24)
    return source


@pytest.fixture(scope="module")
def sphere():
    source = vtkSphereSource()
    source.SetThetaResolution(24)
    source.SetPhiResolution(24)
    return source


def test_torus_frames_indices_and_smoothness(torus):
    f = run(torus, Direction=(1.0, 0.3, 0.2))
    n, t, b = f["normals"], f["tangents"], f["bitangents"]
    assert np.allclose(np.linalg.norm(n, axis=1), 1, atol=1e-5)
    assert np.allclose(np.linalg.norm(t, axis=1), 1, atol=1e-5)
    assert np.allclose(np.einsum("ij,ij->i", n, t), 0, atol=1e-5)
    assert np.allclose(b, np.cross(n, t), atol=1e-5)
    chi = len(f["points"]) - len(edges_of(f["triangles"])) + len(f["triangles"])
    assert chi == 0
    assert f["value"]("OrientationIndexSum") == pytest.approx(chi, abs=1e-9)
    assert f["indices"].sum() == pytest.approx(chi, abs=1e-6)
    assert f["value"]("OrientationSingularities") == np.count_nonzero(f["indices"])
    smoothness = np.degrees(transported_angles(f, 1).mean())
    assert f["value"]("OrientationSmoothness") == pytest.approx(smoothness, abs=1e-3)


def test_sphere_cross_field_indices_in_quarters(sphere):
    f = run(sphere, Direction=(0.2, 0.4, 1.0), Symmetry=4)
    assert np.allclose(f["indices"] * 4, np.round(f["indices"] * 4), atol=1e-6)
    assert f["indices"].sum() == pytest.approx(2, abs=1e-6)
    smoothness = np.degrees(transported_angles(f, 4).mean())
    assert f["value"]("OrientationSmoothness") == pytest.approx(smoothness, abs=1e-3)


def test_unrelaxed_field_is_the_projection(sphere):
    direction = np.array([0.2, 0.4, 1.0])
    f = run(sphere, Direction=tuple(direction), Relax=False)
    n = f["normals"]
    projected = direction - np.einsum("ij,j->i", n, direction)[:, None] * n
    length = np.linalg.norm(projected, axis=1)
    keep = length > 1e-3
    expected = projected[keep] / length[keep, None]
    assert np.allclose(f["tangents"][keep], expected, atol=1e-5)
    assert f["value"]("OrientationDeviation") == pytest.approx(0, abs=1e-9)

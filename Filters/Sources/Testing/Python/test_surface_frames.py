"""vtkBTFSurfaceFrames from Python: frames on the quadric, a torus, a sphere."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricEllipsoid, vtkParametricTorus
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource

import vtkbtf


def frames_of(function, tiling=1.0, resolution=24):
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(function)
    source.SetUResolution(resolution)
    source.SetVResolution(resolution)
    source.GenerateTextureCoordinatesOn()
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputConnection(source.GetOutputPort())
    frames.SetTilingFactor(tiling)
    frames.Update()
    source.Update()
    out = frames.GetOutput()
    pd = out.GetPointData()

    def get(array):
        return numpy_support.vtk_to_numpy(array)

    return {
        "points": get(out.GetPoints().GetData()),
        "normals": get(pd.GetNormals()),
        "tangents": get(pd.GetTangents()),
        "bitangents": get(pd.GetArray("Bitangents")),
        "tcoords": get(pd.GetTCoords()),
        "input_tcoords": get(source.GetOutput().GetPointData().GetTCoords()),
    }


def check_orthonormal(f):
    n, t, b = f["normals"], f["tangents"], f["bitangents"]
    assert np.isfinite(n).all() and np.isfinite(t).all() and np.isfinite(b).all()
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-5)
    assert np.allclose(np.linalg.norm(t, axis=1), 1.0, atol=1e-5)
    assert np.allclose(np.einsum("ij,ij->i", n, t), 0.0, atol=1e-5)
    assert np.allclose(np.abs(np.einsum("ij,ij->i", b, np.cross(n, t))), 1.0, atol=1e-5)


def test_quadric_frames():
    patch = vtkbtf.vtkBTFParametricQuadricPatch()
    patch.SetA(0.8)
    patch.SetB(0.4)
    f = frames_of(patch, tiling=2.5, resolution=32)
    check_orthonormal(f)
    p = f["points"]
    expected = np.stack([-1.6 * p[:, 0], -0.8 * p[:, 1], np.ones(len(p))], 1)
    expected /= np.linalg.norm(expected, axis=1, keepdims=True)
    assert np.allclose(f["normals"], expected, atol=1e-6)
    du = np.stack([np.ones(len(p)), np.zeros(len(p)), 1.6 * p[:, 0]], 1)
    du /= np.linalg.norm(du, axis=1, keepdims=True)
    assert np.einsum("ij,ij->i", f["tangents"], du).min() > 0.999
    assert np.allclose(f["tcoords"], 2.5 * f["input_tcoords"])


@pytest.mark.parametrize("function", [vtkParametricTorus, vtkParametricEllipsoid])
def test_closed_surfaces_have_unit_frames(function):
    check_orthonormal(frames_of(function(), tiling=3.0))


def test_progress_during_the_loops_and_abort():
    """Reports after vtkPolyDataTangents and each sixteenth of the triangle,
    frame and tiling loops, never going back, ending at 1; an abort from a
    progress observer leaves an empty output."""
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(vtkbtf.vtkBTFParametricQuadricPatch())
    source.GenerateTextureCoordinatesOn()
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputConnection(source.GetOutputPort())
    values = []
    abort_at = [None]

    def observe(obj, event):
        values.append(obj.GetProgress())
        if abort_at[0] is not None and values[-1] >= abort_at[0]:
            obj.SetAbortExecute(1)

    frames.AddObserver("ProgressEvent", observe)
    frames.Update()
    inner = [v for v in values if 0.0 < v < 1.0]
    assert all(b >= a for a, b in zip(values, values[1:])), values
    assert values[0] == 0.0 and values[-1] == 1.0
    assert len(inner) >= 1 + 3 * 16 - 1, values
    assert frames.GetOutput().GetNumberOfPoints() == source.GetOutput().GetNumberOfPoints()

    values.clear()
    abort_at[0] = 0.6
    frames.Modified()
    frames.Update()
    assert 0.6 <= values[-1] < 1.0
    assert frames.GetOutput().GetNumberOfPoints() == 0

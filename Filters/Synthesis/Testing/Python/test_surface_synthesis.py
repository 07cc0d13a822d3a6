"""vtkBTFSurfaceSynthesis from Python: a 41 x 41 vertex plane (spacing 1)
whose tangents come from vtkPolyDataTangents, the textons and geometry maps
of a 32 x 32, 4^4 weave model through live connections; coherence and
G' = G(s) computed with numpy; a curved mesh (a torus, tangents along its
texture coordinates); an error; an abort."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersCore import vtkPolyDataTangents, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource, vtkPlaneSource

import synthesis_samples
import vtkbtf
from btftesting import run_catching_errors

Synthesis = vtkbtf.vtkBTFSurfaceSynthesis
SIZE = synthesis_samples.SIZE


@pytest.fixture(scope="module")
def pipeline():
    _, factorize, analysis = synthesis_samples.weave(3)
    plane = vtkPlaneSource()
    plane.SetOrigin(0, 0, 0)
    plane.SetPoint1(40, 0, 0)
    plane.SetPoint2(0, 40, 0)
    plane.SetResolution(40, 40)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(plane.GetOutputPort())
    tangents = vtkPolyDataTangents()
    tangents.SetInputConnection(triangles.GetOutputPort())
    synthesis = Synthesis()
    synthesis.SetInputConnection(tangents.GetOutputPort())
    synthesis.SetTextonConnection(analysis.GetOutputPort())
    synthesis.SetModelConnection(factorize.GetOutputPort())
    synthesis.SetScale(1.0)
    synthesis.Update()
    return synthesis, analysis, factorize


def point_array(output, name):
    return numpy_support.vtk_to_numpy(output.GetPointData().GetArray(name))


def test_coherence_and_geometry(pipeline):
    synthesis, analysis, factorize = pipeline
    output = synthesis.GetOutput()
    s = point_array(output, Synthesis.SAMPLE_COORDINATES())
    labels = point_array(output, Synthesis.TEXTON_LABELS())
    g = point_array(output, Synthesis.GEOMETRY_MAPS())
    n = output.GetNumberOfPoints()
    assert s.shape == (n, 2) and labels.shape == (n,) and g.shape == (n, 3 * 3)
    assert np.all((s >= 0) & (s < SIZE))

    sample_labels = point_array(analysis.GetOutput(), "TextonLabels").reshape(SIZE, SIZE)
    nearest = np.floor(s + 0.5).astype(int) % SIZE
    assert np.array_equal(labels, sample_labels[nearest[:, 1], nearest[:, 0]])

    # Coherence over the pairs of grid vertices within 2 of each other.
    xy = numpy_support.vtk_to_numpy(output.GetPoints().GetData())[:, :2]
    d = xy[None, :, :] - xy[:, None, :]
    near = (np.sum(d * d, axis=2) <= 4.0 + 1e-9) & ~np.eye(n, dtype=bool)
    i, j = np.nonzero(near)

    def coherence(coords):
        diff = coords[j] - coords[i] - d[i, j]
        diff -= SIZE * np.round(diff / SIZE)
        return np.mean(np.all(np.abs(diff) <= 0.5, axis=1))

    random = np.random.default_rng(3).uniform(0, SIZE, size=(n, 2))
    ours, theirs = coherence(s), coherence(random)
    print(f"coherence {ours:.3f}, random {theirs:.4f}")
    assert ours > 0.5 and ours > 20 * theirs
    assert abs(ours - output.GetFieldData().GetArray(Synthesis.COHERENCE()).GetValue(0)) < 1e-9

    # G' = bilinear G at s, periodic; component c * N + i.
    model = factorize.GetOutput()
    x0 = np.floor(s).astype(int)
    w = s - x0
    expected = np.zeros_like(g, dtype=np.float64)
    for c in range(3):
        maps = numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).reshape(SIZE, SIZE, -1)

        def at(dx, dy):
            return maps[(x0[:, 1] + dy) % SIZE, (x0[:, 0] + dx) % SIZE, :3]

        expected[:, 3 * c : 3 * c + 3] = (
            ((1 - w[:, 0]) * (1 - w[:, 1]))[:, None] * at(0, 0)
            + (w[:, 0] * (1 - w[:, 1]))[:, None] * at(1, 0)
            + ((1 - w[:, 0]) * w[:, 1])[:, None] * at(0, 1)
            + (w[:, 0] * w[:, 1])[:, None] * at(1, 1)
        )
    assert np.max(np.abs(expected - g)) <= 1e-6 * np.max(np.abs(expected))


def test_torus(pipeline):
    """A curved surface: labels and coordinates consistent, coherent far
    above a random assignment (about 1e-3 on the plane), a hierarchy."""
    synthesis, analysis, factorize = pipeline
    torus = vtkParametricTorus()
    torus.SetRingRadius(1.0)
    torus.SetCrossSectionRadius(0.4)
    surface = vtkParametricFunctionSource()
    surface.SetParametricFunction(torus)
    surface.SetUResolution(120)
    surface.SetVResolution(48)
    surface.SetGenerateTextureCoordinates(True)
    tangents = vtkPolyDataTangents()
    tangents.SetInputConnection(surface.GetOutputPort())
    curved = Synthesis()
    curved.SetInputConnection(tangents.GetOutputPort())
    curved.SetTextonConnection(analysis.GetOutputPort())
    curved.SetModelConnection(factorize.GetOutputPort())
    curved.SetScale(20.0)
    curved.Update()
    output = curved.GetOutput()
    s = point_array(output, Synthesis.SAMPLE_COORDINATES())
    labels = point_array(output, Synthesis.TEXTON_LABELS())
    sample_labels = point_array(analysis.GetOutput(), "TextonLabels").reshape(SIZE, SIZE)
    nearest = np.floor(s + 0.5).astype(int) % SIZE
    assert np.array_equal(labels, sample_labels[nearest[:, 1], nearest[:, 0]])
    fields = output.GetFieldData()
    sizes = numpy_support.vtk_to_numpy(fields.GetArray(Synthesis.LEVEL_SIZES())).ravel()
    coherence = fields.GetArray(Synthesis.COHERENCE()).GetValue(0)
    print(f"torus: levels {sizes}, coherence {coherence:.3f}")
    assert sizes[-1] == output.GetNumberOfPoints() and sizes[0] < sizes[1] < sizes[2]
    assert coherence > 0.4


def test_bad_scale(pipeline):
    synthesis, _, _ = pipeline
    bad = Synthesis()
    bad.SetInputConnection(synthesis.GetInputConnection(0, 0))
    bad.SetInputConnection(1, synthesis.GetInputConnection(1, 0))
    bad.SetInputConnection(2, synthesis.GetInputConnection(2, 0))
    bad.SetScale(-1.0)
    ok, messages = run_catching_errors(bad)
    assert not ok
    assert "Scale -1 must be positive and finite" in messages


def test_abort(pipeline):
    """An abort from a progress observer leaves an empty output."""
    synthesis, _, _ = pipeline
    aborting = Synthesis()
    aborting.SetInputConnection(synthesis.GetInputConnection(0, 0))
    aborting.SetInputConnection(1, synthesis.GetInputConnection(1, 0))
    aborting.SetInputConnection(2, synthesis.GetInputConnection(2, 0))
    progress = []

    def abort_midway(obj, event):
        progress.append(obj.GetProgress())
        if obj.GetProgress() > 0.3:
            obj.SetAbortExecute(1)

    aborting.AddObserver("ProgressEvent", abort_midway)
    aborting.Update()
    assert progress and max(progress) < 1.0
    assert aborting.GetOutput().GetNumberOfPoints() == 0

"""Python access to the Core module: Omega, the grid and the sample checks."""

import math

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf


def test_concentric_map_round_trip():
    for s, t in [(0.5, 0.5), (0.0, 0.0), (1.0, 0.25), (0.3, 0.7), (0.9, 0.9)]:
        d = [0.0, 0.0, 0.0]
        vtkbtf.vtkBTFConcentricMap.SquareToDirection(s, t, d)
        assert math.isclose(sum(c * c for c in d), 1.0, rel_tol=1e-14)
        st = [0.0, 0.0]
        vtkbtf.vtkBTFConcentricMap.XYToSquare(d[0], d[1], st)
        assert st == pytest.approx([s, t], abs=1e-12)


def test_cell_centres_are_equal_area_stratified():
    # Mean of z over equal-area cell centres approximates the hemisphere's
    # mean of cos(theta), which is 1/2.
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetUniformResolution(16)
    z = []
    for k in range(grid.GetNumberOfViews()):
        d = [0.0, 0.0, 0.0]
        grid.GetViewDirection(k, d)
        z.append(d[2])
    # A polar grid would give 2 / pi; midpoint sampling is off by 1 / n^2.
    assert np.mean(z) == pytest.approx(0.5 + 1.0 / 256, abs=1e-9)


def test_sample_arrays_through_numpy():
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, 4, 4, 16)
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetResolution(2, 2, 2, 2)
    grid.StoreIn(sample)
    assert vtkbtf.vtkBTFSample.Validate(sample) == ""
    btf = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))
    assert btf.shape == (4 * 4 * 16, 3)
    views = numpy_support.vtk_to_numpy(sample.GetFieldData().GetArray("ViewDirections"))
    assert np.allclose(np.linalg.norm(views, axis=1), 1.0)
    sample.GetFieldData().RemoveArray("LightDirections")
    assert "LightDirections" in vtkbtf.vtkBTFSample.Validate(sample)


def test_model_evaluates_sum_of_products():
    model = vtkbtf.vtkBTFModel()
    assert model.Allocate(4, 2, 5, 3)
    rng = np.random.default_rng(3)
    g = [rng.standard_normal((8, 3)).astype(np.float32) for _ in range(3)]
    p = [rng.standard_normal((5, 3)).astype(np.float32) for _ in range(3)]
    for c in range(3):
        numpy_support.vtk_to_numpy(model.GetGeometryMaps(c))[:] = g[c]
        numpy_support.vtk_to_numpy(model.GetPAFs(c))[:] = p[c]
    rgb = [0.0, 0.0, 0.0]
    model.Evaluate(3, 1, 4, 2, rgb)
    texel = 3 + 4 * 1
    expected = [float(np.dot(g[c][texel, :2].astype(float), p[c][4, :2].astype(float)))
                for c in range(3)]
    assert rgb == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_interpolation_weights_reproduce_affine_functions():
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetResolution(4, 5, 3, 4)
    n = grid.GetResolution()

    def affine(cell_or_square):
        sv, tv, sl, tl = cell_or_square
        return 0.3 + 1.1 * sv - 0.7 * tv + 0.4 * sl + 2.0 * tl

    values = []
    for k in range(grid.GetNumberOfImages()):
        cell = [0, 0, 0, 0]
        grid.GetImageCell(k, cell)
        values.append(affine([(c + 0.5) / m for c, m in zip(cell, n)]))
    for sv, tv, sl, tl in [(0.5, 0.5, 0.5, 0.5), (0.3, 0.6, 0.4, 0.7), (0.2, 0.2, 0.3, 0.8)]:
        v = [0.0] * 3
        l = [0.0] * 3
        vtkbtf.vtkBTFConcentricMap.SquareToDirection(sv, tv, v)
        vtkbtf.vtkBTFConcentricMap.SquareToDirection(sl, tl, l)
        ids = [0] * 16
        w = [0.0] * 16
        count = grid.GetInterpolationWeights(v, l, True, ids, w)
        assert sum(w[:count]) == pytest.approx(1.0)
        assert sum(wi * values[i] for i, wi in zip(ids[:count], w[:count])) == pytest.approx(
            affine([sv, tv, sl, tl]), abs=1e-12)
        count = grid.GetInterpolationWeights(v, l, False, ids, w)
        assert count == 1 and w[0] == 1.0

"""The numpy helpers of vtkbtf.arrays against the raw VTK arrays (tuple and
component by index), against vtkBTFModel::Evaluate and against
vtkBTFModelError."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf

# A grid whose four resolutions differ, so that a swapped axis shows.
GRID = (2, 3, 4, 5)  # (n_sv, n_tv, n_sl, n_tl)
WIDTH, HEIGHT, TERMS = 5, 3, 4


def grid():
    g = vtkbtf.vtkBTFAngularGrid()
    g.SetResolution(*GRID)
    return g


def random_model(seed=0):
    model = vtkbtf.vtkBTFModel()
    assert model.Allocate(WIDTH, HEIGHT, grid().GetNumberOfImages(), TERMS, 3)
    rng = np.random.default_rng(seed)
    for c in range(3):
        for array in (model.GetGeometryMaps(c), model.GetPAFs(c)):
            numpy_support.vtk_to_numpy(array)[:] = rng.standard_normal(
                (array.GetNumberOfTuples(), TERMS)).astype(np.float32)
        for value in (9.0, 4.0, 2.0, 1.0, 0.5):
            model.GetSpectrum(c).InsertNextValue(value * (c + 1))
    grid().StoreIn(model)
    return model


def test_geometry_maps_index_the_raw_arrays():
    model = random_model()
    maps = vtkbtf.geometry_maps(model)
    assert maps.shape == (3, HEIGHT, WIDTH, TERMS) and maps.dtype == np.float32
    for c in range(3):
        raw = model.GetGeometryMaps(c)
        for y in range(HEIGHT):
            for x in range(WIDTH):
                for i in range(TERMS):
                    assert maps[c, y, x, i] == raw.GetComponent(x + WIDTH * y, i)


def test_pafs_index_the_raw_arrays_in_grid_order():
    model = random_model()
    pafs = vtkbtf.pafs(model)
    n_sv, n_tv, n_sl, n_tl = GRID
    assert pafs.shape == (3, n_tl, n_sl, n_tv, n_sv, TERMS)
    g = grid()
    for c in range(3):
        raw = model.GetPAFs(c)
        for itl in range(n_tl):
            for isl in range(n_sl):
                for itv in range(n_tv):
                    for isv in range(n_sv):
                        k = g.GetImageIndex(isv, itv, isl, itl)
                        for i in range(TERMS):
                            assert pafs[c, itl, isl, itv, isv, i] == raw.GetComponent(k, i)
    flat = vtkbtf.pafs(model, flat=True)
    assert flat.shape == (3, g.GetNumberOfImages(), TERMS)
    assert np.array_equal(flat.reshape(pafs.shape), pafs)


def test_helpers_agree_with_evaluate():
    model = random_model(seed=3)
    maps, pafs = vtkbtf.geometry_maps(model), vtkbtf.pafs(model)
    g = grid()
    cell = [0, 0, 0, 0]
    rgb = [0.0, 0.0, 0.0]
    for terms in (1, TERMS):
        values = vtkbtf.reconstruct(model, terms)
        assert values.shape == (3, g.GetNumberOfImages(), HEIGHT, WIDTH)
        for k in range(g.GetNumberOfImages()):
            g.GetImageCell(k, cell)
            isv, itv, isl, itl = cell
            for y in range(HEIGHT):
                for x in range(WIDTH):
                    model.Evaluate(x, y, k, terms, rgb)
                    # The paper's eq. 5 from the two helpers, per channel.
                    by_hand = [float(np.dot(maps[c, y, x, :terms].astype(np.float64),
                                            pafs[c, itl, isl, itv, isv, :terms]))
                               for c in range(3)]
                    assert np.allclose(rgb, by_hand, rtol=1e-12, atol=1e-12)
                    assert np.allclose(rgb, values[:, k, y, x], rtol=1e-12, atol=1e-12)


def test_spectra_and_grid():
    model = random_model()
    spectra = vtkbtf.spectra(model)
    assert [list(s) for s in spectra] == [[v * (c + 1) for v in (9.0, 4.0, 2.0, 1.0, 0.5)]
                                         for c in range(3)]
    assert vtkbtf.grid_resolution(model) == GRID
    model.GetFieldData().RemoveArray("AngularGrid")
    assert vtkbtf.grid_resolution(model) is None
    with pytest.raises(ValueError, match="flat=True"):
        vtkbtf.pafs(model)
    assert vtkbtf.pafs(model, flat=True).shape == (3, grid().GetNumberOfImages(), TERMS)
    with pytest.raises(ValueError, match="empty"):
        vtkbtf.geometry_maps(vtkbtf.vtkBTFModel())


def height_field_sample():
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToBean()
    source.SetTextureSize(6, 4)
    source.SetAngularResolution(*GRID)
    source.SetRaysPerTexel(1)
    source.Update()
    sample = vtkImageData()
    sample.DeepCopy(source.GetOutput())
    return sample


def test_sample_array_and_directions():
    sample = height_field_sample()
    values = vtkbtf.sample_array(sample)
    m = grid().GetNumberOfImages()
    assert values.shape == (m, 4, 6, 3)
    btf = sample.GetPointData().GetArray("BTF")
    for k in (0, 7, m - 1):
        for y in range(4):
            for x in range(6):
                assert tuple(values[k, y, x]) == btf.GetTuple3(x + 6 * y + 24 * k)
    # A view: writing through it changes the sample.
    values[2, 1, 3] = (5.0, 6.0, 7.0)
    assert btf.GetTuple3(3 + 6 * 1 + 24 * 2) == (5.0, 6.0, 7.0)
    views, lights = vtkbtf.directions(sample)
    g = grid()
    v, l = [0.0] * 3, [0.0] * 3
    for k in range(m):
        g.GetViewDirection(k, v)
        g.GetLightDirection(k, l)
        assert np.allclose(views[k], v, atol=1e-12) and np.allclose(lights[k], l, atol=1e-12)


def test_reconstruction_error_matches_the_model_error_filter():
    sample = height_field_sample()
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    factorize.SetMethodToExact()
    factorize.SetNumberOfTerms(3)
    factorize.Update()
    model = factorize.GetOutput()
    reference = vtkbtf.sample_array(sample).astype(np.float64).transpose(3, 0, 1, 2)
    difference = reference - vtkbtf.reconstruct(model)
    relative = np.linalg.norm(difference) / np.linalg.norm(reference)
    error = vtkbtf.vtkBTFModelError()
    assert error.Compute(sample, model, 3)
    assert relative == pytest.approx(error.GetRelativeError(), rel=1e-6)
    assert 0.0 < relative < 1.0

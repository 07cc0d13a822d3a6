"""vtkBTFFactorize from Python: a sample built with numpy, its spectrum and
reconstruction compared with numpy's own SVD."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf


def make_sample(values, grid):
    """values: (M, Y, X, 3) array on the given angular grid."""
    m, y, x, _ = values.shape
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, x, y, m)
    angular = vtkbtf.vtkBTFAngularGrid()
    angular.SetResolution(*grid)
    angular.StoreIn(sample)
    numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))[:] = values.reshape(-1, 3)
    return sample


@pytest.mark.parametrize("method", ["Exact", "Gram", "Randomized"])
def test_spectrum_matches_numpy(method):
    rng = np.random.default_rng(7)
    values = rng.random((16, 5, 6, 3)).astype(np.float32)
    sample = make_sample(values, (2, 2, 2, 2))
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    getattr(factorize, "SetMethodTo" + method)()
    factorize.SetNumberOfTerms(4)
    factorize.SetOversampling(12)
    factorize.Update()
    model = factorize.GetOutput()
    assert model.GetNumberOfTerms() == 4
    for c in range(3):
        a = values[..., c].reshape(16, 30).T.astype(np.float64)  # texels x images
        expected = np.linalg.svd(a, compute_uv=False)
        spectrum = numpy_support.vtk_to_numpy(model.GetSpectrum(c))
        assert spectrum[:4] == pytest.approx(expected[:4], rel=1e-5)
        g = numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).astype(np.float64)
        p = numpy_support.vtk_to_numpy(model.GetPAFs(c)).astype(np.float64)
        u, s, vt = np.linalg.svd(a)
        best = (u[:, :4] * s[:4]) @ vt[:4]
        assert np.abs(g @ p.T - best).max() < 1e-4 * np.abs(a).max()


def test_quantize_modes_order_their_errors():
    rng = np.random.default_rng(11)
    sample = make_sample(rng.random((16, 4, 4, 3)).astype(np.float32), (2, 2, 2, 2))
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    factorize.SetNumberOfTerms(5)
    quantize = vtkbtf.vtkBTFQuantize()
    quantize.SetInputConnection(factorize.GetOutputPort())
    errors = []
    for mode in ("Float32", "Float16", "Int8"):
        getattr(quantize, "SetQuantizationTo" + mode)()
        quantize.Update()
        errors.append(quantize.GetAddedRMSE())
        g = numpy_support.vtk_to_numpy(quantize.GetOutput().GetGeometryMaps(0))
        if mode == "Float16":
            assert np.array_equal(g, g.astype(np.float16).astype(np.float32))
        if mode == "Int8":
            scales = numpy_support.vtk_to_numpy(quantize.GetOutput().GetGeometryScales(0))
            levels = g / scales
            assert np.allclose(levels, np.round(levels), atol=1e-3)
            assert np.abs(levels).max() <= 127.0 + 1e-3
    assert errors[0] == 0.0 < errors[1] < errors[2]


@pytest.mark.parametrize("mode", ["PerChannel", "Decorrelated"])
def test_model_error_matches_numpy(mode):
    rng = np.random.default_rng(2)
    values = (rng.random((16, 4, 8, 3)) * np.array([1.0, 0.6, 0.3])).astype(np.float32)
    sample = make_sample(values, (2, 2, 2, 2))
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    getattr(factorize, "SetColorModeTo" + mode)()
    factorize.SetNumberOfTerms(6)
    factorize.Update()
    model = factorize.GetOutput()
    error = vtkbtf.vtkBTFModelError()
    for terms in (1, 3, 6):
        assert error.Compute(sample, model, terms)
        rgb = [0.0] * 3
        reconstruction = np.zeros_like(values, dtype=np.float64)
        for k in range(16):
            for y in range(4):
                for x in range(8):
                    model.Evaluate(x, y, k, terms, rgb)
                    reconstruction[k, y, x] = rgb
        difference = reconstruction - values
        rmse = np.sqrt(np.mean(difference ** 2))
        assert error.GetRMSE() == pytest.approx(rmse, rel=1e-5)
        assert error.GetRelativeError() == pytest.approx(
            np.linalg.norm(difference) / np.linalg.norm(values), rel=1e-5)
    # With an exact SVD, the squared error is the tail of the spectra.
    factorize.SetMethodToExact()
    factorize.SetNumberOfTerms(3)
    factorize.Update()
    model = factorize.GetOutput()
    assert error.Compute(sample, model, 3)
    tail = sum(float(np.sum(numpy_support.vtk_to_numpy(model.GetSpectrum(c))[3:] ** 2))
               for c in range(3))
    assert error.GetRMSE() ** 2 * values.size == pytest.approx(tail, rel=1e-4)

"""vtkBTFTextonAnalysis from Python: K-means of planted clusters through
ClusterPoints; on a 32 x 32, 4^4 height-field model, the outputs against
appearance vectors that numpy computes itself (the kernels from
vtkBTFFilterBank.GetKernel, wrapped onto the texture and convolved with
numpy's FFT); the sample's image selection; determinism; an error;
an abort."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray

import vtkbtf
from btftesting import run_catching_errors

Analysis = vtkbtf.vtkBTFTextonAnalysis


def field(output, name):
    return numpy_support.vtk_to_numpy(output.GetFieldData().GetArray(name))


def labels_of(output):
    return numpy_support.vtk_to_numpy(output.GetPointData().GetArray(Analysis.TEXTON_LABELS()))


@pytest.fixture(scope="module")
def pipeline():
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToWeave()
    source.SetTextureSize(32, 32)
    source.SetAngularResolution(4, 4, 4, 4)
    source.SetRaysPerTexel(1)
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    factorize.SetNumberOfTerms(8)
    factorize.Update()
    return source, factorize


def numpy_appearance_vectors(model, terms):
    """(texels, 48 * channels * terms) responses, image c * terms + i."""
    w, h = model.GetWidth(), model.GetHeight()
    spectra = []
    for f in range(48):
        taps = vtkDoubleArray()
        assert vtkbtf.vtkBTFFilterBank.GetKernel(f, taps)
        k = numpy_support.vtk_to_numpy(taps).reshape(49, 49)  # [j, i]: offset (i - 24, j - 24)
        wrapped = np.zeros((h, w))
        for j in range(49):
            for i in range(49):
                wrapped[(j - 24) % h, (i - 24) % w] += k[j, i]
        spectra.append(np.fft.fft2(wrapped))
    columns = []
    for c in range(model.GetNumberOfChannels()):
        g = numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).reshape(h, w, -1)
        for i in range(terms):
            image = np.fft.fft2(g[:, :, i].astype(np.float64))
            columns.extend(np.real(np.fft.ifft2(image * s)).ravel() for s in spectra)
    return np.stack(columns, axis=1)


def test_planted_clusters():
    rng = np.random.default_rng(5)
    planted = rng.uniform(-5, 5, (4, 7))
    truth = np.arange(400) % 4
    points = planted[truth] + rng.uniform(-0.05, 0.05, (400, 7))
    array = numpy_support.numpy_to_vtk(points.astype(np.float32), deep=True)
    analysis = Analysis()
    analysis.SetNumberOfTextons(4)
    analysis.SetSearchMethodToLinear()
    labels, centers = vtkIntArray(), vtkDoubleArray()
    assert analysis.ClusterPoints(array, labels, centers) >= 1
    assert analysis.GetConverged()
    labels = numpy_support.vtk_to_numpy(labels)
    centers = numpy_support.vtk_to_numpy(centers)
    # One label per planted cluster, and the centres are the means.
    mapping = {t: labels[truth == t][0] for t in range(4)}
    assert len(set(mapping.values())) == 4
    for t in range(4):
        assert np.all(labels[truth == t] == mapping[t])
        mean = points[truth == t].astype(np.float32).astype(np.float64).mean(axis=0)
        np.testing.assert_allclose(centers[mapping[t]], mean, atol=1e-6)


def test_model_against_numpy(pipeline):
    _, factorize = pipeline
    model = factorize.GetOutput()
    analysis = Analysis()
    analysis.SetInputConnection(factorize.GetOutputPort())
    analysis.SetNumberOfTextons(16)
    analysis.SetSearchMethodToLinear()
    analysis.Update()
    output = analysis.GetOutput()
    assert output.GetDimensions() == (32, 32, 1)
    labels = labels_of(output)
    centers = field(output, Analysis.TEXTON_CENTERS())
    dots = field(output, Analysis.TEXTON_DOT_PRODUCTS())
    counts = field(output, Analysis.TEXTON_COUNTS())
    v = numpy_appearance_vectors(model, 8)
    assert centers.shape == (16, v.shape[1])
    assert np.array_equal(np.bincount(labels, minlength=16), counts)
    # Exact search: every label is the nearest centre (up to rounding).
    d2 = ((v[:, None, :] - centers[None, :, :]) ** 2).sum(axis=2)
    own = d2[np.arange(len(labels)), labels]
    assert np.all(own <= d2.min(axis=1) * (1 + 1e-5) + 1e-12)
    scale = np.abs(v).max()
    if field(output, Analysis.KMEANS_CONVERGED())[0] == 1:
        for j in range(16):
            np.testing.assert_allclose(centers[j], v[labels == j].mean(axis=0), atol=1e-5 * scale)
    np.testing.assert_allclose(field(output, Analysis.QUANTIZATION_ERROR())[0], own.mean(), rtol=1e-4)
    spread = ((v - v.mean(axis=0)) ** 2).sum(axis=1).sum()
    np.testing.assert_allclose(field(output, Analysis.RELATIVE_QUANTIZATION_ERROR())[0],
                               own.sum() / spread, rtol=1e-4)
    np.testing.assert_allclose(dots, centers @ centers.T, rtol=1e-12, atol=1e-12 * np.abs(dots).max())
    assert np.array_equal(dots, dots.T)
    # The bounds settle most assignments (the labels above are still exact).
    assert 0.0 < field(output, Analysis.KMEANS_SEARCH_SHARE())[0] < 0.5


def test_sample_selection_and_determinism(pipeline):
    source, _ = pipeline
    results = []
    for _ in range(2):
        analysis = Analysis()
        analysis.SetInputConnection(source.GetOutputPort())
        analysis.SetNumberOfTextons(8)
        analysis.SetNumberOfSelectedImages(6)
        analysis.Update()
        output = analysis.GetOutput()
        results.append((labels_of(output).copy(), field(output, Analysis.TEXTON_CENTERS()).copy(),
                        field(output, Analysis.SELECTED_IMAGES()).copy()))
        assert field(output, Analysis.TEXTON_CENTERS()).shape == (8, 6 * 3 * 48)
    selected = results[0][2]
    assert len(set(selected)) == 6
    sample = source.GetOutput()
    views = numpy_support.vtk_to_numpy(sample.GetFieldData().GetArray("ViewDirections"))
    lights = numpy_support.vtk_to_numpy(sample.GetFieldData().GetArray("LightDirections"))
    assert selected[0] == np.argmax(views[:, 2] + lights[:, 2])
    for a, b in zip(results[0], results[1]):
        assert a.tobytes() == b.tobytes()


def test_too_many_textons(pipeline):
    _, factorize = pipeline
    analysis = Analysis()
    analysis.SetInputConnection(factorize.GetOutputPort())
    analysis.SetNumberOfTextons(5000)
    ok, messages = run_catching_errors(analysis)
    assert not ok
    assert "exceeds the number of texels (1024)" in messages


def test_abort(pipeline):
    """An abort from a progress observer leaves an empty output."""
    _, factorize = pipeline
    analysis = Analysis()
    analysis.SetInputConnection(factorize.GetOutputPort())
    analysis.SetNumberOfTextons(16)
    progress = []

    def abort_in_kmeans(obj, event):
        progress.append(obj.GetProgress())
        if obj.GetProgress() > 0.3:
            obj.SetAbortExecute(1)

    analysis.AddObserver("ProgressEvent", abort_in_kmeans)
    analysis.Update()
    assert progress and max(progress) < 1.0
    assert analysis.GetOutput().GetPointData().GetArray(Analysis.TEXTON_LABELS()) is None

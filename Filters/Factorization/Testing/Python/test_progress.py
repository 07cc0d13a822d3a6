"""Progress of vtkBTFFactorize and vtkBTFQuantize: reports arrive during the
work (between the executive's 0 and 1), never go back, end at 1, and as
many as the method's steps; an abort from a progress observer stops the
execution with an empty model and no error."""

import pytest

import vtkbtf


def record(algorithm, abort_at=None):
    """The progress values the algorithm reports; sets AbortExecute once a
    value reaches abort_at."""
    values = []

    def observe(obj, event):
        values.append(obj.GetProgress())
        if abort_at is not None and values[-1] >= abort_at:
            obj.SetAbortExecute(1)

    algorithm.AddObserver("ProgressEvent", observe)
    return values


def check_progress(values, at_least):
    inner = [v for v in values if 0.0 < v < 1.0]
    assert all(b >= a for a, b in zip(values, values[1:])), values
    assert values[0] == 0.0 and values[-1] == 1.0, values
    assert len(inner) >= at_least, values
    return inner


@pytest.fixture(scope="module")
def source():
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToWeave()
    source.SetTextureSize(32, 32)
    source.SetAngularResolution(4, 4, 4, 4)  # 256 images
    source.SetRaysPerTexel(1)
    source.Update()
    return source


def make_factorize(source, method):
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    getattr(factorize, "SetMethodTo" + method)()
    factorize.SetNumberOfTerms(8)
    factorize.SetBlockSize(64)
    return factorize


@pytest.mark.parametrize("method", ["Exact", "Gram", "Randomized"])
def test_factorize_reports_during_the_work(source, method):
    factorize = make_factorize(source, method)
    values = record(factorize)
    factorize.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 8
    if method == "Randomized":
        # One report per block of 64 images in each of the 2 + 2 * 3 passes
        # over the sample, the last one at 1.
        inner = check_progress(values, 8 * 4 - 1)
        assert len(inner) == 8 * 4 - 1
        assert inner == pytest.approx([k / 32 for k in range(1, 32)])
    elif method == "Gram":
        # Per channel: the copy, 8 blocks of texels, the decomposition, G.
        check_progress(values, 3 * 11 - 1)
    else:
        # Per channel: the copy and the SVD.
        check_progress(values, 3 * 2 - 1)


@pytest.mark.parametrize("method", ["Exact", "Randomized"])
def test_factorize_abort_leaves_an_empty_model(source, method):
    factorize = make_factorize(source, method)
    values = record(factorize, abort_at=0.3)
    errors = []
    factorize.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    factorize.Update()
    assert factorize.GetOutput().GetNumberOfChannels() == 0
    assert 0.3 <= values[-1] < 1.0
    assert not errors


@pytest.mark.parametrize("quantization", ["Float32", "Float16", "Int8"])
def test_quantize_reports_per_term_and_rows(source, quantization):
    factorize = make_factorize(source, "Exact")
    quantize = vtkbtf.vtkBTFQuantize()
    quantize.SetInputConnection(factorize.GetOutputPort())
    getattr(quantize, "SetQuantizationTo" + quantization)()
    factorize.Update()
    values = record(quantize)
    quantize.Update()
    # Per channel: each of the 8 terms and 8 + 8 blocks of rows (texels,
    # images) of the error's Gram matrices; the last one at 1.
    inner = check_progress(values, 3 * (8 + 16) - 1)
    assert len(inner) == 3 * (8 + 16) - 1

    aborted = vtkbtf.vtkBTFQuantize()
    aborted.SetInputConnection(factorize.GetOutputPort())
    values = record(aborted, abort_at=0.5)
    aborted.Update()
    assert aborted.GetOutput().GetNumberOfChannels() == 0
    assert 0.5 <= values[-1] < 1.0

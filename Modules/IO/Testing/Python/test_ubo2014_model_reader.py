"""vtkBTFUBO2014ModelReader: the model read without decoding evaluates to
the sample that vtkBTFUBO2014Reader decodes, for RGB and log-YUV files with
and without the light cosine."""

import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))
from test_ubo2014_reader import (  # noqa: E402
    HEIGHT, IMAGES, WIDTH, dfmf, factors, folder, fmf1, read)

import vtkbtf  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402

assert folder  # the fixture, imported for the tests below


def model_matches_decoded(path, terms):
    ok, messages, reader = read(path, 0)
    assert ok, messages
    decoded = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(reader.GetOutput(0)))
    decoded = decoded.reshape(IMAGES, HEIGHT, WIDTH, 3)
    model_reader = vtkbtf.vtkBTFUBO2014ModelReader()
    model_reader.SetFileName(str(path))
    model_reader.Update()
    model = model_reader.GetOutput()
    assert model.GetNumberOfTerms() == terms
    assert model.GetNumberOfImages() == IMAGES
    rgb = [0.0, 0.0, 0.0]
    worst = 0.0
    for k in range(IMAGES):
        for y in range(HEIGHT):
            for x in range(WIDTH):
                model.Evaluate(x, y, k, terms, rgb)
                worst = max(worst, float(np.abs(np.array(rgb) - decoded[k, y, x]).max()))
    return worst, model


@pytest.mark.parametrize("color_model,cosine", [(0, 1), (0, 0), (11, 1), (11, 0)])
def test_model_evaluates_to_the_decoded_sample(folder, color_model, cosine):
    rng = np.random.default_rng(21)
    scale = 0.05 if color_model == 11 else 1.0
    blocks = [("f4",) + factors(rng, np.float32, IMAGES, 3 + c, scale) for c in range(3)]
    path = folder / f"model_{color_model}_{cosine}.btf"
    path.write_bytes(dfmf(blocks, color_model=color_model, cosine=cosine))
    worst, model = model_matches_decoded(path, 5)
    assert worst < 1e-5
    assert model.GetLightCosineFactor() == (cosine == 0)
    expected_model = model.LogYUV if color_model == 11 else model.RGB
    assert model.GetColorModel() == expected_model


def test_fmf_dynamic_range_is_log_rgb(folder):
    rng = np.random.default_rng(4)
    s, u, sv = factors(rng, np.float32, 3 * IMAGES, 4, 0.05)
    path = folder / "model_fmf.btf"
    path.write_bytes(fmf1("f4", s, u, sv, dynamic_range=1))
    worst, model = model_matches_decoded(path, 4)
    assert worst < 1e-5
    assert model.GetColorModel() == model.LogRGB


def test_missing_file_is_an_error():
    model_reader = vtkbtf.vtkBTFUBO2014ModelReader()
    model_reader.SetFileName("/nonexistent/file.btf")
    messages = []
    model_reader.AddObserver("ErrorEvent", lambda obj, event: messages.append(event))
    model_reader.GetExecutive().AddObserver("ErrorEvent", lambda obj, event: None)
    assert model_reader.GetExecutive().Update() == 0
    assert messages
    assert model_reader.GetOutput().GetNumberOfTerms() == 0

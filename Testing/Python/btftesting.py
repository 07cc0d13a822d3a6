"""What the Python tests share, loaded into every pytest run under ctest
as a plugin (`-p btftesting`, see vtkbtf_add_python_tests) and importable
from the tests:

- `run_catching_errors(algorithm)`: update it with its errors (and its
  executive's) caught instead of printed;
- `small_factorization(pattern, terms)`: the small ray-traced sample the
  tests factorize (32 x 32 texels on a 4^4 grid, one ray per texel);
- the `read_png` fixture: a PNG as an (H, W, C) uint8 array, row 0 at the
  bottom."""

import pytest
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING
from vtkmodules.vtkIOImage import vtkPNGReader

import vtkbtf


def run_catching_errors(algorithm):
    """(ok, messages): whether the executive's update succeeded, and the
    text of every error it or the algorithm reported."""
    messages = []

    @calldata_type(VTK_STRING)
    def catch(caller, event, message):
        messages.append(message)

    tags = [(algorithm, algorithm.AddObserver("ErrorEvent", catch)),
            (algorithm.GetExecutive(), algorithm.GetExecutive().AddObserver("ErrorEvent", catch))]
    try:
        ok = algorithm.GetExecutive().Update()
    finally:
        for observed, tag in tags:
            observed.RemoveObserver(tag)
    return ok, "".join(messages)


def small_factorization(pattern="Hole", terms=8, size=32, exact=True):
    """vtkBTFFactorize (not yet updated) of a built-in pattern's sample of
    size x size texels on a 4^4 grid, one ray per texel; exact selects the
    exact SVD, else the factorization's default method."""
    source = vtkbtf.vtkBTFHeightFieldSource()
    getattr(source, f"SetPatternTo{pattern}")()
    source.SetTextureSize(size, size)
    source.SetAngularResolution(4, 4, 4, 4)
    source.SetRaysPerTexel(1)
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    if exact:
        factorize.SetMethodToExact()
    factorize.SetNumberOfTerms(terms)
    return factorize


def png_pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)


@pytest.fixture
def read_png():
    return png_pixels

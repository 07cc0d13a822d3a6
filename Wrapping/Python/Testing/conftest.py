"""What the command-line tests share: `read_png`, a PNG as an (H, W, C)
uint8 array, row 0 at the bottom."""

import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGReader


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

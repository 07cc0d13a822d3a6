"""Copy the main job's pictures into docs/images at a size fit for the
README: /usr/bin/python3 docs/make_pictures.py [MAIN_JOB_OUTPUT]
(default build/main, written by scripts/main.sh)."""

import os
import sys

from vtkmodules.vtkImagingCore import vtkImageResize
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

# picture: width in the docs, in pixels
PICTURES = {
    "hole_sheet.png": 360,
    "hole_factors.png": 400,
    "hole_renderings.png": 600,
    "real_time_lights.png": 330,
    "real_time_progressive_weave.png": 480,
}


def shrink(source, target, width):
    reader = vtkPNGReader()
    reader.SetFileName(source)
    reader.Update()
    x, y, _ = reader.GetOutput().GetDimensions()
    resize = vtkImageResize()
    resize.SetInputConnection(reader.GetOutputPort())
    resize.SetOutputDimensions(width, round(y * width / x), 1)
    resize.InterpolateOn()
    writer = vtkPNGWriter()
    writer.SetInputConnection(resize.GetOutputPort())
    writer.SetFileName(target)
    writer.Write()


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    source = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "build", "main")
    for name, width in PICTURES.items():
        shrink(os.path.join(source, name), os.path.join(here, "images", name), width)
        print(os.path.join("docs", "images", name))


if __name__ == "__main__":
    main()

"""Real-time renderings with vtkBTFPolyDataMapper for the main job: BTF
models on the tiled quadric patch and on a torus under several lights, and
a progressive strip (paper Figs. 13-17)."""

import math

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factories)

import vtkbtf
from vtkbtf import evaluation

# Light directions (toward the light) of the figures: from the upper left,
# from the front right, and low from the side.
LIGHTS = ((-0.6, 0.5, 1.0), (0.7, -0.6, 0.8), (1.0, 0.15, 0.3))

# Terms of the progressive strip (paper Fig. 13).
PROGRESSIVE_TERMS = (1, 2, 5, 10)


def torus(tiling=(8.0, 4.0), resolution=96):
    """A torus with BTF frames; the BTF repeats tiling[0] times around the
    ring and tiling[1] times around the tube."""
    function = vtkParametricTorus()
    function.SetRingRadius(1.0)
    function.SetCrossSectionRadius(0.4)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(function)
    source.SetUResolution(resolution)
    source.SetVResolution(resolution // 2)
    source.GenerateTextureCoordinatesOn()
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputConnection(source.GetOutputPort())
    frames.SetTilingFactor(1.0)
    frames.Update()
    surface = frames.GetOutput()
    tcoords = numpy_support.vtk_to_numpy(surface.GetPointData().GetTCoords())
    tcoords[:, 0] *= tiling[0]
    tcoords[:, 1] *= tiling[1]
    surface.GetPointData().GetTCoords().Modified()
    return surface


SURFACES = {
    # name: (surface factory, camera position, focal point)
    "patch": (lambda: evaluation.quadric_patch(tiling=2.0), (0.9, -3.6, 4.2), (0.0, 0.0, 0.25)),
    "torus": (torus, (0.0, -3.4, 2.6), (0.0, 0.0, 0.0)),
}


def render(model, surface, eye, focal, light_direction, terms, size=300, exposure=3.0):
    """One frame: (size, size, 3) uint8 sRGB, row 0 at the bottom."""
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.SetModelData(model)
    mapper.SetNumberOfTerms(terms)
    mapper.SetExposure(exposure)
    mapper.SetEncodeSRGB(True)
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AutomaticLightCreationOff()
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(*light_direction)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    renderer.AddLight(light)
    renderer.AddActor(actor)
    renderer.SetBackground(0.12, 0.12, 0.15)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*eye)
    camera.SetFocalPoint(*focal)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.SetViewAngle(30.0)
    renderer.ResetCameraClippingRange()
    window = evaluation.new_window()
    window.SetSize(size, size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    window.Render()
    pixels = vtkUnsignedCharArray()
    window.GetPixelData(0, 0, size - 1, size - 1, 0, pixels, 0)
    image = numpy_support.vtk_to_numpy(pixels).reshape(size, size, 3).copy()
    window.Finalize()
    return image


def light_sheet(models, terms=12, size=300):
    """Rows: (pattern, surface); columns: the three lights."""
    rows = []
    for pattern, model in models.items():
        for name, (make, eye, focal) in SURFACES.items():
            surface = make()
            rows.append([render(model, surface, eye, focal, light, terms, size) for light in LIGHTS])
    return rows


def progressive_strip(model, surface_name="torus", counts=PROGRESSIVE_TERMS, size=300):
    """The same frame with each of `counts` terms (paper Fig. 13)."""
    make, eye, focal = SURFACES[surface_name]
    surface = make()
    return [render(model, surface, eye, focal, LIGHTS[0], n, size) for n in counts]

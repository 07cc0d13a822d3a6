"""Measuring BTF models: truncation, residuals, software renderings of the
tiled quadric patch and their PSNR. Shared by the main job and the
benchmarks."""

import math

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight, vtkLightCollection

import vtkbtf

# Camera and light settings for renderings of the patch, in the patch's
# frame (z up): (name, camera position, light direction toward the light).
# The third is grazing: the light 86 degrees from the patch's normal.
SETTINGS = (
    ("overhead", (0.3, -0.5, 3.0), (0.4, 0.3, 1.0)),
    ("oblique", (2.2, -1.6, 1.8), (-0.8, 0.6, 0.9)),
    ("grazing", (0.4, -2.6, 1.6), (math.sin(math.radians(86.0)), 0.0, math.cos(math.radians(86.0)))),
)


def quadric_patch(tiling=2.0, resolution=64):
    """The tiled quadric patch z = 0.5 x^2 + 0.25 y^2 with frames."""
    patch = vtkbtf.vtkBTFParametricQuadricPatch()
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(patch)
    source.SetUResolution(resolution)
    source.SetVResolution(resolution)
    source.GenerateTextureCoordinatesOn()
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputConnection(source.GetOutputPort())
    frames.SetTilingFactor(tiling)
    frames.Update()
    return frames.GetOutput()


def scene(setting):
    """A camera looking at the patch's centre and one directional light."""
    _, eye, light_direction = setting
    camera = vtkCamera()
    camera.SetPosition(*eye)
    camera.SetFocalPoint(0.0, 0.0, 0.2)
    camera.SetViewUp(0.0, 0.0, 1.0)
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(*light_direction)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    light.SetIntensity(1.0)
    lights = vtkLightCollection()
    lights.AddItem(light)
    return camera, lights


def software_render(btf, surface, setting, terms=40):
    """Linear radiance (H, W, 3) and the covered mask of the intermediate
    texture of `btf` (a grid sample or a model) on `surface`."""
    camera, lights = scene(setting)
    renderer = vtkbtf.vtkBTFSoftwareRenderer()
    renderer.SetInputData(surface)
    renderer.SetBTFData(btf)
    renderer.SetCamera(camera)
    renderer.SetLights(lights)
    renderer.SetNumberOfTerms(terms)
    renderer.SetOutputScalarType(3)  # VTK_UNSIGNED_CHAR: also gives coverage
    renderer.Update()
    output = renderer.GetOutput()
    width, height, _ = output.GetDimensions()
    radiance = numpy_support.vtk_to_numpy(output.GetPointData().GetArray("Radiance"))
    alpha = numpy_support.vtk_to_numpy(output.GetPointData().GetScalars())[:, 3]
    return radiance.reshape(height, width, 3).copy(), (alpha > 0).reshape(height, width)


def psnr(reference, test, mask):
    """PSNR in dB over the masked texels, peak = the reference's maximum."""
    peak = float(reference[mask].max()) if mask.any() else 0.0
    mse = float(np.mean((reference[mask] - test[mask]) ** 2)) if mask.any() else 0.0
    if mse == 0.0 or peak == 0.0:
        return float("inf")
    return 10.0 * math.log10(peak * peak / mse)


def truncate(model, terms):
    """A new model holding the first `terms` terms of `model`."""
    n = model.GetNumberOfTerms()
    terms = min(terms, n)
    out = vtkbtf.vtkBTFModel()
    channels = model.GetNumberOfChannels()
    if not out.Allocate(model.GetWidth(), model.GetHeight(), model.GetNumberOfImages(), terms,
                        channels):
        raise MemoryError("cannot allocate a truncated model")
    for c in range(channels):
        for source, target in ((model.GetGeometryMaps(c), out.GetGeometryMaps(c)),
                               (model.GetPAFs(c), out.GetPAFs(c))):
            values = numpy_support.vtk_to_numpy(source).reshape(-1, n)
            numpy_support.vtk_to_numpy(target).reshape(-1, terms)[:] = values[:, :terms]
        out.GetSpectrum(c).DeepCopy(model.GetSpectrum(c))
    transform = [0.0] * 9
    model.GetColorTransform(transform)
    out.SetColorTransform(transform)
    out.SetColorModel(model.GetColorModel())
    out.SetLightCosineFactor(model.GetLightCosineFactor())
    out.GetFieldData().ShallowCopy(model.GetFieldData())
    return out


def residual(model, terms):
    """Relative residual e(terms) over all channels: the energy of the
    spectra past `terms` over the sample's total energy (TotalEnergy)."""
    energy = model.GetFieldData().GetArray("TotalEnergy")
    total = sum(energy.GetValue(c) for c in range(energy.GetNumberOfTuples()))
    kept = 0.0
    for c in range(model.GetNumberOfChannels()):
        spectrum = numpy_support.vtk_to_numpy(model.GetSpectrum(c))
        kept += float(np.sum(spectrum[:terms] ** 2))
    return max(0.0, total - kept) / total if total > 0 else 0.0


def new_window():
    """An offscreen render window of vtkBTFOffscreenWindow: EGL (no X server
    needed) where it works, else VTK's X window offscreen."""
    window = vtkbtf.vtkBTFOffscreenWindow.NewRenderWindow()
    if window is None:
        raise RuntimeError("no offscreen render window (vtkBTFOffscreenWindow said why)")
    return window


def show_textured(surface, btf, setting, terms=40, exposure=3.0, size=(400, 400)):
    """The software rendering as a user sees it: the intermediate texture
    (sRGB, 8-bit) on the surface through ordinary VTK texture mapping, in
    an offscreen window with the setting's camera. Returns (H, W, 3) uint8,
    row 0 at the bottom."""
    from vtkmodules.vtkRenderingCore import (
        vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTexture, vtkWindowToImageFilter)

    camera, lights = scene(setting)
    software = vtkbtf.vtkBTFSoftwareRenderer()
    software.SetInputData(surface)
    software.SetBTFData(btf)
    software.SetCamera(camera)
    software.SetLights(lights)
    software.SetNumberOfTerms(terms)
    software.SetOutputScalarType(3)
    software.SetExposure(exposure)
    texture = vtkTexture()
    texture.SetInputConnection(software.GetOutputPort())
    texture.InterpolateOn()
    texture.SetColorModeToDirectScalars()
    # The texture covers tcoords [0, tiles]^2 of the surface: map that onto
    # VTK's [0, 1]^2.
    from vtkmodules.vtkFiltersTexture import vtkTransformTextureCoords
    u_range = surface.GetPointData().GetTCoords().GetRange(0)
    v_range = surface.GetPointData().GetTCoords().GetRange(1)
    tiles = (max(1, math.ceil(u_range[1] - 1e-9)), max(1, math.ceil(v_range[1] - 1e-9)))
    to_unit = vtkTransformTextureCoords()
    to_unit.SetInputData(surface)
    to_unit.SetOrigin(0.0, 0.0, 0.0)
    to_unit.SetScale(1.0 / tiles[0], 1.0 / tiles[1], 1.0)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(to_unit.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.SetTexture(texture)
    # The texture holds the lit radiance: no further shading.
    actor.GetProperty().LightingOff()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetActiveCamera(camera)
    renderer.SetBackground(0.12, 0.12, 0.15)
    renderer.ResetCameraClippingRange()
    window = new_window()
    window.SetMultiSamples(0)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.Update()
    image = grab.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, 3)
    window.Finalize()
    return pixels.copy()

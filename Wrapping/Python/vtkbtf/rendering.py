"""Real-time renderings with vtkBTFPolyDataMapper for the main job: BTF
models on the tiled quadric patch and on a torus under several lights, and
a progressive strip (paper Figs. 13-17)."""

import time

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricEllipsoid, vtkParametricTorus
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


def parametric_surface(function, tiling, resolution=(96, 48)):
    """A vtkParametricFunction's surface with BTF frames; the BTF repeats
    tiling[0] times along u and tiling[1] times along v."""
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(function)
    source.SetUResolution(resolution[0])
    source.SetVResolution(resolution[1])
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


def torus(tiling=(8.0, 4.0), resolution=96):
    """A torus with BTF frames; the BTF repeats tiling[0] times around the
    ring and tiling[1] times around the tube."""
    function = vtkParametricTorus()
    function.SetRingRadius(1.0)
    function.SetCrossSectionRadius(0.4)
    return parametric_surface(function, tiling, (resolution, resolution // 2))


def sphere(tiling=(8.0, 4.0), resolution=96):
    """A unit sphere with BTF frames; the BTF repeats tiling[0] times around
    the equator and tiling[1] times from pole to pole."""
    function = vtkParametricEllipsoid()
    function.SetXRadius(1.0)
    function.SetYRadius(1.0)
    function.SetZRadius(1.0)
    return parametric_surface(function, tiling, (resolution, resolution // 2))


SURFACES = {
    # name: (surface factory, camera position, focal point)
    "patch": (lambda: evaluation.quadric_patch(tiling=2.0), (0.9, -3.6, 4.2), (0.0, 0.0, 0.25)),
    "torus": (torus, (0.0, -3.4, 2.6), (0.0, 0.0, 0.0)),
    "sphere": (sphere, (0.0, -3.8, 2.2), (0.0, 0.0, 0.0)),
}

# The surfaces of the main job's light sheet.
SHEET_SURFACES = ("patch", "torus")


class MapperScene:
    """A model on a surface through vtkBTFPolyDataMapper in one offscreen
    window (evaluation.new_window), kept open so that several frames (other
    lights, other terms: render-time settings, nothing re-uploaded) and
    frame times come from one upload: directional scene lights toward each
    of `lights` (world directions), the camera at eye looking at focal (eye
    None: from the front and above, fitted to the surface's bounds).
    close() releases the window."""

    def __init__(self, model, surface, eye, focal, lights, size=(300, 300), exposure=3.0,
                 view_up=(0.0, 0.0, 1.0), view_angle=30.0, background=(0.12, 0.12, 0.15),
                 tiling=(1.0, 1.0), light_intensity=1.0):
        mapper = vtkbtf.vtkBTFPolyDataMapper()
        mapper.SetInputData(surface)
        mapper.SetModelData(model)
        mapper.SetExposure(exposure)
        mapper.SetEncodeSRGB(True)
        mapper.SetTilingFactor(*tiling)
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer = vtkRenderer()
        renderer.AutomaticLightCreationOff()
        renderer.AddActor(actor)
        renderer.SetBackground(*background)
        camera = renderer.GetActiveCamera()
        camera.SetViewUp(*view_up)
        camera.SetViewAngle(view_angle)
        if eye is None:
            # From the front and above: for view up +z, from -y (the built-in
            # surfaces' views); for +y, from +z.
            up = np.asarray(view_up, dtype=float) / np.linalg.norm(view_up)
            front = np.cross((1.0, 0.0, 0.0), up)
            if np.linalg.norm(front) < 1e-6:
                front = np.cross(up, (0.0, 1.0, 0.0))
            centre = np.asarray(surface.GetCenter() if focal is None else focal, dtype=float)
            camera.SetFocalPoint(*centre)
            camera.SetPosition(*(centre + front / np.linalg.norm(front) + 0.8 * up))
            renderer.ResetCamera(surface.GetBounds())
        else:
            camera.SetPosition(*eye)
            camera.SetFocalPoint(*(surface.GetCenter() if focal is None else focal))
        renderer.ResetCameraClippingRange()
        window = evaluation.new_window()
        window.SetSize(*size)
        window.SetMultiSamples(0)
        window.AddRenderer(renderer)
        self.mapper, self.renderer, self.window, self.camera = mapper, renderer, window, camera
        self.size, self.light_intensity = tuple(size), light_intensity
        self.set_lights(lights)

    def set_lights(self, lights):
        """Directional scene lights toward each of `lights` instead."""
        self.renderer.RemoveAllLights()
        for direction in lights:
            light = vtkLight()
            light.SetLightTypeToSceneLight()
            light.SetPosition(*direction)
            light.SetFocalPoint(0.0, 0.0, 0.0)
            light.SetIntensity(self.light_intensity)
            self.renderer.AddLight(light)

    def frame(self, terms):
        """One frame with `terms` terms: ((H, W, 3) uint8 sRGB with row 0 at
        the bottom, the terms rendered); raises RuntimeError with the
        mapper's message when it drew nothing."""
        self.mapper.SetNumberOfTerms(terms)
        self.window.Render()
        problem = self.mapper.GetLastError()
        if problem:
            raise RuntimeError(problem)
        rendered = min(terms, self.mapper.GetNumberOfUploadedTerms())
        width, height = self.size
        pixels = vtkUnsignedCharArray()
        self.window.GetPixelData(0, 0, width - 1, height - 1, 0, pixels, 0)
        return numpy_support.vtk_to_numpy(pixels).reshape(height, width, 3).copy(), rendered

    def frame_times(self, terms, frames=15, warmup=2):
        """frame_times of this window with `terms` terms."""
        self.mapper.SetNumberOfTerms(terms)
        times = frame_times(self.window, self.camera, frames, warmup)
        problem = self.mapper.GetLastError()
        if problem:
            raise RuntimeError(problem)
        return times

    def close(self):
        self.window.Finalize()


def frame_times(window, camera, frames=15, warmup=2):
    """Milliseconds of each of `frames` frames of the window after `warmup`
    (each to completion: WaitForCompletion), the camera orbiting a degree
    per frame as in the mapper benchmark, then back where it was."""
    position = camera.GetPosition()
    times = []
    for i in range(warmup + frames):
        camera.Azimuth(1.0)
        start = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        if i >= warmup:
            times.append(1000.0 * (time.perf_counter() - start))
    camera.SetPosition(*position)
    return times


def render_frame(model, surface, eye, focal, lights, terms, size=(300, 300), exposure=3.0,
                 view_up=(0.0, 0.0, 1.0), view_angle=30.0, background=(0.12, 0.12, 0.15),
                 tiling=(1.0, 1.0), light_intensity=1.0):
    """One frame of the model on the surface through vtkBTFPolyDataMapper
    (a MapperScene, closed after the frame): ((H, W, 3) uint8 sRGB with row
    0 at the bottom, the terms rendered); raises RuntimeError with the
    mapper's message when it drew nothing."""
    scene = MapperScene(model, surface, eye, focal, lights, size, exposure, view_up, view_angle,
                        background, tiling, light_intensity)
    try:
        return scene.frame(terms)
    finally:
        scene.close()


def render(model, surface, eye, focal, light_direction, terms, size=300, exposure=3.0):
    """One square frame under one light: (size, size, 3) uint8 sRGB, row 0
    at the bottom."""
    image, _ = render_frame(model, surface, eye, focal, [light_direction], terms, (size, size),
                            exposure)
    return image


def light_sheet(models, terms=12, size=300):
    """Rows: (pattern, surface); columns: the three lights."""
    rows = []
    for pattern, model in models.items():
        for name in SHEET_SURFACES:
            make, eye, focal = SURFACES[name]
            surface = make()
            rows.append([render(model, surface, eye, focal, light, terms, size) for light in LIGHTS])
    return rows


def progressive_strip(model, surface_name="torus", counts=PROGRESSIVE_TERMS, size=300):
    """The same frame with each of `counts` terms (paper Fig. 13)."""
    make, eye, focal = SURFACES[surface_name]
    surface = make()
    return [render(model, surface, eye, focal, LIGHTS[0], n, size) for n in counts]


def labelled(image, text, font_size=18):
    """The image with `text` written in its upper left corner (white on a
    dark box; VTK's FreeType text renderer), a copy."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkRenderingCore import vtkTextProperty, vtkTextRenderer
    import vtkmodules.vtkRenderingFreeType  # noqa: F401  (the text renderer's factory)

    prop = vtkTextProperty()
    prop.SetFontSize(font_size)
    prop.SetColor(1.0, 1.0, 1.0)
    prop.SetBackgroundColor(0.0, 0.0, 0.0)
    prop.SetBackgroundOpacity(0.6)
    text_image, dims = vtkImageData(), [0, 0]
    if not vtkTextRenderer.GetInstance().RenderString(prop, text, text_image, dims, 96):
        raise RuntimeError(f"could not render the label {text!r}")
    width, height, _ = text_image.GetDimensions()
    rgba = numpy_support.vtk_to_numpy(text_image.GetPointData().GetScalars()).reshape(
        height, width, 4)[:dims[1], :dims[0]].astype(float)
    out = image.copy()
    h, w = min(dims[1], out.shape[0] - 4), min(dims[0], out.shape[1] - 4)
    if h <= 0 or w <= 0:
        return out  # too small an image for a label
    # Row 0 at the bottom: the top rows are the last ones.
    region = out[out.shape[0] - 4 - h:out.shape[0] - 4, 4:4 + w].astype(float)
    alpha = rgba[-h:, :w, 3:] / 255.0
    out[out.shape[0] - 4 - h:out.shape[0] - 4, 4:4 + w] = np.round(
        alpha * rgba[-h:, :w, :3] + (1.0 - alpha) * region).astype(np.uint8)
    return out

"""vtkBTFPolyDataMapper in a Python pipeline: a ray-traced sample,
factorized, on the quadric patch with BTF frames, rendered offscreen.

The image is compared with the software renderer's texture of the same
scene mapped on the same surface (nearest texels on both sides, 8-bit sRGB,
over the pixels both cover); the number of terms changes between frames
without a new texture upload; a surface without tangents draws nothing.
The window comes from vtkBTFOffscreenWindow; where libEGL was found it is
vtkBTFEGLRenderWindow and the test runs with DISPLAY unset."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLight,
    vtkPolyDataMapper,
    vtkRenderer,
    vtkTexture,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factories)

import vtkbtf
from btftesting import small_factorization

SIZE = 200


def make_pipeline():
    factorize = small_factorization("Bean", 6, size=16)

    patch = vtkParametricFunctionSource()
    patch.SetParametricFunction(vtkbtf.vtkBTFParametricQuadricPatch())
    patch.SetUResolution(32)
    patch.SetVResolution(32)
    patch.GenerateTextureCoordinatesOn()
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputConnection(patch.GetOutputPort())
    frames.SetTilingFactor(2.0)
    return factorize, frames


def make_scene(mapper):
    window = vtkbtf.vtkBTFOffscreenWindow.NewRenderWindow()
    assert window is not None, "no offscreen render window"
    window.SetSize(SIZE, SIZE)
    window.SetMultiSamples(0)
    renderer = vtkRenderer()
    renderer.AutomaticLightCreationOff()
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(0.4, -0.5, 1.0)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    renderer.AddLight(light)
    window.AddRenderer(renderer)
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0.8, -3.9, 4.7)
    camera.SetFocalPoint(0.0, 0.0, 0.25)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.SetViewAngle(30.0)
    renderer.ResetCameraClippingRange()
    return window, renderer, actor


def grab(window):
    window.Render()
    pixels = vtkUnsignedCharArray()
    window.GetPixelData(0, 0, SIZE - 1, SIZE - 1, 0, pixels, 0)
    depth = vtkFloatArray()
    window.GetZbufferData(0, 0, SIZE - 1, SIZE - 1, depth)
    rgb = numpy_support.vtk_to_numpy(pixels).reshape(SIZE, SIZE, 3).astype(float)
    return rgb, numpy_support.vtk_to_numpy(depth).reshape(SIZE, SIZE) < 1.0


def software_image(window, renderer, actor, surface, model, terms, exposure):
    software = vtkbtf.vtkBTFSoftwareRenderer()
    software.SetExposure(exposure)
    software.SetInputData(surface)
    software.SetBTFData(model)
    software.SetCamera(renderer.GetActiveCamera())
    software.SetLights(renderer.GetLights())
    software.SetNumberOfTerms(terms)
    software.SetOutputScalarType(3)  # VTK_UNSIGNED_CHAR: sRGB
    software.Update()
    image = software.GetOutput()
    tiles = image.GetDimensions()[0] // model.GetWidth()  # 2: exact rescaling
    rescaled = vtkPolyData()
    rescaled.ShallowCopy(surface)
    tcoords = numpy_support.vtk_to_numpy(surface.GetPointData().GetTCoords()) / tiles
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(tcoords, dtype=np.float32), deep=True)
    array.SetName("TCoords")
    rescaled.GetPointData().SetTCoords(array)
    texture = vtkTexture()
    texture.SetInputData(image)
    texture.InterpolateOff()
    texture.RepeatOff()
    texture.EdgeClampOn()
    plain = vtkPolyDataMapper()
    plain.SetInputData(rescaled)
    plain.ScalarVisibilityOff()
    textured = vtkActor()
    textured.SetMapper(plain)
    textured.SetTexture(texture)
    textured.GetProperty().LightingOff()
    textured.GetProperty().SetAmbient(0.0)
    textured.GetProperty().SetDiffuse(1.0)
    # Hidden, not removed: removing an actor releases its mapper's textures.
    actor.VisibilityOff()
    renderer.AddActor(textured)
    result = grab(window)
    renderer.RemoveActor(textured)
    actor.VisibilityOn()
    return result


def psnr(a, b, covered):
    mse = np.mean((a[covered] - b[covered]) ** 2)
    return np.inf if mse == 0 else 10.0 * np.log10(255.0 ** 2 / mse)


def test_mapper_matches_software_renderer_and_renders_progressively():
    factorize, frames = make_pipeline()
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputConnection(frames.GetOutputPort())
    mapper.SetModelConnection(factorize.GetOutputPort())
    mapper.SetGeometryMapFilter(vtkbtf.vtkBTFPolyDataMapper.Nearest)
    mapper.SetExposure(2.0)
    window, renderer, actor = make_scene(mapper)

    gpu, covered = grab(window)
    assert mapper.GetLastError() == ""
    assert mapper.GetNumberOfUploadedTerms() == 6
    assert mapper.GetTextureFormat() == "RGBA32F"
    assert covered.sum() > 0.3 * SIZE * SIZE
    assert gpu[covered].mean() > 20.0

    model = vtkbtf.vtkBTFModel()
    model.DeepCopy(factorize.GetOutput())
    surface = frames.GetOutput()
    cpu, cpu_covered = software_image(window, renderer, actor, surface, model, 40, 2.0)
    both = covered & cpu_covered
    assert both.sum() > 0.99 * covered.sum()
    assert psnr(gpu, cpu, both) >= 40.0

    # Progressive: fewer terms, same textures, a different image that again
    # matches the software renderer summing as many terms.
    uploads = mapper.GetNumberOfTextureUploads()
    mapper.SetNumberOfTerms(1)
    one, _ = grab(window)
    assert mapper.GetNumberOfTextureUploads() == uploads
    assert psnr(one, gpu, both) < 35.0
    cpu_one, _ = software_image(window, renderer, actor, surface, model, 1, 2.0)
    assert psnr(one, cpu_one, both) >= 40.0


def test_mapper_asks_its_producer_for_at_most_its_terms():
    factorize, frames = make_pipeline()
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputConnection(frames.GetOutputPort())
    mapper.SetModelConnection(factorize.GetOutputPort())
    mapper.SetMaximumNumberOfTerms(3)
    window, _, _ = make_scene(mapper)
    _, covered = grab(window)
    assert covered.any()
    assert factorize.GetOutput().GetNumberOfTerms() == 3
    assert mapper.GetNumberOfUploadedTerms() == 3
    uploads = mapper.GetNumberOfTextureUploads()
    grab(window)
    assert mapper.GetNumberOfTextureUploads() == uploads


def test_surface_without_tangents_draws_nothing():
    factorize, frames = make_pipeline()
    frames.Update()
    surface = vtkPolyData()
    surface.DeepCopy(frames.GetOutput())
    surface.GetPointData().SetTangents(None)
    surface.GetPointData().RemoveArray("Tangents")
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.SetModelConnection(factorize.GetOutputPort())
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    window, _, _ = make_scene(mapper)
    _, covered = grab(window)
    assert not covered.any()
    assert "Tangents" in mapper.GetLastError()
    assert len(errors) == 1


def test_tiling_factor_multiplies_the_texture_coordinates():
    factorize, frames = make_pipeline()
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputConnection(frames.GetOutputPort())
    mapper.SetModelConnection(factorize.GetOutputPort())
    window, _, _ = make_scene(mapper)
    tiled, covered = grab(window)
    frames.SetTilingFactor(1.0)
    mapper.SetTilingFactor(2.0, 2.0)
    scaled, _ = grab(window)
    assert covered.any()
    # The same texture coordinates up to rounding of their interpolation.
    assert psnr(tiled, scaled, covered) >= 45.0
    mapper.SetTilingFactor(1.0, 1.0)
    untiled, _ = grab(window)
    assert psnr(tiled, untiled, covered) < 35.0


def test_too_many_terms_for_one_pass_are_refused_then_capped():
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetUniformResolution(4)
    terms = 4 * vtkbtf.vtkBTFPolyDataMapper.GetMaximumNumberOfLayers() // 3 + 4
    model = vtkbtf.vtkBTFModel()
    assert model.Allocate(4, 4, grid.GetNumberOfImages(), terms, 3)
    grid.StoreIn(model)
    for c in range(3):
        numpy_support.vtk_to_numpy(model.GetGeometryMaps(c))[:] = 0.01
        numpy_support.vtk_to_numpy(model.GetPAFs(c))[:] = 0.5
    _, frames = make_pipeline()
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputConnection(frames.GetOutputPort())
    mapper.SetModelData(model)
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    window, _, _ = make_scene(mapper)
    _, covered = grab(window)
    assert not covered.any()
    assert "layers" in mapper.GetLastError() and len(errors) == 1
    mapper.SetMaximumNumberOfTerms(40)
    image, covered = grab(window)
    assert covered.any() and mapper.GetLastError() == ""
    assert mapper.GetNumberOfUploadedTerms() == 40
    # 40 terms of 0.01 x 0.5 per channel, one white light at normal-ish
    # incidence, sRGB-encoded: sRGB(0.2) = 124.
    assert abs(np.median(image[covered]) - 124) <= 2


def test_offscreen_window():
    """The factory's window is offscreen and Python owns its one reference
    (VTK_NEWINSTANCE: no leak)."""
    window = vtkbtf.vtkBTFOffscreenWindow.NewRenderWindow()
    assert window is not None
    assert window.GetOffScreenRendering() == 1
    assert window.GetReferenceCount() == 1

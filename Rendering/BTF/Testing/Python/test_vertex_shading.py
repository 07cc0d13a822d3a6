"""vtkBTFVertexShading in a Python pipeline: the hole model's geometry maps
at each vertex's texel, shaded per vertex; Colors are the sRGB of
Exposure * Radiance; the filter asks the factorization for its terms; a
missing array is an error."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight, vtkLightCollection

import vtkbtf
from btftesting import small_factorization


def make_surface(model):
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(vtkbtf.vtkBTFParametricQuadricPatch())
    source.SetUResolution(40)
    source.SetVResolution(40)
    source.GenerateTextureCoordinatesOn()
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputConnection(source.GetOutputPort())
    frames.SetTilingFactor(2.0)
    frames.Update()
    surface = frames.GetOutput()
    tcoords = numpy_support.vtk_to_numpy(surface.GetPointData().GetTCoords())
    size = np.array([model.GetWidth(), model.GetHeight()])
    texel = np.floor(tcoords * size).astype(int) % size
    x = texel[:, 0] + size[0] * texel[:, 1]
    maps = np.hstack([numpy_support.vtk_to_numpy(model.GetGeometryMaps(c))[x]
                      for c in range(model.GetNumberOfChannels())])
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(maps, dtype=np.float32), deep=True)
    array.SetName("GeometryMaps")
    surface.GetPointData().AddArray(array)
    return surface


def make_shading(surface):
    camera = vtkCamera()
    camera.SetPosition(1.8, -2.2, 2.4)
    camera.SetFocalPoint(0.0, 0.0, 0.2)
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(-0.6, -0.4, 1.0)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    lights = vtkLightCollection()
    lights.AddItem(light)
    shading = vtkbtf.vtkBTFVertexShading()
    shading.SetInputData(surface)
    shading.SetCamera(camera)
    shading.SetLights(lights)
    return shading


def test_colors_are_the_srgb_of_the_radiance():
    factorize = small_factorization("Hole", 8)
    factorize.Update()
    model = vtkbtf.vtkBTFModel()
    model.DeepCopy(factorize.GetOutput())
    shading = make_shading(make_surface(model))
    shading.SetBTFData(model)
    shading.SetExposure(3.0)
    shading.Update()
    data = shading.GetOutput().GetPointData()
    radiance = numpy_support.vtk_to_numpy(data.GetArray("Radiance"))
    colors = numpy_support.vtk_to_numpy(data.GetScalars())
    assert data.GetScalars().GetName() == "Colors"
    assert colors.dtype == np.uint8 and colors.shape == radiance.shape
    assert (radiance[:, 1] > 0).mean() > 0.5
    linear = np.clip(3.0 * radiance.astype(np.float64), 0, 1)
    srgb = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    assert np.abs(colors.astype(int) - np.round(255 * srgb)).max() <= 1
    # The hole pattern shows: vertices differ.
    assert radiance[:, 1].std() > 0.1 * radiance[:, 1].mean()


def test_shading_asks_the_factorization_for_its_terms():
    factorize = small_factorization("Hole", 8)
    factorize.Update()
    shading = make_shading(make_surface(factorize.GetOutput()))
    shading.SetBTFConnection(factorize.GetOutputPort())
    shading.SetNumberOfTerms(5)
    shading.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 5


def test_missing_geometry_maps_is_an_error():
    factorize = small_factorization("Hole", 2)
    factorize.Update()
    surface = make_surface(factorize.GetOutput())
    surface.GetPointData().RemoveArray("GeometryMaps")
    shading = make_shading(surface)
    shading.SetBTFConnection(factorize.GetOutputPort())
    errors = []
    shading.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    shading.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda c, e: errors.append(e))
    shading.Update()
    assert errors
    assert shading.GetOutput().GetNumberOfPoints() == 0

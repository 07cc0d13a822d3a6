"""vtkBTFSoftwareRenderer in a Python pipeline: a plane, a grid sample, a
camera and a light; the unsigned char output is the sRGB of the radiance."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight, vtkLightCollection

import vtkbtf


def make_sample(n=2, texels=4, value=0.25):
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetUniformResolution(n)
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, texels, texels, grid.GetNumberOfImages())
    grid.StoreIn(sample)
    numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))[:] = value
    return sample


def make_plane():
    plane = vtkPlaneSource()
    plane.SetResolution(2, 2)
    plane.Update()
    surface = plane.GetOutput()
    n = surface.GetNumberOfPoints()
    normals = numpy_support.numpy_to_vtk(np.tile([0.0, 0.0, 1.0], (n, 1)), deep=True)
    tangents = numpy_support.numpy_to_vtk(np.tile([1.0, 0.0, 0.0], (n, 1)), deep=True)
    surface.GetPointData().SetNormals(normals)
    surface.GetPointData().SetTangents(tangents)
    return surface


def test_constant_btf_gives_light_colour_times_value():
    camera = vtkCamera()
    camera.SetPosition(0.0, 0.0, 3.0)
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(0.2, 0.1, 1.0)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    light.SetDiffuseColor(1.0, 0.5, 0.2)
    lights = vtkLightCollection()
    lights.AddItem(light)
    renderer = vtkbtf.vtkBTFSoftwareRenderer()
    renderer.SetInputData(make_plane())
    renderer.SetBTFData(make_sample())
    renderer.SetCamera(camera)
    renderer.SetLights(lights)
    renderer.Update()
    radiance = numpy_support.vtk_to_numpy(renderer.GetOutput().GetPointData().GetArray("Radiance"))
    assert radiance.shape == (16, 3)
    assert np.allclose(radiance, 0.25 * np.array([1.0, 0.5, 0.2]), atol=1e-6)

    renderer.SetOutputScalarType(3)  # VTK_UNSIGNED_CHAR
    renderer.SetExposure(2.0)
    renderer.Update()
    rgba = numpy_support.vtk_to_numpy(renderer.GetOutput().GetPointData().GetScalars())
    linear = np.clip(2.0 * 0.25 * np.array([1.0, 0.5, 0.2]), 0, 1)
    srgb = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    assert np.array_equal(rgba[0, :3], np.round(255 * srgb).astype(np.uint8))
    assert (rgba[:, 3] == 255).all()


def test_renderer_asks_the_factorization_for_its_terms():
    camera = vtkCamera()
    camera.SetPosition(0.0, 0.0, 3.0)
    lights = vtkLightCollection()
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(0.0, 0.3, 1.0)
    lights.AddItem(light)
    rng = np.random.default_rng(0)
    sample = make_sample(n=2, texels=4)
    numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))[:] = rng.random((256, 3))
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    factorize.SetNumberOfTerms(16)
    renderer = vtkbtf.vtkBTFSoftwareRenderer()
    renderer.SetInputData(make_plane())
    renderer.SetBTFConnection(factorize.GetOutputPort())
    renderer.SetCamera(camera)
    renderer.SetLights(lights)
    renderer.SetNumberOfTerms(3)
    renderer.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 3
    renderer.SetNumberOfTerms(5)
    renderer.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 5


def test_bitangents_pointing_against_n_cross_t_mirror_the_local_frame():
    """With Bitangents = -y, B = T x N: a parallel camera and a directional
    light give what the plain frame gives with both mirrored in y."""
    rng = np.random.default_rng(1)
    sample = make_sample(n=4, texels=4)
    numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))[:] = rng.random((16 * 256, 3))

    def render(surface, eye, light_position):
        camera = vtkCamera()
        camera.ParallelProjectionOn()
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetPosition(*eye)
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPosition(*light_position)
        light.SetFocalPoint(0.0, 0.0, 0.0)
        lights = vtkLightCollection()
        lights.AddItem(light)
        renderer = vtkbtf.vtkBTFSoftwareRenderer()
        renderer.SetInputData(surface)
        renderer.SetBTFData(sample)
        renderer.SetCamera(camera)
        renderer.SetLights(lights)
        renderer.Update()
        return numpy_support.vtk_to_numpy(renderer.GetOutput().GetPointData().GetArray("Radiance")).copy()

    plain = make_plane()
    flipped = make_plane()
    bitangents = numpy_support.numpy_to_vtk(
        np.tile([0.0, -1.0, 0.0], (flipped.GetNumberOfPoints(), 1)), deep=True)
    bitangents.SetName("Bitangents")
    flipped.GetPointData().AddArray(bitangents)
    eye, light = (0.4, 0.7, 1.0), (-0.5, 0.3, 0.8)
    mirrored = render(plain, (eye[0], -eye[1], eye[2]), (light[0], -light[1], light[2]))
    assert np.allclose(render(flipped, eye, light), mirrored, atol=1e-6)
    # And the mirror matters: without flipping, the images differ.
    assert not np.allclose(render(plain, eye, light), mirrored, atol=1e-3)

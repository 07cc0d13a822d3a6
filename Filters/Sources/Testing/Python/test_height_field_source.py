"""vtkBTFHeightFieldSource from Python, with numpy arrays in and out."""

import math

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf
from btftesting import run_catching_errors


def image_from_numpy(values):
    """A 2D vtkImageData whose scalars are values[y, x] (or values[y, x, c])."""
    ny, nx = values.shape[:2]
    image = vtkImageData()
    image.SetDimensions(nx, ny, 1)
    flat = values.reshape(nx * ny, -1) if values.ndim == 3 else values.reshape(-1)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(flat, dtype=np.float32), deep=True)
    array.SetName("values")
    image.GetPointData().SetScalars(array)
    return image


def btf_of(source):
    """(BTF as (M, Y, X, 3), views (M, 3), lights (M, 3)) of the output."""
    sample = source.GetOutput()
    x, y, m = sample.GetDimensions()
    btf = numpy_support.vtk_to_numpy(sample.GetPointData().GetArray("BTF")).reshape(m, y, x, 3)
    fd = sample.GetFieldData()
    views = numpy_support.vtk_to_numpy(fd.GetArray("ViewDirections"))
    lights = numpy_support.vtk_to_numpy(fd.GetArray("LightDirections"))
    return btf, views, lights


@pytest.mark.parametrize("mode, plane", [("Fast", "Top"), ("Exact", "Top"), ("Exact", "Mean")])
def test_flat_field_is_analytic(mode, plane):
    albedo = np.array([0.3, 0.5, 0.7])
    source = vtkbtf.vtkBTFHeightFieldSource()
    getattr(source, "SetModeTo" + mode)()
    getattr(source, "SetReferencePlaneTo" + plane)()
    source.SetPatternToUser()
    source.SetHeightImage(image_from_numpy(np.full((12, 10), 1.75)))
    source.SetAlbedoImage(image_from_numpy(np.tile(albedo, (3, 5, 1))))
    source.SetTextureSize(10, 12)
    source.SetAngularResolution(3, 3, 3, 3)
    source.SetRaysPerTexel(2)
    source.SetSpecularAlbedo(0.2)
    source.SetSpecularExponent(12.0)
    source.Update()
    btf, views, lights = btf_of(source)
    assert btf.shape == (81, 12, 10, 3)
    half = views + lights
    half /= np.linalg.norm(half, axis=1, keepdims=True)
    specular = 0.2 * (12.0 + 8.0) / (8.0 * math.pi) * half[:, 2] ** 12.0
    expected = lights[:, 2, None] * (albedo[None, :] / math.pi + specular[:, None])
    assert np.allclose(btf, expected[:, None, None, :], rtol=1e-6, atol=0.0)
    assert vtkbtf.vtkBTFSample.Validate(source.GetOutput()) == ""


def test_step_edge_shadow_length():
    # Plateau of height 3 over x < 8 of a 16-texel tile; light from -x.
    heights = np.zeros((2, 32))
    heights[:, :16] = 3.0
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToUser()
    source.SetHeightImage(image_from_numpy(heights))
    source.SetTextureSize(16, 2)
    source.SetRaysPerTexel(1)
    source.JitterOff()
    source.SetSpecularAlbedo(0.0)
    thetas = [math.radians(30.0), math.radians(50.0)]
    views, lights = vtkDoubleArray(), vtkDoubleArray()
    views.SetNumberOfComponents(3)
    lights.SetNumberOfComponents(3)
    for theta in thetas:
        views.InsertNextTuple3(0.0, 0.0, 1.0)
        lights.InsertNextTuple3(-math.sin(theta), 0.0, math.cos(theta))
    source.SetViewDirections(views)
    source.SetLightDirections(lights)
    source.Update()
    btf, _, _ = btf_of(source)
    for k, theta in enumerate(thetas):
        lit = 0.7 * math.cos(theta) / math.pi  # the default User albedo
        darkness = np.clip(1.0 - btf[k, 0, 8:, 0] / lit, 0.0, 1.0)
        assert darkness.sum() == pytest.approx(3.0 * math.tan(theta), abs=1.0)


def test_determinism_and_seed():
    def generate(seed):
        source = vtkbtf.vtkBTFHeightFieldSource()
        source.SetPatternByName("weave")
        source.SetTextureSize(16, 16)
        source.SetAngularResolution(2, 2, 2, 2)
        source.SetRaysPerTexel(3)
        source.SetSeed(seed)
        source.Update()
        return btf_of(source)[0].copy()

    a = generate(5)
    assert a.dtype == np.float32
    assert np.array_equal(a, generate(5))
    assert not np.array_equal(a, generate(6))


@pytest.mark.parametrize("name", ["tube", "hole", "bean", "weave"])
def test_built_in_patterns(name):
    source = vtkbtf.vtkBTFHeightFieldSource()
    assert source.SetPatternByName(name)
    assert source.GetPatternAsString() == name
    source.SetTextureSize(24, 24)
    source.SetAngularResolution(2, 2, 2, 2)
    source.SetRaysPerTexel(1)
    source.Update()
    sample = source.GetOutput()
    assert sample.GetDimensions() == (24, 24, 16)
    assert vtkbtf.vtkBTFSample.Validate(sample) == ""
    btf, _, _ = btf_of(source)
    assert np.isfinite(btf).all() and btf.min() >= 0.0 and btf.max() > 0.0
    # Texels differ within an image: the pattern is there.
    assert btf[0].std() > 1e-3
    grid = vtkbtf.vtkBTFAngularGrid()
    assert grid.ReadFrom(sample)
    assert tuple(grid.GetResolution()) == (2, 2, 2, 2)


def test_tube_height_field_is_analytic():
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToTube()
    source.SetTextureSize(32, 8)
    source.SetOversampling(3)
    field = vtkImageData()
    assert source.GenerateHeightField(field)
    nx, ny, _ = field.GetDimensions()
    assert (nx, ny) == (96, 24)
    heights = numpy_support.vtk_to_numpy(field.GetPointData().GetArray("Height")).reshape(ny, nx)
    x = (np.arange(nx) + 0.5) * 32 / nx
    dx = np.mod(x, 8.0) - 4.0
    radius = 0.4 * 8.0
    expected = np.sqrt(np.maximum(radius**2 - dx**2, 0.0))
    assert np.allclose(heights, expected[None, :], atol=1e-5)


def test_bad_input_fails_with_an_error():
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetTextureSize(8, 8)
    source.SetAngularResolution(1, 1, 1, 1)
    source.SetPatternToUser()
    heights = np.ones((4, 4))
    heights[2, 1] = np.nan
    source.SetHeightImage(image_from_numpy(heights))
    ok, messages = run_catching_errors(source)
    assert not ok
    assert "non-finite" in messages
    assert source.GetOutput().GetNumberOfPoints() == 0
    source.SetHeightImage(image_from_numpy(np.ones((4, 4))))
    source.SetRaysPerTexel(0)
    ok, messages = run_catching_errors(source)
    assert not ok and "RaysPerTexel" in messages
    source.SetRaysPerTexel(1)
    ok, _ = run_catching_errors(source)
    assert ok and source.GetOutput().GetNumberOfPoints() == 64


def test_sloped_field_shades_with_the_surface_normal():
    """Gentle waves in x and y, seen from the pole under lights tilted along
    +-x and +-y: every texel is albedo / pi * n.l with n from the analytic
    gradient (no shadows or masking at these slopes). A wrong sign, axis or
    scale of the shading normal fails."""
    width, height, a, b = 32, 32, 1.0, 0.75
    x = np.arange(width) + 0.5  # the nodes sit at the texel centres
    y = np.arange(height) + 0.5
    heights = a * np.sin(2 * np.pi * x / width)[None, :] + b * np.sin(2 * np.pi * y / height)[:, None]
    gx = np.broadcast_to(a * 2 * np.pi / width * np.cos(2 * np.pi * x / width)[None, :], heights.shape)
    gy = np.broadcast_to(b * 2 * np.pi / height * np.cos(2 * np.pi * y / height)[:, None], heights.shape)
    normals = np.stack([-gx, -gy, np.ones_like(heights)], axis=-1)
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternToUser()
    source.SetHeightImage(image_from_numpy(heights))
    source.SetTextureSize(width, height)
    source.SetRaysPerTexel(1)
    source.JitterOff()
    source.SetSpecularAlbedo(0.0)
    s, c = math.sin(math.radians(30.0)), math.cos(math.radians(30.0))
    light_set = [(s, 0.0, c), (-s, 0.0, c), (0.0, s, c), (0.0, -s, c)]
    views, lights = vtkDoubleArray(), vtkDoubleArray()
    views.SetNumberOfComponents(3)
    lights.SetNumberOfComponents(3)
    for light in light_set:
        views.InsertNextTuple3(0.0, 0.0, 1.0)
        lights.InsertNextTuple3(*light)
    source.SetViewDirections(views)
    source.SetLightDirections(lights)
    source.Update()
    btf, _, _ = btf_of(source)
    for k, light in enumerate(light_set):
        expected = 0.7 / math.pi * np.clip(normals @ np.array(light), 0.0, None)
        # The code's central differences differ from the analytic gradient
        # by the factor sin(h)/h of the node spacing (0.6% of the slope).
        assert np.allclose(btf[k, :, :, 0], expected, atol=1e-3), k

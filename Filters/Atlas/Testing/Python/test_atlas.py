"""vtkBTFAtlas from Python: a torus charted into disks whose texture
coordinates, measured with numpy, give the stretch and utilization in the
field data; the output points are the input points OriginalPointIds names;
a texture too small is refused with the smallest size that works."""

import re

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource

import vtkbtf
from btftesting import run_catching_errors


def torus():
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(vtkParametricTorus())
    source.SetUResolution(48)
    source.SetVResolution(24)
    source.Update()
    return source.GetOutput()


def field(surface, name):
    return numpy_support.vtk_to_numpy(surface.GetFieldData().GetArray(name))[0]


def test_torus_atlas():
    surface = torus()
    atlas = vtkbtf.vtkBTFAtlas()
    atlas.SetInputData(surface)
    atlas.SetTextureSize(256)
    atlas.Update()
    out = atlas.GetOutput()
    points = numpy_support.vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    triangles = numpy_support.vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    uv = numpy_support.vtk_to_numpy(out.GetPointData().GetTCoords()).astype(float)
    ids = numpy_support.vtk_to_numpy(out.GetPointData().GetArray(atlas.ORIGINAL_POINT_IDS()))
    charts = numpy_support.vtk_to_numpy(out.GetCellData().GetArray(atlas.CHART_ID()))
    inputs = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(float)

    assert np.abs(points - inputs[ids]).max() < 1e-6
    assert uv.min() >= 0.0 and uv.max() <= 1.0
    assert charts.max() + 1 == field(out, atlas.CHARTS())
    # Cut along the seams: no point in two charts.
    point_chart = np.full(len(points), -1)
    point_chart[triangles.ravel()] = np.repeat(charts, 3)
    assert (point_chart[triangles] == charts[:, None]).all()

    # Sander et al.'s stretch from the Jacobians of texture -> surface.
    q = points[triangles]
    p = uv[triangles]
    d2 = np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]], axis=2)  # 2 x 2 per triangle
    d3 = np.stack([q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]], axis=2)  # 3 x 2 per triangle
    jacobian = d3 @ np.linalg.inv(d2)
    singular = np.linalg.svd(jacobian, compute_uv=False)
    a3 = 0.5 * np.linalg.norm(np.cross(d3[:, :, 0], d3[:, :, 1]), axis=1)
    a2 = 0.5 * np.linalg.det(d2)
    assert (a2 > 0).all()
    norm = np.sqrt(a2.sum() / a3.sum())
    l2 = np.sqrt((a3 * (singular**2).sum(axis=1) / 2).sum() / a3.sum()) * norm
    linf = singular[:, 0].max() * norm
    assert abs(l2 - field(out, atlas.STRETCH_L2())) < 1e-4 * l2
    assert abs(linf - field(out, atlas.STRETCH_LINF())) < 1e-3 * linf
    assert 1.0 <= l2 < 1.1
    assert abs(a2.sum() - field(out, atlas.UTILIZATION())) < 1e-4


def test_too_small_a_texture():
    atlas = vtkbtf.vtkBTFAtlas()
    atlas.SetInputData(torus())
    atlas.SetTextureSize(8)
    atlas.SetGutter(1)
    ok, message = run_catching_errors(atlas)
    assert not ok
    smallest = int(re.search(r"the smallest that works is (\d+)", message).group(1))
    atlas.SetTextureSize(smallest)
    ok, message = run_catching_errors(atlas)
    assert ok, message

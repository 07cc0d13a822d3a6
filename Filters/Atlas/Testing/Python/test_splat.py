"""Atlas, splatting and the orientation field end to end on a torus:
vtkBTFAtlas charts it, vtkBTFRetile retiles it, a smooth G' of the position
on the retiled vertices is splatted into the atlas (vtkBTFSplatGeometryMaps)
and read back with numpy at the atlas's own points (every copy of a seam
point in its own chart) against G' there; the PAFs are the model's arrays;
vtkBTFOrientationField's tangents on the retiled mesh, carried to the atlas
points (vtkBTFTransferOrientation), are the same on every copy of a seam
point and follow the field."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource

import vtkbtf

CHANNELS, TERMS = 3, 2


def g_prime(points):
    """A smooth function of the position, one column per component."""
    k = np.arange(CHANNELS * TERMS)
    return 1.0 + 0.2 * k + 0.4 * np.sin(1.3 * points[:, [0]] + k) * np.cos(0.9 * points[:, [1]] - k)


def read(model, uv, terms=TERMS):
    """Bilinear, repeated, of every channel's first `terms` terms (the
    mapper's and vtkBTFSplatGeometryMaps's read: texel centres at
    (i + 1/2) / width)."""
    w, h, n = model.GetWidth(), model.GetHeight(), model.GetNumberOfTerms()
    x, y = uv[:, 0] * w - 0.5, uv[:, 1] * h - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    ax, ay = (x - x0)[:, None], (y - y0)[:, None]
    columns = []
    for c in range(model.GetNumberOfChannels()):
        maps = numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).reshape(h, w, n)[..., :terms]
        def at(i, j):
            return maps[j % h, i % w]
        columns.append((1 - ax) * (1 - ay) * at(x0, y0) + ax * (1 - ay) * at(x0 + 1, y0)
                       + (1 - ax) * ay * at(x0, y0 + 1) + ax * ay * at(x0 + 1, y0 + 1))
    return np.hstack(columns)


def test_torus_end_to_end():
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(vtkParametricTorus())
    source.SetUResolution(48)
    source.SetVResolution(24)
    atlas = vtkbtf.vtkBTFAtlas()
    atlas.SetInputConnection(source.GetOutputPort())
    atlas.SetTextureSize(512)
    atlas.SetGutter(4)  # two texels of each chart's own values around it
    retile = vtkbtf.vtkBTFRetile()
    retile.SetInputConnection(source.GetOutputPort())
    retile.SetTargetNumberOfVertices(6000)
    retile.SetMaximumHausdorffDistance(1.0)
    field = vtkbtf.vtkBTFOrientationField()
    field.SetInputConnection(retile.GetOutputPort())
    field.SetDirection(0.0, 0.0, 1.0)
    field.Update()
    retiled = field.GetOutput()
    points = numpy_support.vtk_to_numpy(retiled.GetPoints().GetData()).astype(float)
    values = numpy_support.numpy_to_vtk(g_prime(points).astype(np.float32), deep=True)
    values.SetName("GeometryMaps")
    retiled.GetPointData().AddArray(values)

    model = vtkbtf.vtkBTFModel()
    assert model.Allocate(8, 8, 16, TERMS + 1, CHANNELS)
    splat = vtkbtf.vtkBTFSplatGeometryMaps()
    splat.SetInputData(retiled)
    splat.SetAtlasConnection(atlas.GetOutputPort())
    splat.SetModelData(model)
    splat.SetTextureSize(512, 512)
    splat.Update()
    out = splat.GetOutput()
    for c in range(CHANNELS):
        assert out.GetPAFs(c).GetAddressAsString("vtkFloatArray") == \
            model.GetPAFs(c).GetAddressAsString("vtkFloatArray")
    assert (out.GetWidth(), out.GetHeight(), out.GetNumberOfTerms()) == (512, 512, TERMS + 1)

    charted = atlas.GetOutput()
    atlas_points = numpy_support.vtk_to_numpy(charted.GetPoints().GetData()).astype(float)
    uv = numpy_support.vtk_to_numpy(charted.GetPointData().GetTCoords()).astype(float)
    expected = g_prime(atlas_points)
    error = np.sqrt(((read(out, uv) - expected) ** 2).sum() / (expected ** 2).sum())
    assert error <= 0.02, error
    readback = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray(splat.READBACK_ERROR()))[0]
    assert readback <= 0.02, readback
    seam = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray(splat.SEAM_JUMP()))[0]
    interior = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray(splat.INTERIOR_JUMP()))[0]
    assert 0.0 < seam < interior, (seam, interior)

    transfer = vtkbtf.vtkBTFTransferOrientation()
    transfer.SetInputData(charted)
    transfer.SetSourceData(retiled)
    transfer.Update()
    framed = transfer.GetOutput()
    tangents = numpy_support.vtk_to_numpy(framed.GetPointData().GetTangents()).astype(float)
    normals = numpy_support.vtk_to_numpy(framed.GetPointData().GetNormals()).astype(float)
    assert np.abs(np.linalg.norm(tangents, axis=1) - 1.0).max() < 1e-5
    assert np.abs((tangents * normals).sum(axis=1)).max() < 1e-5
    ids = numpy_support.vtk_to_numpy(charted.GetPointData().GetArray(atlas.ORIGINAL_POINT_IDS()))
    copies = 0
    for original in np.unique(ids):
        same = np.flatnonzero(ids == original)
        if len(same) > 1:
            copies += 1
            assert np.abs(tangents[same] - tangents[same[0]]).max() < 1e-6
    assert copies > 0
    # Each carried tangent against the field at the nearest retiled vertex.
    field_tangents = numpy_support.vtk_to_numpy(retiled.GetPointData().GetTangents()).astype(float)
    locator = vtkStaticPointLocator()
    locator.SetDataSet(retiled)
    locator.BuildLocator()
    nearest = [locator.FindClosestPoint(p) for p in atlas_points]
    angles = np.degrees(np.arccos(np.clip((tangents * field_tangents[nearest]).sum(axis=1), -1, 1)))
    assert np.percentile(angles, 90) < 10.0, np.percentile(angles, 90)


if __name__ == "__main__":
    test_torus_end_to_end()

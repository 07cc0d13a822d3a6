"""Issue 10, item 3, rendered: a weave on a torus whose threads follow the
ring (the field T = d/du), splatted into an atlas of the torus and drawn by
vtkBTFPolyDataMapper, keeps its threads and its shading across the chart
seams with the tangents that vtkBTFTransferOrientation carries from the
field, and not with tangents derived from the atlas's texture coordinates.

- The BTF: the built-in weave (32^2 texels, 4^4 directions, 4 terms).
- The reference: the mapper on the parametric torus itself, its texture
  coordinates (u, v) laid out along the field (8 tiles around the ring, 3
  around the tube) and its frames from vtkBTFSurfaceFrames (T along u).
- The atlas: vtkBTFAtlas of a coarser torus (several charts, each turned
  its own way in the texture); the "retiled" mesh: a fine torus whose G'
  is the weave's geometry maps at the same (u, v), splatted
  (vtkBTFSplatGeometryMaps, 512^2 texels) and rendered on the atlas mesh
  (the same 48 x 24 torus as the reference) with (a) the carried tangents
  and (b) vtkPolyDataTangents of the atlas's TCoords, at the reference's
  camera and two lights. The texture is the same in (a) and (b): what
  jumps at the seams in (b) is the frame in which the BTF is evaluated,
  i.e. the shading of the threads.
- Checked: both against the reference, over the covered pixels and over a
  band of pixels along the seams (pixels whose neighbourhood holds two
  charts in an image of the ChartId): the carried version within a PSNR
  bound, the TCoords version well below it, and the carried version's
  seam band no worse than its interior. The images go into
  VTKBTF_TEST_OUTPUT as PNGs."""

import os

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataTangents
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factories)

import vtkbtf
from vtkbtf import evaluation, rendering, sheets
from btftesting import small_factorization
from test_splat import read  # beside this test

RING, TUBE = 1.0, 0.4
TILES = (8, 3)          # weave tiles around the ring and the tube
TERMS = 4
SIZE = 320
EYE, FOCAL = (0.0, -3.0, 2.6), (0.0, 0.0, 0.0)
LIGHTS = [(0.3, -0.6, 1.0), (-0.8, -0.2, 0.5)]


def torus_source(nu, nv, tcoords=False):
    function = vtkParametricTorus()
    function.SetRingRadius(RING)
    function.SetCrossSectionRadius(TUBE)  # rendering.torus's
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(function)
    source.SetUResolution(nu)
    source.SetVResolution(nv)
    source.SetGenerateTextureCoordinates(tcoords)
    source.Update()
    return source.GetOutput()


def angles(points):
    """(u, v) in [0, 2 pi) of points on the torus."""
    u = np.arctan2(points[:, 1], points[:, 0]) % (2 * np.pi)
    rho = np.hypot(points[:, 0], points[:, 1]) - RING
    v = np.arctan2(points[:, 2], rho) % (2 * np.pi)
    return u, v


def frame(points):
    """The field T = d/du / |d/du| and the normal at points of the torus."""
    u, v = angles(points)
    tangents = np.stack([-np.sin(u), np.cos(u), np.zeros_like(u)], axis=1)
    normals = np.stack([np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)], axis=1)
    return tangents, normals


def geometry_maps_at(model, points):
    """The model's geometry maps at the torus's (u, v) (TILES tiles),
    bilinear and periodic, as the mapper reads its texture: C x N values."""
    u, v = angles(points)
    uv = np.stack([u / (2 * np.pi) * TILES[0], v / (2 * np.pi) * TILES[1]], axis=1)
    return read(model, uv, model.GetNumberOfTerms())


def point_array(name, values):
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float32), deep=True)
    array.SetName(name)
    return array


def render(model, surface):
    image, _ = rendering.render_frame(model, surface, EYE, FOCAL, LIGHTS, TERMS, (SIZE, SIZE),
                                      exposure=2.0, background=(0.0, 0.0, 0.0))
    return image.astype(float)


def chart_image(atlas):
    """An image of the atlas mesh at the same camera, each pixel its chart
    number + 1 (0: background): cell colours, lighting off, no
    interpolation."""
    charts = numpy_support.vtk_to_numpy(atlas.GetCellData().GetArray("ChartId")).astype(int)
    colours = np.zeros((len(charts), 3), dtype=np.uint8)
    code = charts + 1
    colours[:, 0], colours[:, 1] = code % 256, code // 256
    mesh = vtkPolyData()
    mesh.SetPoints(atlas.GetPoints())
    mesh.SetPolys(atlas.GetPolys())
    array = numpy_support.numpy_to_vtk(colours, deep=True)
    mesh.GetCellData().SetScalars(array)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetColorModeToDirectScalars()
    mapper.SetScalarModeToUseCellData()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0, 0, 0)
    camera = renderer.GetActiveCamera()
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.SetViewAngle(30.0)
    camera.SetPosition(*EYE)
    camera.SetFocalPoint(*FOCAL)
    renderer.ResetCameraClippingRange()
    window = evaluation.new_window()
    window.SetSize(SIZE, SIZE)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    window.Render()
    pixels = vtkUnsignedCharArray()
    window.GetPixelData(0, 0, SIZE - 1, SIZE - 1, 0, pixels, 0)
    window.Finalize()
    rgb = numpy_support.vtk_to_numpy(pixels).reshape(SIZE, SIZE, 3).astype(int)
    return rgb[..., 0] + 256 * rgb[..., 1]


def seam_band(ids, radius=2):
    """Covered pixels whose (2 radius + 1)^2 neighbourhood holds two charts."""
    lo = np.full(ids.shape, np.iinfo(int).max)
    hi = np.full(ids.shape, -1)
    padded = np.pad(ids, radius, constant_values=0)
    for dy in range(2 * radius + 1):
        for dx in range(2 * radius + 1):
            window = padded[dy:dy + ids.shape[0], dx:dx + ids.shape[1]]
            lo = np.where(window > 0, np.minimum(lo, window), lo)
            hi = np.maximum(hi, window)
    return (ids > 0) & (hi > lo) & (lo < np.iinfo(int).max)


def test_weave_follows_the_field_across_seams():
    factorize = small_factorization("Weave", TERMS, size=32)
    factorize.Update()
    model = vtkbtf.vtkBTFModel()
    model.ShallowCopy(factorize.GetOutput())

    # The reference: the weave laid out by the torus's own (u, v).
    reference_surface = rendering.torus(tiling=TILES, resolution=48)
    reference = render(model, reference_surface)

    # The atlas of a coarse torus and the fine "retiled" torus with G'.
    atlas = vtkbtf.vtkBTFAtlas()
    atlas.SetInputData(torus_source(48, 24))
    atlas.SetTextureSize(512)
    atlas.SetGutter(4)
    atlas.Update()
    charted = atlas.GetOutput()
    charts = int(charted.GetFieldData().GetArray(atlas.CHARTS()).GetValue(0))
    assert charts >= 2, charts
    fine = torus_source(384, 144)
    points = numpy_support.vtk_to_numpy(fine.GetPoints().GetData()).astype(float)
    tangents, normals = frame(points)
    fine.GetPointData().AddArray(point_array("GeometryMaps", geometry_maps_at(model, points)))
    fine.GetPointData().AddArray(point_array("Tangents", tangents))
    fine.GetPointData().AddArray(point_array("Normals", normals))

    splat = vtkbtf.vtkBTFSplatGeometryMaps()
    splat.SetInputData(fine)
    splat.SetAtlasData(charted)
    splat.SetModelData(model)
    splat.SetTextureSize(512, 512)
    splat.SetMaximumDistance(0.01)  # the fine torus stands off the coarse one's flat faces
    splat.Update()
    splatted = vtkbtf.vtkBTFModel()
    splatted.ShallowCopy(splat.GetOutput())
    readback = splatted.GetFieldData().GetArray(splat.READBACK_ERROR()).GetValue(0)

    transfer = vtkbtf.vtkBTFTransferOrientation()
    transfer.SetInputData(charted)
    transfer.SetSourceData(fine)
    transfer.Update()
    carried_surface = transfer.GetOutput()
    carried = render(splatted, carried_surface)

    # (b) Tangents of the atlas's TCoords, on the same normals.
    derived = vtkPolyDataTangents()
    plain = vtkPolyData()
    plain.ShallowCopy(charted)
    plain.GetPointData().SetNormals(carried_surface.GetPointData().GetNormals())
    derived.SetInputData(plain)
    derived.Update()
    derived_surface = derived.GetOutput()
    from_tcoords = render(splatted, derived_surface)

    ids = chart_image(charted)
    covered = (ids > 0) & (reference.sum(axis=2) > 0)
    band = seam_band(ids) & covered
    interior = covered & ~seam_band(ids, 4)
    figures = {
        name: (evaluation.psnr(reference, image, covered), evaluation.psnr(reference, image, band),
               evaluation.psnr(reference, image, interior))
        for name, image in (("carried", carried), ("tcoords", from_tcoords))
    }
    output = os.environ.get("VTKBTF_TEST_OUTPUT", ".")
    for name, image in (("reference", reference), ("carried", carried),
                        ("tcoords", from_tcoords)):
        sheets.write_png(image.astype(np.uint8), os.path.join(output, f"weave_seams_{name}.png"))
    seam_picture = np.zeros_like(reference)
    seam_picture[..., 0] = np.where(band, 255, 0)
    seam_picture[..., 1] = (ids * 37) % 200
    sheets.write_png(seam_picture.astype(np.uint8), os.path.join(output, "weave_seams_charts.png"))
    print(f"charts {charts}, readback error {100 * readback:.2f} %, covered "
          f"{covered.sum()}, band {band.sum()}, interior {interior.sum()} pixels; PSNR (all, "
          f"seam band, interior) carried {figures['carried']}, from TCoords "
          f"{figures['tcoords']}")
    # Measured: carried 31.5 / 31.1 / 31.7 dB, from TCoords 18.0 / 19.3 /
    # 17.8 dB (11 charts, readback error 1.0 %).
    assert charts >= 2 and readback <= 0.02, (charts, readback)
    carried_all, carried_band, carried_interior = figures["carried"]
    derived_all, derived_band, _ = figures["tcoords"]
    assert carried_all >= 28.0 and carried_band >= 28.0, figures
    assert carried_band >= carried_interior - 2.0, figures
    assert derived_band <= carried_band - 6.0 and derived_all <= carried_all - 6.0, figures


if __name__ == "__main__":
    test_weave_follows_the_field_across_seams()

"""The flat check of vtkBTFSurfaceSynthesis (issue 9, item 6).

A 64 x 64 plane, retiled by vtkBTFRetile to about 3,000 vertices (edges of
about 1.2 texels at Scale 1), with the constant orientation field of
vtkBTFOrientationField (direction x); the 32 x 32, 4^4 weave sample's
textons and geometry maps. The synthesized surface is resampled to a
64 x 64 image: each pixel copies the sample coordinate of its nearest
vertex plus its offset from that vertex in the vertex's frame (how the
synthesis places a neighbour), then takes the texton there (nearest texel)
and the geometry maps G there (bilinear, periodic). Two figures of the
image against the sample:

- the chi-squared distance between the image's texton histogram and the
  sample's (0.5 sum (h - g)^2 / (h + g));
- the spectrum distance: the mean over radial frequency bins of
  |log(P_image / P_sample)|, P the radially averaged power spectrum of the
  geometry maps (every term and channel, each divided by its standard
  deviation in the sample, mean removed, a Hann window) over 32 x 32
  windows (the image's four quadrants; the sample at four shifts), each
  normalized to unit total power.

The synthesis must pass both bounds; a random assignment (uniform sample
coordinates per vertex) and a constant one (every vertex at the same
coordinate), resampled the same way, must each fail at least one: the
random one copies the sample's histogram but not its spectrum, the
constant one neither. The filter's own chi-squared figure is checked against
the one of its per-vertex labels here."""

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource

import synthesis_samples
import vtkbtf

Synthesis = vtkbtf.vtkBTFSurfaceSynthesis
SIZE = synthesis_samples.SIZE
PLANE = 64
TERMS = 4
CHI_SQUARED_BOUND = 0.05
SPECTRUM_BOUND = 0.7


@pytest.fixture(scope="module")
def flat():
    _, factorize, analysis = synthesis_samples.weave(TERMS, exact=True)
    plane = vtkPlaneSource()
    plane.SetOrigin(0, 0, 0)
    plane.SetPoint1(PLANE, 0, 0)
    plane.SetPoint2(0, PLANE, 0)
    plane.SetResolution(16, 16)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(plane.GetOutputPort())
    retile = vtkbtf.vtkBTFRetile()
    retile.SetInputConnection(triangles.GetOutputPort())
    retile.SetTargetNumberOfVertices(3000)
    field = vtkbtf.vtkBTFOrientationField()
    field.SetInputConnection(retile.GetOutputPort())
    field.SetDirection(1.0, 0.0, 0.0)
    synthesis = Synthesis()
    synthesis.SetInputConnection(field.GetOutputPort())
    synthesis.SetTextonConnection(analysis.GetOutputPort())
    synthesis.SetModelConnection(factorize.GetOutputPort())
    synthesis.SetScale(1.0)
    synthesis.Update()
    output = synthesis.GetOutput()
    model = factorize.GetOutput()
    maps = np.stack([numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).reshape(SIZE, SIZE, -1)
                     for c in range(3)], axis=2).reshape(SIZE, SIZE, -1)
    labels = numpy_support.vtk_to_numpy(
        analysis.GetOutput().GetPointData().GetArray("TextonLabels")).reshape(SIZE, SIZE)
    return output, maps, labels


def point_array(surface, name):
    return numpy_support.vtk_to_numpy(surface.GetPointData().GetArray(name))


def resample(surface, coordinates):
    """The PLANE x PLANE image of sample coordinates (pixel centres at
    i + 0.5): the nearest vertex's coordinate plus the pixel's offset in the
    vertex's frame (T, N x T), Scale 1."""
    points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData())
    normals = point_array(surface, "Normals")
    tangents = point_array(surface, "Tangents")
    bitangents = np.cross(normals, tangents)
    centres = np.arange(PLANE) + 0.5
    pixels = np.stack(np.meshgrid(centres, centres), axis=-1).reshape(-1, 2)
    pixels = np.concatenate([pixels, np.zeros((len(pixels), 1))], axis=1)
    d2 = (np.sum(pixels ** 2, axis=1)[:, None] - 2 * pixels @ points.T
          + np.sum(points ** 2, axis=1)[None, :])
    nearest = np.argmin(d2, axis=1)
    offset = pixels - points[nearest]
    s = coordinates[nearest] + np.stack([np.sum(offset * tangents[nearest], axis=1),
                                         np.sum(offset * bitangents[nearest], axis=1)], axis=1)
    return s.reshape(PLANE, PLANE, 2)


def lookup(s, maps, labels):
    """Textons (nearest texel) and G (bilinear, periodic) at coordinates s."""
    texel = np.floor(s + 0.5).astype(int) % SIZE
    textons = labels[texel[..., 1], texel[..., 0]]
    x0 = np.floor(s).astype(int)
    w = s - x0

    def at(dx, dy):
        return maps[(x0[..., 1] + dy) % SIZE, (x0[..., 0] + dx) % SIZE]

    wx, wy = w[..., 0:1], w[..., 1:2]
    g = ((1 - wx) * (1 - wy) * at(0, 0) + wx * (1 - wy) * at(1, 0)
         + (1 - wx) * wy * at(0, 1) + wx * wy * at(1, 1))
    return textons, g


def chi_squared(textons, labels):
    n = labels.max() + 1
    h = np.bincount(textons.ravel(), minlength=n) / textons.size
    g = np.bincount(labels.ravel(), minlength=n) / labels.size
    both = h + g > 0
    return 0.5 * np.sum((h[both] - g[both]) ** 2 / (h[both] + g[both]))


def spectrum(windows, scale):
    """The radially averaged power spectrum (bins 1..SIZE/2) of SIZE x SIZE
    windows of C components, summed over components and windows, normalized."""
    hann = np.hanning(SIZE + 1)[:SIZE]
    taper = np.outer(hann, hann)[..., None]
    k = np.fft.fftfreq(SIZE) * SIZE
    radius = np.rint(np.hypot(k[None, :], k[:, None])).astype(int)
    power = np.zeros(SIZE // 2)
    for window in windows:
        w = (window - window.mean(axis=(0, 1))) / scale * taper
        p = np.sum(np.abs(np.fft.fft2(w, axes=(0, 1))) ** 2, axis=2)
        for r in range(1, SIZE // 2 + 1):
            power[r - 1] += p[radius == r].mean()
    return power / power.sum()


def spectrum_distance(g, maps):
    scale = maps.reshape(-1, maps.shape[2]).std(axis=0)
    half = SIZE
    image = [g[y:y + half, x:x + half] for y in (0, half) for x in (0, half)]
    sample = [np.roll(maps, (dy, dx), axis=(0, 1)) for dy in (0, SIZE // 2) for dx in (0, SIZE // 2)]
    return float(np.mean(np.abs(np.log(spectrum(image, scale) / spectrum(sample, scale)))))


def figures(surface, coordinates, maps, labels):
    textons, g = lookup(resample(surface, coordinates), maps, labels)
    return chi_squared(textons, labels), spectrum_distance(g, maps)


def passes(chi2, distance):
    return chi2 <= CHI_SQUARED_BOUND and distance <= SPECTRUM_BOUND


def test_flat_plane_matches_the_sample(flat):
    output, maps, labels = flat
    n = output.GetNumberOfPoints()
    tangents = point_array(output, "Tangents")
    assert 2500 <= n <= 3500
    assert np.max(np.abs(tangents - [1.0, 0.0, 0.0])) < 1e-9, "the orientation field is not constant"

    s = point_array(output, Synthesis.SAMPLE_COORDINATES())
    ours = figures(output, s, maps, labels)
    rng = np.random.default_rng(5)
    random = figures(output, rng.uniform(0, SIZE, size=(n, 2)), maps, labels)
    constant = figures(output, np.full((n, 2), 7.0), maps, labels)
    print(f"chi-squared / spectrum distance: synthesis {ours[0]:.4f} / {ours[1]:.3f}, "
          f"random {random[0]:.4f} / {random[1]:.3f}, constant {constant[0]:.4f} / {constant[1]:.3f} "
          f"(bounds {CHI_SQUARED_BOUND} / {SPECTRUM_BOUND})")
    assert passes(*ours), "the synthesized plane does not match the sample"
    assert not passes(*random), "a random assignment passes the bounds"
    assert random[1] > SPECTRUM_BOUND, "a random assignment matches the sample's spectrum"
    assert not passes(*constant), "a constant assignment passes the bounds"
    assert constant[0] > CHI_SQUARED_BOUND, "a constant assignment matches the sample's histogram"

    # The filter's chi-squared, of its per-vertex labels.
    vertex_labels = point_array(output, Synthesis.TEXTON_LABELS())
    fields = output.GetFieldData()
    assert abs(chi_squared(vertex_labels, labels)
               - fields.GetArray(Synthesis.HISTOGRAM_CHI_SQUARED()).GetValue(0)) < 1e-12
    error = fields.GetArray(Synthesis.NEIGHBOURHOOD_ERROR_MEAN()).GetValue(0)
    random_error = fields.GetArray(Synthesis.RANDOM_ERROR_MEAN()).GetValue(0)
    own = fields.GetArray(Synthesis.SAMPLE_ERROR_MEAN()).GetValue(0)
    print(f"neighbourhood error {error:.4f}, sample's own {own:.4f}, random {random_error:.4f}")
    assert error < random_error / 3

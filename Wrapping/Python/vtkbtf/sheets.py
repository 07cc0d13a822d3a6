"""Image sheets of BTF samples, laid out like the paper's Fig. 1.

A sheet is a grid of texel images: one row per light direction and one
column per view direction. Radiance is tone mapped with one exposure for the
whole sheet (so rows and columns compare) and encoded as sRGB.
"""

import math

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

from vtkbtf.arrays import geometry_maps, grid_resolution, pafs as pafs_of, sample_array


def direction_angles(direction):
    """(theta, phi) in degrees of a unit direction in the local frame."""
    theta = math.degrees(math.acos(max(-1.0, min(1.0, direction[2]))))
    phi = math.degrees(math.atan2(direction[1], direction[0])) % 360.0
    return theta, phi


def linear_to_srgb(linear):
    """The sRGB transfer function on values in [0, 1]."""
    linear = np.clip(linear, 0.0, 1.0)
    return np.where(
        linear <= 0.0031308, 12.92 * linear, 1.055 * np.power(linear, 1.0 / 2.4) - 0.055
    )


def exposure_for(images, percentile=99.5):
    """A scale that maps the given percentile of the values to 1."""
    high = float(np.percentile(images, percentile))
    return 1.0 / high if high > 0.0 else 1.0


def assemble_sheet(images, rows, columns, gap=2, background=0.15):
    """Tile images[rows[i]][columns[j]] (each Y x X x 3, linear) into one
    sRGB uint8 array, first row at the top. rows and columns are lists of
    image indices: entry (i, j) is image index rows[i][j]."""
    y, x = images.shape[1:3]
    n_rows, n_cols = len(rows), len(columns)
    chosen = np.stack([images[k] for row in rows for k in row])
    scale = exposure_for(chosen)
    height = n_rows * y + (n_rows + 1) * gap
    width = n_cols * x + (n_cols + 1) * gap
    sheet = np.full((height, width, 3), background, dtype=np.float64)
    for i, row in enumerate(rows):
        # Array row 0 is the bottom of the PNG (VTK's image origin).
        top = height - (i + 1) * (y + gap)
        for j, k in enumerate(row):
            left = gap + j * (x + gap)
            sheet[top : top + y, left : left + x] = images[k] * scale
    return np.round(linear_to_srgb(sheet) * 255.0).astype(np.uint8), scale


def write_png(rgb, path):
    """Write an (H, W, 3) uint8 array, row 0 at the bottom, as a PNG."""
    height, width = rgb.shape[:2]
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    flat = np.ascontiguousarray(rgb.reshape(-1, 3))
    array = numpy_support.numpy_to_vtk(flat, deep=True)
    array.SetName("RGB")
    image.GetPointData().SetScalars(array)
    writer = vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(image)
    writer.Write()
    if writer.GetErrorCode():
        raise OSError(f"could not write {path}")


def figure1_cells(n):
    """View and light cells of an n x n x n x n grid for a Fig. 1 sheet.

    Columns: views along the grid's diagonal, from grazing at one azimuth
    through the pole to grazing at the opposite azimuth (parallax).
    Rows: lights near the pole, then tilted at four azimuths around the
    rim (moving shadows; highlights where light and view mirror).
    """
    diagonal = sorted({0, max(0, n // 2 - 3), n // 2 - 1, n // 2, min(n - 1, n // 2 + 2), n - 1})
    views = [(i, i) for i in diagonal]
    mid = n // 2
    lights = [(mid, mid), (min(n - 1, mid + n // 4), mid), (n - 1, mid), (mid, n - 1),
              (0, mid - 1), (mid - 1, 0)]
    unique_lights = []
    for cell in lights:
        if cell not in unique_lights:
            unique_lights.append(cell)
    return views, unique_lights


def figure1_sheet(sample, grid):
    """Fig. 1-style sheet of a sample on a regular grid (vtkBTFAngularGrid).

    Returns (rgb uint8 array, description dict)."""
    n_sv, n_tv, n_sl, n_tl = grid.GetResolution()
    views, lights = figure1_cells(min(n_sv, n_tv, n_sl, n_tl))
    rows = [[grid.GetImageIndex(v[0], v[1], l[0], l[1]) for v in views] for l in lights]
    images = sample_array(sample)
    rgb, scale = assemble_sheet(images, rows, views)
    view_dirs = sample.GetFieldData().GetArray("ViewDirections")
    light_dirs = sample.GetFieldData().GetArray("LightDirections")
    description = {
        "columns_view_theta_phi_deg": [direction_angles(view_dirs.GetTuple3(k)) for k in rows[0]],
        "rows_light_theta_phi_deg": [direction_angles(light_dirs.GetTuple3(r[0])) for r in rows],
        "exposure": scale,
    }
    return rgb, description


def signed_to_grey(values):
    """Map values of either sign to [0, 1] by their own range (Fig. 1:
    "adjusting their range ... to [0, 255]")."""
    low, high = float(values.min()), float(values.max())
    return (values - low) / (high - low) if high > low else np.zeros_like(values)


def paf_mosaic(paf, grid_resolution):
    """A 4D PAF (M values in image order) as a 2D array of subimages: one
    subimage per light (rows of subimages: t_l, columns: s_l), each
    subimage over the views (rows: t_v, columns: s_v); row 0 at the bottom."""
    n_sv, n_tv, n_sl, n_tl = grid_resolution
    volume = paf.reshape(n_tl, n_sl, n_tv, n_sv)
    # rows: (t_l, t_v), columns: (s_l, s_v)
    return volume.transpose(0, 2, 1, 3).reshape(n_tl * n_tv, n_sl * n_sv)


def grey_to_rgb(grey, scale):
    """Nearest-neighbour upscaling of a [0, 1] grey image to uint8 RGB."""
    big = np.kron(grey, np.ones((scale, scale)))
    return np.repeat(np.round(big * 255.0).astype(np.uint8)[:, :, None], 3, axis=2)


def factors_sheet(model, channel, count=5, gap=4):
    """Fig. 1 of the paper: the `count` most significant PAFs (top row) and
    geometry maps (bottom row) of one channel, each scaled to its range."""
    grid = grid_resolution(model)
    width, n = model.GetWidth(), model.GetNumberOfTerms()
    maps = geometry_maps(model)[channel]
    pafs = pafs_of(model, flat=True)[channel]
    count = min(count, n)
    map_tiles = [grey_to_rgb(signed_to_grey(maps[:, :, i]), 1) for i in range(count)]
    mosaic_side = paf_mosaic(pafs[:, 0], grid).shape
    scale = max(1, width // max(mosaic_side))
    paf_tiles = [grey_to_rgb(signed_to_grey(paf_mosaic(pafs[:, i], grid)), scale)
                 for i in range(count)]
    tile_h = max(max(t.shape[0] for t in map_tiles), max(t.shape[0] for t in paf_tiles))
    tile_w = max(max(t.shape[1] for t in map_tiles), max(t.shape[1] for t in paf_tiles))
    sheet = np.full((2 * tile_h + 3 * gap, count * tile_w + (count + 1) * gap, 3), 40, np.uint8)
    for i in range(count):
        left = gap + i * (tile_w + gap)
        # Bottom row (array rows from 0): geometry maps; top row: PAFs.
        for row, tile in ((0, map_tiles[i]), (1, paf_tiles[i])):
            bottom = gap + row * (tile_h + gap)
            sheet[bottom:bottom + tile.shape[0], left:left + tile.shape[1]] = tile
    return sheet


def strip(images, gap=4, background=40):
    """Place uint8 RGB images (same height) side by side."""
    height = max(image.shape[0] for image in images)
    width = sum(image.shape[1] for image in images) + gap * (len(images) + 1)
    out = np.full((height + 2 * gap, width, 3), background, np.uint8)
    left = gap
    for image in images:
        out[gap:gap + image.shape[0], left:left + image.shape[1]] = image
        left += image.shape[1] + gap
    return out


def stack(rows, gap=4, background=40):
    """Stack uint8 RGB images vertically, the first at the top."""
    width = max(row.shape[1] for row in rows)
    height = sum(row.shape[0] for row in rows) + gap * (len(rows) - 1)
    out = np.full((height, width, 3), background, np.uint8)
    top = height
    for row in rows:
        out[top - row.shape[0]:top, :row.shape[1]] = row
        top -= row.shape[0] + gap
    return out

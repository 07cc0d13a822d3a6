"""numpy views of BTF samples and models.

Axis order follows vtkBTFSample and vtkBTFModel: texel (x, y) is the VTK
tuple x + X * y (y runs up), and image k of a sample on a regular grid
(n_sv, n_tv, n_sl, n_tl) is k = ((i_tl * n_sl + i_sl) * n_tv + i_tv) * n_sv
+ i_sv (vtkBTFAngularGrid), so that numpy's C order gives the shapes below
without any reshuffle.
"""

import numpy as np
from vtkmodules.util import numpy_support


def grid_resolution(data):
    """The (n_sv, n_tv, n_sl, n_tl) of a sample's or model's `AngularGrid`
    field data array, or None when it has none (irregular directions)."""
    array = data.GetFieldData().GetArray("AngularGrid")
    if array is None or array.GetNumberOfValues() != 4:
        return None
    return tuple(int(array.GetValue(i)) for i in range(4))


def directions(data):
    """The (view, light) directions of a sample or model: two (M, 3) float64
    arrays, image k seen from view[k] under light[k] (unit vectors in the
    local frame, z up). Copies."""
    fields = data.GetFieldData()
    out = []
    for name in ("ViewDirections", "LightDirections"):
        array = fields.GetArray(name)
        if array is None:
            raise ValueError(f"the data has no {name} array")
        out.append(np.array(numpy_support.vtk_to_numpy(array), dtype=np.float64).reshape(-1, 3))
    return tuple(out)


def sample_array(sample):
    """The `BTF` array of a sample (vtkImageData of dimensions (X, Y, M)) as
    float32 of shape (M, Y, X, 3): [k, y, x] is linear RGB of texel (x, y)
    in image k. A view, not a copy: writing to it changes the sample (call
    sample.Modified() afterwards)."""
    x, y, m = sample.GetDimensions()
    array = sample.GetPointData().GetArray("BTF")
    if array is None:
        raise ValueError("the sample has no BTF array")
    return numpy_support.vtk_to_numpy(array).reshape(m, y, x, 3)


def _terms_view(array, n):
    return numpy_support.vtk_to_numpy(array).reshape(-1, n)


def geometry_maps(model):
    """The geometry maps of a vtkBTFModel as float32 of shape (C, Y, X, N):
    [c, y, x, i] is term i of channel c at texel (x, y) (the singular
    values merged in, as the model stores them). A copy (the model keeps
    one array per channel)."""
    channels, n = model.GetNumberOfChannels(), model.GetNumberOfTerms()
    if channels == 0 or n == 0:
        raise ValueError("the model is empty")
    width, height = model.GetWidth(), model.GetHeight()
    return np.stack([_terms_view(model.GetGeometryMaps(c), n).reshape(height, width, n)
                     for c in range(channels)])


def pafs(model, flat=False):
    """The eigen PAFs of a vtkBTFModel as float32. On a regular angular grid,
    shape (C, n_tl, n_sl, n_tv, n_sv, N): [c, i_tl, i_sl, i_tv, i_sv, i] is
    term i of channel c for the view cell (i_sv, i_tv) and the light cell
    (i_sl, i_tl) (the PAF volume texture's layout). With flat=True, or for a
    model on irregular directions (flat is then required), shape (C, M, N)
    in image order. A copy."""
    channels, n = model.GetNumberOfChannels(), model.GetNumberOfTerms()
    if channels == 0 or n == 0:
        raise ValueError("the model is empty")
    values = np.stack([_terms_view(model.GetPAFs(c), n) for c in range(channels)])
    if flat:
        return values
    resolution = grid_resolution(model)
    if resolution is None:
        raise ValueError("the model has no AngularGrid (irregular directions): use pafs(model, flat=True)")
    n_sv, n_tv, n_sl, n_tl = resolution
    return values.reshape(channels, n_tl, n_sl, n_tv, n_sv, n)


def spectra(model):
    """The singular values of each channel (all that were computed, not only
    the N kept): a list of C float64 arrays."""
    return [np.array(numpy_support.vtk_to_numpy(model.GetSpectrum(c)), dtype=np.float64)
            for c in range(model.GetNumberOfChannels())]


def reconstruct(model, terms=None):
    """The model's channel values for every texel and image, as float64 of
    shape (C, M, Y, X): sum over the first `terms` terms (all by default) of
    geometry map times PAF. These are the model's channels (RGB for the RGB
    colour model), before the colour model is undone; memory is C * M * X * Y
    doubles, so use it on small models."""
    maps = geometry_maps(model).astype(np.float64)
    paf = pafs(model, flat=True).astype(np.float64)
    n = maps.shape[-1] if terms is None else max(0, min(int(terms), maps.shape[-1]))
    return np.einsum("cyxi,cmi->cmyx", maps[..., :n], paf[..., :n])

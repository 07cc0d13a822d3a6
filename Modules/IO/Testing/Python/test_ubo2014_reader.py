"""vtkBTFUBO2014Reader from Python: tiny UBO2014 .btf files written here with
numpy, decoded values against numpy's U @ (S V^T), the stored factors on port
1, and bad input."""

import os
import pathlib
import re
import struct

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

import vtkbtf

WIDTH, HEIGHT, VIEWS, LIGHTS = 3, 2, 2, 3
IMAGES, TEXELS = VIEWS * LIGHTS, WIDTH * HEIGHT


@pytest.fixture
def folder(tmp_path, request):
    base = os.environ.get("VTKBTF_TEST_OUTPUT")
    if not base:
        return tmp_path
    path = pathlib.Path(base) / re.sub(r"[^A-Za-z0-9_.-]+", "_", "ubo2014_" + request.node.name)
    path.mkdir(parents=True, exist_ok=True)
    return path


# --- a small writer of the format (layout: vtkBTFUBO2014Reader.h) ----------


def common_header(version=4, cosine=1, names=("R", "G", "B"), size_delta=0):
    body = struct.pack("<I", version)
    for text in (b"test dome", b"sensor", b"LED"):
        body += text.ljust(80, b"\0")
    body += struct.pack("<4f", 20.0, 1.0, 1.0, 1.0)
    if version > 1:
        body += struct.pack("<I", cosine)
    if version > 2:
        xml = b"<measurement/>"
        body += struct.pack("<I", len(xml)) + xml
    if version > 3:
        body += struct.pack("<I", len(names))
        for name in names:
            body += struct.pack("<I", len(name)) + name.encode()
    return struct.pack("<I", 4 + len(body) + size_delta) + body


def angles():
    views = np.array([[0.1 + 0.4 * v, 0.5 * v] for v in range(VIEWS)], np.float32)
    lights = np.array(
        [[[0.2 + 0.3 * l, 1.0 + 0.7 * l + 0.1 * v] for l in range(LIGHTS)] for v in range(VIEWS)],
        np.float32,
    )
    return views, lights


def sampling(rotations):
    views, lights = angles()
    out = struct.pack("<I", VIEWS)
    for v in range(VIEWS):
        out += views[v].astype("<f4").tobytes() + struct.pack("<I", LIGHTS)
        out += lights[v].astype("<f4").tobytes()
    out += struct.pack("<II", WIDTH, HEIGHT)
    if rotations:
        out += struct.pack("<I", 1) + np.eye(3, dtype="<f4").tobytes()
    return out


def block(dtype, s, u, sv):
    dt = np.dtype(dtype).newbyteorder("<")
    return (
        struct.pack("<BIII", dt.itemsize, s.size, u.shape[0], sv.shape[0])
        + s.astype(dt).tobytes()
        + u.astype(dt).tobytes()
        + sv.astype(dt).tobytes()
    )


def factors(rng, dtype, rows, components, scale=1.0):
    """Factors that the stored type holds exactly (multiples of 1/16)."""
    s = np.arange(components, 0, -1).astype(dtype)
    u = (rng.integers(-12, 13, (rows, components)) / 16.0).astype(dtype)
    sv = (rng.integers(-12, 13, (TEXELS, components)) / 16.0 * scale).astype(dtype)
    return s, u, sv


def dfmf(blocks, color_model=0, rotations=True, version=4, cosine=1, size_delta=0):
    out = b"!DFMF08FC" + (b"R" if rotations else b"")
    out += common_header(version, cosine, size_delta=size_delta) + sampling(rotations)
    out += struct.pack("<Ii", max(b[1].size for b in blocks), color_model)
    out += struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1)
    for dtype, s, u, sv in blocks:
        out += block(dtype, s, u, sv)
    return out


def fmf1(dtype, s, u, sv, dynamic_range=0, height_map=None, rotations=True, version=4):
    out = b"!FMF12FCE" + (b"R" if rotations else b"")
    out += common_header(version) + sampling(rotations)
    out += struct.pack("<BI", 2, dynamic_range)
    if height_map is None:
        out += struct.pack("<II", 0, 0)
    else:
        out += struct.pack("<II", *height_map.shape) + height_map.astype("<f2").tobytes()
    out += struct.pack("<I", s.size) + block(dtype, s, u, sv)
    return out


# --- reading ----------------------------------------------------------------


def read(path, port=0):
    """Returns (update result, error messages, reader)."""
    reader = vtkbtf.vtkBTFUBO2014Reader()
    reader.SetFileName(str(path))
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        messages.append(message)

    reader.AddObserver("ErrorEvent", on_error)
    reader.GetExecutive().AddObserver("ErrorEvent", lambda obj, event: None)
    ok = reader.GetExecutive().Update(port)
    return ok, messages, reader


def unflip(stored):
    """(..., TEXELS, k) in stored order (top row first) to VTK (bottom row first)."""
    shape = stored.shape[:-2] + (HEIGHT, WIDTH, stored.shape[-1])
    return stored.reshape(shape)[..., ::-1, :, :].reshape(stored.shape)


def btf_images(reader):
    sample = reader.GetOutput(0)
    assert vtkbtf.vtkBTFSample.Validate(sample) == ""
    assert sample.GetDimensions() == (WIDTH, HEIGHT, IMAGES)
    btf = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))
    return btf.reshape(IMAGES, TEXELS, 3)


def light_cosines():
    _, lights = angles()
    return np.cos(lights[:, :, 0].astype(np.float64)).reshape(IMAGES)


def test_dfmf_half_log_yuv(folder):
    rng = np.random.default_rng(1)
    blocks = [("f2",) + factors(rng, np.float16, IMAGES, c, 0.25 if i == 0 else 1.0)
              for i, c in enumerate((2, 3, 1))]
    path = folder / "dfmf_half.btf"
    path.write_bytes(dfmf(blocks, color_model=11, rotations=False))
    ok, messages, reader = read(path)
    assert ok == 1 and messages == []

    y, u, w = (unflip(b[3].astype(np.float64)) @ b[2].astype(np.float64).T for b in blocks)
    y, u, w = y.T, u.T, w.T  # (images, texels)
    Y = np.exp(y) - 1e-5
    U, V = u * (Y + 1e-5), w * (Y + 1e-5)
    expected = np.stack([Y + 1.13983 * V, Y - 0.39465 * U - 0.5806 * V, Y + 2.03211 * U], -1)
    np.testing.assert_allclose(btf_images(reader), expected, rtol=2e-6, atol=2e-6)

    views, lights = angles()
    directions = numpy_support.vtk_to_numpy(
        reader.GetOutput(0).GetFieldData().GetArray("LightDirections"))
    theta = lights[:, :, 0].astype(np.float64).reshape(IMAGES)
    np.testing.assert_allclose(directions[:, 2], np.cos(theta), rtol=0, atol=1e-12)
    assert reader.GetOutput(0).GetFieldData().GetArray("AngularGrid") is None


def test_dfmf_double_factors_unchanged_and_cosine(folder):
    rng = np.random.default_rng(2)
    blocks = [("f8",) + factors(rng, np.float64, IMAGES, c) for c in (2, 1, 3)]
    for b in blocks:
        b[3][:] += 1e-11  # below float precision: port 1 must keep doubles
    path = folder / "dfmf_double.btf"
    path.write_bytes(dfmf(blocks, version=2, cosine=0))

    ok, messages, reader = read(path, port=1)
    assert ok == 1 and messages == []
    result = reader.GetFactorsOutput()
    assert result.GetDimensions() == (WIDTH, HEIGHT, 1)
    # Port 1 alone does not decode.
    assert vtkbtf.vtkBTFSample.GetBTFArray(reader.GetOutput(0)) is None
    fd = result.GetFieldData()
    for c, (_, s, u, sv) in enumerate(blocks):
        spatial = numpy_support.vtk_to_numpy(result.GetPointData().GetArray(f"SpatialFactors{c}"))
        angular = numpy_support.vtk_to_numpy(fd.GetArray(f"AngularFactors{c}"))
        singular = numpy_support.vtk_to_numpy(fd.GetArray(f"SingularValues{c}"))
        assert spatial.dtype == np.float64
        np.testing.assert_array_equal(spatial.reshape(TEXELS, -1), unflip(sv))
        np.testing.assert_array_equal(angular.reshape(IMAGES, -1), u)
        np.testing.assert_array_equal(singular.ravel(), s)
    assert fd.GetArray("ColorModel").GetValue(0) == 0

    # Cosine flag 0: the decoded sample includes cos(theta_light).
    ok, messages, reader = read(path)
    assert ok == 1
    expected = np.stack([(unflip(sv) @ u.T).T for _, _, u, sv in blocks], -1)
    expected *= light_cosines()[:, None, None]
    np.testing.assert_allclose(btf_images(reader), expected, rtol=2e-6, atol=1e-7)


def test_fmf1_float_dynamic_range(folder):
    rng = np.random.default_rng(3)
    s, u, sv = factors(rng, np.float32, 3 * IMAGES, 2)
    height_map = np.array([[0.5, 0.25, 0.0], [1.0, -0.5, 2.0]], np.float16)
    path = folder / "fmf1.btf"
    path.write_bytes(fmf1("f4", s, u, sv, dynamic_range=1, height_map=height_map))
    ok, messages, reader = read(path)
    assert ok == 1 and messages == []
    # Rows are channel fastest: row = image * 3 + channel.
    stored = (unflip(sv).astype(np.float64) @ u.astype(np.float64).T).T.reshape(IMAGES, 3, TEXELS)
    expected = np.exp(stored.transpose(0, 2, 1)) - 1e-5
    np.testing.assert_allclose(btf_images(reader), expected, rtol=2e-6, atol=1e-7)

    fd = reader.GetFactorsOutput().GetFieldData()
    for c in range(3):
        angular = numpy_support.vtk_to_numpy(fd.GetArray(f"AngularFactors{c}"))
        np.testing.assert_array_equal(angular, u[c::3])
    np.testing.assert_array_equal(
        numpy_support.vtk_to_numpy(fd.GetArray("HeightMap")).ravel(), height_map.ravel())
    assert reader.GetSignature() == "!FMF12FCER"
    assert (reader.GetWidth(), reader.GetHeight()) == (WIDTH, HEIGHT)
    assert (reader.GetNumberOfViews(), reader.GetNumberOfLights()) == (VIEWS, LIGHTS)


def test_every_truncation_fails(folder):
    rng = np.random.default_rng(4)
    data = dfmf([("f2",) + factors(rng, np.float16, IMAGES, 1) for _ in range(3)])
    path = folder / "prefix.btf"
    for n in range(len(data)):
        path.write_bytes(data[:n])
        ok, messages, _ = read(path)
        assert ok == 0, n
        assert messages and "truncated" in messages[-1], (n, messages)


@pytest.mark.parametrize(
    "name, mutate, fragment",
    [
        ("magic", lambda d: b"?" + d[1:], "wrong magic"),
        ("signature", lambda d: b"!XYZW" + d[5:], "unknown signature"),
        ("trailing", lambda d: d + b"\0", "1 trailing bytes"),
        ("nan", lambda d: d[:-2] + np.float16(np.nan).tobytes(), "is NaN"),
        ("views", lambda d: d[:10 + SIZE] + struct.pack("<I", 0xFFFFFFFF) + d[14 + SIZE:],
         "the view list"),
    ],
    ids=["magic", "signature", "trailing", "nan", "views"],
)
def test_bad_input(folder, name, mutate, fragment):
    rng = np.random.default_rng(5)
    data = dfmf([("f2",) + factors(rng, np.float16, IMAGES, 1) for _ in range(3)])
    path = folder / f"bad_{name}.btf"
    path.write_bytes(mutate(data))
    ok, messages, _ = read(path)
    assert ok == 0
    assert messages and messages[-1].count(f"UBO2014 file '{path}'") == 1
    assert fragment in messages[-1], messages


SIZE = len(common_header())


def test_size_mismatch_and_missing_file(folder):
    rng = np.random.default_rng(6)
    blocks = [("f4",) + factors(rng, np.float32, IMAGES, 1) for _ in range(3)]
    path = folder / "size.btf"
    path.write_bytes(dfmf(blocks, size_delta=4))
    ok, messages, _ = read(path)
    assert ok == 0 and "Size mismatch" in messages[-1]
    ok, messages, _ = read(folder / "missing.btf")
    assert ok == 0 and "does not exist" in messages[-1]

"""vtkBTFModelWriter and vtkBTFModelReader from Python, through numpy: exact
round trips in the three quantizations, a factorized model's size on disk,
a UBO2014 model (irregular directions, log-YUV), and bad input."""

import os
import sys

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData

sys.path.insert(0, os.path.dirname(__file__))
from test_sample_file import Errors  # noqa: E402
from test_ubo2014_reader import IMAGES, dfmf, factors  # noqa: E402

import vtkbtf  # noqa: E402

QUANTIZATIONS = {"Float32": 0, "Float16": 1, "Int8": 2}


def as_numpy(array):
    return numpy_support.vtk_to_numpy(array)


def make_model(width, height, terms, channels=3, grid=True, seed=0):
    model = vtkbtf.vtkBTFModel()
    assert model.Allocate(width, height, 16, terms, channels)
    rng = np.random.default_rng(seed)
    for c in range(channels):
        maps = as_numpy(model.GetGeometryMaps(c))
        maps[:] = rng.standard_normal(maps.shape, dtype=np.float32) * 2
        pafs = as_numpy(model.GetPAFs(c))
        pafs[:] = rng.standard_normal(pafs.shape, dtype=np.float32) * 0.3
        for value in np.linspace(50.0, 0.5, terms + 4):
            model.GetSpectrum(c).InsertNextValue(value / (c + 1))
    model.SetColorModel(model.LinearTransform)
    assert model.SetColorTransform([0.5, 0.4, 0.1, -0.3, 0.6, 0.2, 0.1, -0.2, 0.7])
    model.SetTiling(3.0, 0.25)
    g = vtkbtf.vtkBTFAngularGrid()
    g.SetResolution(2, 2, 2, 2)
    g.StoreIn(model)
    if not grid:
        model.GetFieldData().RemoveArray("AngularGrid")
    return model


def quantize(model, quantization):
    q = vtkbtf.vtkBTFQuantize()
    q.SetInputData(model)
    q.SetQuantization(QUANTIZATIONS[quantization])
    q.Update()
    out = vtkbtf.vtkBTFModel()
    out.DeepCopy(q.GetOutput())
    return out


def write(model, path):
    writer = vtkbtf.vtkBTFModelWriter()
    errors = Errors(writer)
    writer.SetInputData(model)
    writer.SetFileName(str(path))
    return writer.Write(), errors.text(), writer.GetFileSize()


def read(path):
    reader = vtkbtf.vtkBTFModelReader()
    errors = Errors(reader)
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput(), errors.text()


def bits(array):
    values = as_numpy(array)
    return values.view(np.uint32 if values.dtype == np.float32 else np.uint64)


def assert_identical(a, b):
    assert (a.GetWidth(), a.GetHeight(), a.GetNumberOfImages(), a.GetNumberOfTerms()) == (
        b.GetWidth(), b.GetHeight(), b.GetNumberOfImages(), b.GetNumberOfTerms())
    assert a.GetNumberOfChannels() == b.GetNumberOfChannels()
    assert a.GetColorModel() == b.GetColorModel()
    assert a.GetQuantization() == b.GetQuantization()
    assert a.GetLightCosineFactor() == b.GetLightCosineFactor()
    assert a.GetTiling() == b.GetTiling()
    ta, tb = [0.0] * 9, [0.0] * 9
    a.GetColorTransform(ta)
    b.GetColorTransform(tb)
    assert np.array_equal(np.array(ta).view(np.uint64), np.array(tb).view(np.uint64))
    for c in range(a.GetNumberOfChannels()):
        for get in ("GetGeometryMaps", "GetPAFs", "GetSpectrum", "GetGeometryScales",
                    "GetPAFScales"):
            x, y = getattr(a, get)(c), getattr(b, get)(c)
            assert x.GetNumberOfTuples() == y.GetNumberOfTuples(), (get, c)
            assert np.array_equal(bits(x), bits(y)), (get, c)
    for name in ("ViewDirections", "LightDirections", "AngularGrid", "TotalEnergy"):
        x, y = a.GetFieldData().GetArray(name), b.GetFieldData().GetArray(name)
        assert (x is None) == (y is None), name
        if x is not None:
            assert np.array_equal(as_numpy(x).astype(np.float64).view(np.uint64),
                                  as_numpy(y).astype(np.float64).view(np.uint64)), name


@pytest.mark.parametrize("quantization", ["Float32", "Float16", "Int8"])
@pytest.mark.parametrize("channels", [1, 3])
def test_round_trip_is_bit_exact(tmp_path, quantization, channels):
    model = quantize(make_model(5, 4, 3, channels, seed=channels), quantization)
    path = tmp_path / "model.exr"
    ok, message, size = write(model, path)
    assert ok == 1, message
    assert os.listdir(tmp_path) == ["model.exr"]  # no temporary left
    assert size == path.stat().st_size
    out, message = read(path)
    assert message == ""
    assert out.GetQuantization() == QUANTIZATIONS[quantization]
    assert_identical(model, out)
    if quantization == "Int8":
        # Each value is an integer level in [-127, 127] times its term's
        # scale, the product rounded to float32 as vtkBTFQuantize does.
        for c in range(channels):
            for values, scales in ((out.GetGeometryMaps(c), out.GetGeometryScales(c)),
                                   (out.GetPAFs(c), out.GetPAFScales(c))):
                v, s = as_numpy(values), as_numpy(scales)
                levels = np.round(v / s)
                assert np.abs(levels).max() <= 127
                assert np.array_equal(v.view(np.uint32),
                                      (levels * s).astype(np.float32).view(np.uint32))
    if quantization == "Float16":
        v = as_numpy(out.GetPAFs(0))
        assert np.array_equal(v, v.astype(np.float16).astype(np.float32))


def test_the_same_model_gives_the_same_bytes(tmp_path):
    model = make_model(4, 4, 2, seed=7)
    assert write(model, tmp_path / "a.exr")[0] == 1
    assert write(model, tmp_path / "b.exr")[0] == 1
    assert (tmp_path / "a.exr").read_bytes() == (tmp_path / "b.exr").read_bytes()


def test_factorized_model_size_on_disk(tmp_path):
    # 16 x 16 texels on a 4^4 grid: a few smooth texture-times-lobe terms.
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, 16, 16, 256)
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetUniformResolution(4)
    grid.StoreIn(sample)
    views = as_numpy(sample.GetFieldData().GetArray("ViewDirections"))
    lights = as_numpy(sample.GetFieldData().GetArray("LightDirections"))
    y, x = np.mgrid[0:16, 0:16]
    textures = np.stack([0.5 + 0.3 * np.sin(0.7 * x) * np.cos(0.4 * y),
                         0.2 + 0.1 * np.cos(0.3 * (x + y)),
                         0.1 * (((x // 4) + (y // 4)) % 2)]).reshape(3, -1)
    half = views + lights
    half /= np.linalg.norm(half, axis=1, keepdims=True)
    lobes = np.stack([lights[:, 2], half[:, 2] ** 20 * lights[:, 2],
                      lights[:, 2] * (1 - views[:, 2])])
    rng = np.random.default_rng(5)
    btf = as_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample)).reshape(256, 256, 3)
    for c in range(3):
        btf[:, :, c] = (lobes.T * (1 + 0.2 * c * np.arange(3))) @ textures
    btf += rng.uniform(-0.002, 0.002, btf.shape).astype(np.float32)

    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    factorize.SetNumberOfTerms(5)
    factorize.Update()
    model = factorize.GetOutput()
    raw = vtkbtf.vtkBTFModelWriter.GetRawSampleSize(model)
    assert raw == 16 * 16 * 256 * 3 * 4
    print(f"\nraw sample (16 x 16 texels, 4^4 grid): {raw} bytes")
    for quantization in QUANTIZATIONS:
        quantized = quantize(model, quantization)
        path = tmp_path / f"{quantization}.exr"
        ok, message, size = write(quantized, path)
        assert ok == 1, message
        print(f"model file, 5 terms, {quantization}: {size} bytes ({raw / size:.1f} times smaller)")
        assert size * 10 < raw
        out, message = read(path)
        assert message == ""
        assert_identical(quantized, out)
        assert list(as_numpy(out.GetFieldData().GetArray("AngularGrid"))) == [4, 4, 4, 4]


def test_ubo2014_model_round_trip(tmp_path):
    # Irregular directions, log-YUV with its transform, the light cosine
    # factor on, channels of 3, 4 and 5 terms padded with zero terms.
    rng = np.random.default_rng(3)
    blocks = [("f4",) + factors(rng, np.float32, IMAGES, 3 + c, 0.05) for c in range(3)]
    btf = tmp_path / "model.btf"
    btf.write_bytes(dfmf(blocks, color_model=11, cosine=0))
    ubo = vtkbtf.vtkBTFUBO2014ModelReader()
    ubo.SetFileName(str(btf))
    ubo.Update()
    model = ubo.GetOutput()
    assert model.GetColorModel() == model.LogYUV and model.GetLightCosineFactor()
    path = tmp_path / "model.exr"
    ok, message, _ = write(model, path)
    assert ok == 1, message
    out, message = read(path)
    assert message == ""
    assert out.GetFieldData().GetArray("AngularGrid") is None
    assert_identical(model, out)
    rgb_a, rgb_b = [0.0] * 3, [0.0] * 3
    model.Evaluate(1, 1, 4, 5, rgb_a)
    out.Evaluate(1, 1, 4, 5, rgb_b)
    assert rgb_a == rgb_b


def test_every_truncation_fails_cleanly(tmp_path):
    model = make_model(2, 2, 1, channels=1, seed=4)
    path = tmp_path / "tiny.exr"
    assert write(model, path)[0] == 1
    data = path.read_bytes()
    prefix = tmp_path / "prefix.exr"
    for length in range(len(data)):
        prefix.write_bytes(data[:length])
        out, message = read(prefix)
        assert str(prefix) in message, length
        assert out.GetNumberOfChannels() == 0, length
    prefix.write_bytes(data)
    out, message = read(prefix)
    assert message == ""
    assert_identical(model, out)


def test_bad_files(tmp_path):
    path = tmp_path / "bad.exr"
    for content, fragment in ((b"", "too short"), (b"not an OpenEXR file", "wrong magic number")):
        path.write_bytes(content)
        out, message = read(path)
        assert fragment in message and str(path) in message
        assert out.GetNumberOfChannels() == 0
        assert vtkbtf.vtkBTFModelReader().CanReadFile(str(path)) == 0
    _, message = read(tmp_path / "missing.exr")
    assert "does not exist" in message

    # A sample file is OpenEXR but single-part.
    sample = vtkImageData()
    vtkbtf.vtkBTFSample.Allocate(sample, 2, 2, 16)
    g = vtkbtf.vtkBTFAngularGrid()
    g.SetResolution(2, 2, 2, 2)
    g.StoreIn(sample)
    writer = vtkbtf.vtkBTFSampleWriter()
    writer.SetInputData(sample)
    writer.SetFileName(str(tmp_path / "sample.exr"))
    assert writer.Write() == 1
    _, message = read(tmp_path / "sample.exr")
    assert "single-part OpenEXR file is not a vtkbtf model file" in message

    good = tmp_path / "good.exr"
    assert write(make_model(3, 2, 2, seed=1), good)[0] == 1
    assert vtkbtf.vtkBTFModelReader().CanReadFile(str(good)) == 1
    data = good.read_bytes()
    for old, new, fragment in (
        (b"vtkbtf.model", b"vtkbtf.mode!", "the vtkbtfFormat tag is 'vtkbtf.mode!'"),
        (b"vtkbtfFormat\0", b"vtkbtfFormaX\0", "without the vtkbtfFormat tag"),
        (b"string\0\4\0\0\0pafs", b"string\0\4\0\0\0pafz", "the file has no part 'pafs'"),
        (b"c1.t01\0", b"c1.t09\0", "has no channel c1.t01"),
        (b"vtkbtfSpectrum2\0", b"vtkbtfSpectrumX\0", "no vtkbtfSpectrum2 attribute"),
    ):
        assert old in data, old
        path.write_bytes(data.replace(old, new, 1))
        out, message = read(path)
        assert fragment in message, (fragment, message)
        assert out.GetNumberOfChannels() == 0


def test_nan_in_a_part_is_named(tmp_path):
    # A 4 x 4 PAF image of 16 random floats does not deflate, so OpenEXR
    # stores that chunk raw: one value can be patched in the file's bytes.
    model = make_model(2, 2, 1, channels=1, seed=2)
    path = tmp_path / "model.exr"
    assert write(model, path)[0] == 1
    data = path.read_bytes()
    value = as_numpy(model.GetPAFs(0))[9].astype("<f4").tobytes()
    assert data.count(value) == 1
    patched = tmp_path / "nan.exr"
    patched.write_bytes(data.replace(value, np.array([np.nan], "<f4").tobytes()))
    out, message = read(patched)
    assert "part 'pafs', channel c0.t00 (term 0 of channel 0) at image 9 has the value nan" in message
    assert out.GetNumberOfChannels() == 0

    # The writer refuses to write one.
    as_numpy(model.GetPAFs(0))[9] = np.nan
    ok, message, size = write(model, tmp_path / "nan-written.exr")
    assert ok == 0 and size == 0
    assert "PAF term 0 of channel 0 at image 9 has the value nan, which is not finite" in message
    assert sorted(os.listdir(tmp_path)) == ["model.exr", "nan.exr"]


def test_failed_writes_leave_no_file(tmp_path):
    model = make_model(3, 3, 2, seed=5)
    ok, message, _ = write(model, tmp_path / "no-such-dir" / "m.exr")
    assert ok == 0 and "cannot create a temporary file" in message
    assert os.listdir(tmp_path) == []

    half = quantize(model, "Float16")
    as_numpy(half.GetGeometryMaps(1))[4, 1] = 0.1  # texel (1, 1), term 1
    ok, message, _ = write(half, tmp_path / "half.exr")
    assert ok == 0
    assert "geometry map term 1 of channel 1 at texel (1, 1) has the value 0.1" in message
    assert "not a half" in message
    assert os.listdir(tmp_path) == []

    ok, message, _ = write(vtkbtf.vtkBTFModel(), tmp_path / "empty.exr")
    assert ok == 0 and "the input BTF model is empty" in message
    model.GetFieldData().RemoveArray("ViewDirections")
    ok, message, _ = write(model, tmp_path / "views.exr")
    assert ok == 0 and "ViewDirections" in message
    assert os.listdir(tmp_path) == []


def test_file_paths_and_format_names(tmp_path):
    # FileName is a file path (vtkSetFilePathMacro): a pathlib.Path works.
    path = tmp_path / "model.exr"
    writer = vtkbtf.vtkBTFModelWriter()
    writer.SetInputData(make_model(3, 2, 2, seed=3))
    writer.SetFileName(path)
    assert writer.Write() == 1
    reader = vtkbtf.vtkBTFModelReader()
    reader.SetFileName(path)
    reader.Update()
    assert reader.GetOutput().GetNumberOfTerms() == 2
    assert reader.GetFileName() == str(path)
    for reader in (vtkbtf.vtkBTFModelReader(), vtkbtf.vtkBTFSampleReader()):
        assert reader.GetFileExtensions() == ".exr"
        assert "vtkbtf" in reader.GetDescriptiveName()
    assert vtkbtf.vtkBTFModelReader().CanReadFile(str(path)) == 1
    assert vtkbtf.vtkBTFSampleReader().CanReadFile(str(path)) == 0

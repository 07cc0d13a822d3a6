"""vtkBTFSampleWriter and vtkBTFSampleReader from Python, through numpy."""

import os

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf


def make_sample(x, y, seed, grid=True):
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, x, y, 16)
    g = vtkbtf.vtkBTFAngularGrid()
    g.SetResolution(2, 2, 2, 2)
    g.StoreIn(sample)
    if not grid:
        sample.GetFieldData().RemoveArray("AngularGrid")
    btf = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))
    btf[:] = np.random.default_rng(seed).random(btf.shape, dtype=np.float32) * 5
    return sample, btf


class Errors:
    """Collects the error messages of an algorithm and its executive."""

    def __init__(self, algorithm):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, message):
            self.messages.append(message)

        # The observer needs the decorated function itself, not a method.
        self.callback = on_error
        for obj in (algorithm, algorithm.GetExecutive()):
            obj.AddObserver("ErrorEvent", on_error)

    def text(self):
        return "".join(self.messages)


def write(sample, path, half=False):
    writer = vtkbtf.vtkBTFSampleWriter()
    errors = Errors(writer)
    writer.SetInputData(sample)
    writer.SetFileName(str(path))
    if half:
        writer.SetPixelTypeToHalf()
    return writer.Write(), errors.text()


def read(path):
    reader = vtkbtf.vtkBTFSampleReader()
    errors = Errors(reader)
    reader.SetFileName(str(path))
    reader.Update()
    return reader, reader.GetOutput(), errors.text()


def field(sample, name):
    return numpy_support.vtk_to_numpy(sample.GetFieldData().GetArray(name))


def test_float32_round_trip_is_bit_exact(tmp_path):
    sample, btf = make_sample(6, 5, seed=1)
    btf[0] = [0.0, -0.0, 1e-40]  # signed zero and a subnormal survive
    path = tmp_path / "float.exr"
    ok, message = write(sample, path)
    assert ok == 1, message
    assert os.listdir(tmp_path) == ["float.exr"]  # no temporary left
    reader, out, message = read(path)
    assert message == ""
    assert out.GetDimensions() == (6, 5, 16)
    assert reader.GetFilePixelType() == vtkbtf.vtkBTFSampleWriter.FLOAT32
    got = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(out))
    assert np.array_equal(got.view(np.uint32), btf.view(np.uint32))
    for name in ("ViewDirections", "LightDirections"):
        assert np.array_equal(field(out, name).view(np.uint64), field(sample, name).view(np.uint64))
    assert list(field(out, "AngularGrid")) == [2, 2, 2, 2]
    assert vtkbtf.vtkBTFSample.Validate(out) == ""


def test_half_values_are_the_rounded_input(tmp_path):
    sample, btf = make_sample(4, 4, seed=2, grid=False)
    btf[0] = [2049.0, 2051.0, 65519.0]  # ties to even, and the largest that rounds down
    path = tmp_path / "half.exr"
    assert write(sample, path, half=True)[0] == 1
    reader, out, message = read(path)
    assert message == ""
    assert reader.GetFilePixelType() == vtkbtf.vtkBTFSampleWriter.HALF
    got = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(out))
    expected = btf.astype(np.float16).astype(np.float32)  # numpy's own rounding
    assert np.array_equal(got.view(np.uint32), expected.view(np.uint32))
    assert list(got[0]) == [2048.0, 2052.0, 65504.0]
    assert out.GetFieldData().GetArray("AngularGrid") is None


def test_every_truncation_fails_cleanly(tmp_path):
    sample, _ = make_sample(2, 2, seed=3)
    path = tmp_path / "tiny.exr"
    assert write(sample, path)[0] == 1
    data = path.read_bytes()
    prefix = tmp_path / "prefix.exr"
    for length in range(len(data)):
        prefix.write_bytes(data[:length])
        _, out, message = read(prefix)
        assert str(prefix) in message, length
        assert out.GetNumberOfPoints() == 0, length
    prefix.write_bytes(data)
    assert read(prefix)[2] == ""


@pytest.mark.parametrize(
    "content, fragment",
    [(b"", "too short"), (b"not an OpenEXR file at all", "wrong magic number")],
)
def test_bad_files(tmp_path, content, fragment):
    path = tmp_path / "bad.exr"
    path.write_bytes(content)
    _, out, message = read(path)
    assert fragment in message and str(path) in message
    assert out.GetNumberOfPoints() == 0
    assert vtkbtf.vtkBTFSampleReader().CanReadFile(str(path)) == 0


def test_a_plain_exr_is_not_a_sample(tmp_path):
    # Our file with the tag's name patched: still a valid OpenEXR file, but
    # no longer a vtkbtf sample.
    sample, _ = make_sample(2, 2, seed=4)
    path = tmp_path / "sample.exr"
    assert write(sample, path)[0] == 1
    assert vtkbtf.vtkBTFSampleReader().CanReadFile(str(path)) == 1
    patched = tmp_path / "patched.exr"
    patched.write_bytes(path.read_bytes().replace(b"vtkbtfFormat\0", b"vtkbtfFormaX\0"))
    _, _, message = read(patched)
    assert "without the vtkbtfFormat tag" in message
    _, _, message = read(tmp_path / "missing.exr")
    assert "does not exist" in message


def test_failed_writes_leave_no_file(tmp_path):
    sample, btf = make_sample(3, 3, seed=5)
    ok, message = write(sample, tmp_path / "no-such-dir" / "s.exr")
    assert ok == 0 and "cannot create a temporary file" in message
    assert os.listdir(tmp_path) == []

    btf[3 * 3 * 7 + 4, 1] = np.inf  # image 7, texel (1, 1), channel 1
    ok, message = write(sample, tmp_path / "inf.exr")
    assert ok == 0 and "non-finite value (inf) at texel (1, 1), image 7, channel 1" in message
    assert os.listdir(tmp_path) == []

    btf[3 * 3 * 7 + 4, 1] = 1e5
    ok, message = write(sample, tmp_path / "big.exr", half=True)
    assert ok == 0 and "overflows a half" in message
    assert os.listdir(tmp_path) == []

    sample.GetFieldData().RemoveArray("ViewDirections")
    ok, message = write(sample, tmp_path / "invalid.exr")
    assert ok == 0 and "ViewDirections" in message
    assert os.listdir(tmp_path) == []

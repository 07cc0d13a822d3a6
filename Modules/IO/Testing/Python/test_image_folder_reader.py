"""vtkBTFImageFolderReader from Python on folders of tiny images."""

import math

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

import vtkbtf

W, H = 5, 3


def srgb_to_linear(v):
    c = np.asarray(v, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def write_png(path, pixels):
    """pixels: (H, W, C) uint8 or uint16, row 0 = VTK's y = 0 (the bottom)."""
    image = vtkImageData()
    image.SetDimensions(W, H, 1)
    flat = np.ascontiguousarray(pixels.reshape(H * W, -1))
    array = numpy_support.numpy_to_vtk(flat, deep=True)
    image.GetPointData().SetScalars(array)
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(str(path))
    writer.Write()


def write_exr(path, rgb):
    """A one-image sample file: an RGB float OpenEXR that OpenImageIO reads."""
    sample = vtkImageData()
    assert vtkbtf.vtkBTFSample.Allocate(sample, W, H, 1)
    numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample))[:] = rgb.reshape(-1, 3)
    for name in ("ViewDirections", "LightDirections"):
        d = numpy_support.numpy_to_vtk(np.array([[0.0, 0.0, 1.0]]), deep=True)
        d.SetName(name)
        sample.GetFieldData().AddArray(d)
    writer = vtkbtf.vtkBTFSampleWriter()
    writer.SetInputData(sample)
    writer.SetFileName(str(path))
    assert writer.Write() == 1


class Errors:
    def __init__(self, algorithm):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, message):
            self.messages.append(message)

        # The observer needs the decorated function itself, not a method.
        self.callback = on_error
        for obj in (algorithm, algorithm.GetExecutive()):
            obj.AddObserver("ErrorEvent", on_error)


def read(folder, **settings):
    reader = vtkbtf.vtkBTFImageFolderReader()
    errors = Errors(reader)
    reader.SetDirectoryName(str(folder))
    for key, value in settings.items():
        getattr(reader, "Set" + key)(value)
    reader.Update()
    return reader, reader.GetOutput(), "".join(errors.messages)


def btf(sample):
    return numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample)).reshape(-1, H, W, 3)


def direction(theta, phi):
    t, p = math.radians(theta), math.radians(phi)
    return [math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)]


def test_png_folder_decodes_srgb_exactly(tmp_path):
    rng = np.random.default_rng(7)
    rgb8 = rng.integers(0, 256, (H, W, 3), dtype=np.uint8)
    rgb8[0, 0] = [0, 10, 255]  # both branches of the curve and the ends
    grey8 = rng.integers(0, 256, (H, W, 1), dtype=np.uint8)
    rgb16 = rng.integers(0, 65536, (H, W, 3), dtype=np.uint16)
    # Lights (0, 0) and (30, 45); views (20, 0) and (20, 90.5); UTIA's
    # zero-padded names and plain ones mixed.
    files = {
        "tl000_pl000_tv020_pv000.png": rgb8,
        "tl0_pl0_tv20_pv90.5.png": grey8,
        "x_tl30_pl45_tv20_pv0_y.png": rgb16,
        "tl30_pl45_tv20_pv90.5.png": rgb8[::-1].copy(),
    }
    for name, pixels in files.items():
        write_png(tmp_path / name, pixels)
    (tmp_path / "notes.txt").write_text("ignored")

    reader, out, message = read(tmp_path)
    assert message == ""
    assert out.GetDimensions() == (W, H, 4)
    assert reader.GetNumberOfIgnoredFiles() == 1
    assert vtkbtf.vtkBTFSample.Validate(out) == ""
    names = [reader.GetImageFileName(k).split("/")[-1] for k in range(4)]
    assert names == list(files)  # sorted by (theta_l, phi_l, theta_v, phi_v)

    values = btf(out)
    expected = [
        srgb_to_linear(rgb8 / 255.0),
        srgb_to_linear(np.repeat(grey8, 3, axis=2) / 255.0),
        srgb_to_linear(rgb16 / 65535.0),
        srgb_to_linear(rgb8[::-1] / 255.0),
    ]
    for k in range(4):
        assert np.array_equal(values[k], expected[k].astype(np.float32)), k
    assert list(values[0, 0, 0]) == [0.0, np.float32(10 / 255 / 12.92), 1.0]

    views = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("ViewDirections"))
    lights = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("LightDirections"))
    angles = [(0, 0, 20, 0), (0, 0, 20, 90.5), (30, 45, 20, 0), (30, 45, 20, 90.5)]
    for k, (tl, pl, tv, pv) in enumerate(angles):
        assert np.allclose(lights[k], direction(tl, pl), rtol=0, atol=1e-15)
        assert np.allclose(views[k], direction(tv, pv), rtol=0, atol=1e-15)

    _, scaled, _ = read(tmp_path, Scale=4.0)
    assert np.array_equal(btf(scaled)[0], (expected[0] * 4.0).astype(np.float32))


def test_exr_folder_is_linear(tmp_path):
    rng = np.random.default_rng(8)
    images = [rng.normal(0.5, 2.0, (H, W, 3)).astype(np.float32) for _ in range(2)]
    write_exr(tmp_path / "tl10_pl0_tv0_pv0.exr", images[1])
    write_exr(tmp_path / "tl0_pl0_tv0_pv0.exr", images[0])
    _, out, message = read(tmp_path)
    assert message == ""
    assert np.array_equal(btf(out), np.stack(images))


def test_missing_and_mismatched_images(tmp_path):
    grey = np.full((H, W, 1), 128, dtype=np.uint8)
    for name in ("tl0_pl0_tv0_pv0.png", "tl0_pl0_tv10_pv0.png", "tl15_pl0_tv0_pv0.png"):
        write_png(tmp_path / name, grey)
    _, out, message = read(tmp_path)
    assert "no image for the light (theta 15, phi 0) and the view (theta 10, phi 0)" in message
    assert out.GetNumberOfPoints() == 0
    _, out, message = read(tmp_path, RequireAllPairs=False)
    assert message == "" and out.GetDimensions() == (W, H, 3)

    image = vtkImageData()
    image.SetDimensions(W + 2, H, 1)
    image.AllocateScalars(3, 1)  # VTK_UNSIGNED_CHAR
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(str(tmp_path / "tl15_pl0_tv10_pv0.png"))
    writer.Write()
    _, out, message = read(tmp_path)
    assert "tl15_pl0_tv10_pv0.png' is 7 x 3, but" in message
    assert out.GetNumberOfPoints() == 0


def test_missing_folder(tmp_path):
    _, out, message = read(tmp_path / "nowhere")
    assert "does not exist" in message and str(tmp_path / "nowhere") in message
    assert out.GetNumberOfPoints() == 0
    _, _, message = read(tmp_path)
    assert "no file is named like" in message

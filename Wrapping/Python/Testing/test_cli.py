"""The command line's subcommands on tiny inputs (generate, factorize,
render, inspect), checked against the same work done through the library;
bad arguments (exit 2, one line, no traceback); failures during the work
(exit 1, one line); progress lines; and the installed entry point."""

import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

import vtkbtf
from vtkbtf import cli, commands, meshes, progress, rendering

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(vtkbtf.__file__)))
SCRIPT = os.environ.get("VTKBTF_SCRIPT") or os.path.join(PACKAGE_DIR, "..", "..", "..", "bin", "vtkbtf")
TINY = ["--size", "16", "--grid", "4", "--rays", "1"]


def run(*args, env=None):
    """The installed-style entry point, without PYTHONPATH: it finds the
    package relative to itself."""
    environment = dict(os.environ if env is None else env)
    environment.pop("PYTHONPATH", None)
    return subprocess.run([SCRIPT, *map(str, args)], capture_output=True, text=True,
                          env=environment, timeout=120)


def call(capsys, *args):
    """The command line in this process, without progress: (exit status,
    stdout, stderr)."""
    status = cli.main([str(a) for a in args] + ["--progress", "off"], prog="vtkbtf")
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def ok(result):
    assert result.returncode == 0, result.stderr
    return result.stdout


def read_sample(path):
    reader = vtkbtf.vtkBTFSampleReader()
    reader.SetFileName(str(path))
    reader.Update()
    sample = vtkImageData()
    sample.DeepCopy(reader.GetOutput())
    return sample


def read_model(path):
    return commands.read_model(str(path), progress.Monitor("off"))


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """A tiny hole sample and its 5-term int8 model, made by the command."""
    folder = tmp_path_factory.mktemp("cli")
    sample, model = folder / "hole.exr", folder / "hole-model.exr"
    out = ok(run("generate", sample, "--pattern", "hole", "--seed", "7", *TINY,
                 "--progress", "off"))
    assert out.startswith(f"{sample}: hole, 16 x 16 texels, 256 images")
    out = ok(run("factorize", sample, model, "--terms", "5", "--quantization", "int8",
                 "--method", "exact", "--progress", "off"))
    assert "factorized (exact, per-channel, asked for 5 terms): 5 terms per channel" in out
    return folder, sample, model


def test_generate_writes_what_the_source_makes(files):
    _, path, _ = files
    source = commands.height_field_source("hole", 16, 4, 1, 7)
    source.Update()
    written = read_sample(path)
    assert written.GetDimensions() == (16, 16, 256)
    assert vtkbtf.grid_resolution(written) == (4, 4, 4, 4)
    # Bit for bit the source's output with these pattern, size, grid, rays
    # and seed; another seed places the rays elsewhere.
    assert np.array_equal(vtkbtf.sample_array(written), vtkbtf.sample_array(source.GetOutput()))
    source.SetSeed(8)
    source.Update()
    assert not np.array_equal(vtkbtf.sample_array(written), vtkbtf.sample_array(source.GetOutput()))


def test_factorize_writes_the_quantized_factorization(files):
    _, sample_path, model_path = files
    model = read_model(model_path)
    assert model.GetNumberOfTerms() == 5
    assert model.GetQuantization() == vtkbtf.vtkBTFModel.Int8
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(read_sample(sample_path))
    factorize.SetMethodToExact()
    factorize.SetNumberOfTerms(5)
    quantize = vtkbtf.vtkBTFQuantize()
    quantize.SetInputConnection(factorize.GetOutputPort())
    quantize.SetQuantizationToInt8()
    quantize.Update()
    expected = quantize.GetOutput()
    assert np.array_equal(vtkbtf.geometry_maps(model), vtkbtf.geometry_maps(expected))
    assert np.array_equal(vtkbtf.pafs(model), vtkbtf.pafs(expected))


def test_factorize_with_an_error_budget_takes_the_fewest_terms(files, capsys):
    folder, sample_path, _ = files
    path = folder / "budget.exr"
    status, out, _ = call(capsys, "factorize", sample_path, path, "--error-budget", "0.05",
                          "--max-terms", "30")
    assert status == 0
    model = read_model(path)
    n = model.GetNumberOfTerms()
    assert f"{n} terms per channel" in out
    # e(N) <= budget < e(N - 1) in the worst channel (the spectra in the
    # file against their TotalEnergy).
    energy = model.GetFieldData().GetArray("TotalEnergy")
    spectra = vtkbtf.spectra(model)

    def worst(terms):
        return max((energy.GetValue(c) - float(np.sum(s[:terms] ** 2))) / energy.GetValue(c)
                   for c, s in enumerate(spectra))

    assert 1 < n < 30 and worst(n) <= 0.05 < worst(n - 1)


def test_factorize_reparameterizes_irregular_samples(tmp_path, capsys):
    # An image folder: 2 lights x 2 views of 3 x 2 PNGs (irregular
    # directions, as every folder is read).
    rng = np.random.default_rng(5)
    for tl in (0, 40):
        for tv in (10, 60):
            image = vtkImageData()
            image.SetDimensions(3, 2, 1)
            pixels = rng.integers(0, 256, (6, 3), dtype=np.uint8)
            image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(pixels, deep=True))
            writer = vtkPNGWriter()
            writer.SetFileName(str(tmp_path / f"tl{tl}_pl0_tv{tv}_pv90.png"))
            writer.SetInputData(image)
            writer.Write()
    path = tmp_path / "model.exr"
    status, out, _ = call(capsys, "factorize", tmp_path, path, "--grid", "2", "--terms", "2",
                          "--colour", "decorrelated")
    assert status == 0
    assert "3 x 2 texels, 4 images, irregular directions" in out
    assert "reparameterized onto the grid 2 x 2 x 2 x 2" in out
    model = read_model(path)
    assert vtkbtf.grid_resolution(model) == (2, 2, 2, 2)
    assert (model.GetWidth(), model.GetHeight(), model.GetNumberOfTerms()) == (3, 2, 2)
    assert model.GetColorModel() == vtkbtf.vtkBTFModel.LinearTransform


def test_ubo2014_files_and_image_folders(tmp_path, capsys):
    # A tiny DFMF file from the UBO2014 reader's tests: 3 x 2 texels, 2
    # views x 3 lights.
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "Modules", "IO",
                                    "Testing", "Python"))
    from test_ubo2014_reader import IMAGES, dfmf, factors

    rng = np.random.default_rng(2)
    path = tmp_path / "tiny.btf"
    path.write_bytes(dfmf([("f4",) + factors(rng, np.float32, IMAGES, 2) for _ in range(3)]))
    assert cli.main(["inspect", str(path), "--json", "--progress", "off"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["kind"] == "ubo2014" and info["texels"] == [3, 2]
    assert (info["views"], info["lights_per_view"], info["images"]) == (2, 3, 6)
    model = tmp_path / "model.exr"
    assert cli.main(["factorize", str(path), str(model), "--grid", "2", "--terms", "2",
                     "--progress", "off"]) == 0
    assert "reparameterized onto the grid 2 x 2 x 2 x 2" in capsys.readouterr().out
    assert vtkbtf.grid_resolution(read_model(model)) == (2, 2, 2, 2)
    # An image folder: the images its names announce.
    folder = tmp_path / "images"
    folder.mkdir()
    image = vtkImageData()
    image.SetDimensions(4, 3, 1)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(np.zeros((12, 3), np.uint8)))
    for name in ("tl0_pl0_tv0_pv0.png", "tl30_pl0_tv0_pv0.png", "readme.txt"):
        writer = vtkPNGWriter()
        writer.SetFileName(str(folder / name))
        writer.SetInputData(image)
        writer.Write()
    assert cli.main(["inspect", str(folder), "--json", "--progress", "off"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["kind"] == "folder" and info["texels"] == [4, 3]
    assert info["images"] == 2 and info["ignored_files"] == 1


def test_render_is_the_mapper_frame(files, read_png):
    folder, _, model_path = files
    path = folder / "patch.png"
    out = ok(run("render", model_path, path, "--surface", "patch", "--size", "64", "48",
                 "--terms", "3", "--light", "0.2", "0.1", "1", "--exposure", "2",
                 "--progress", "off"))
    assert out.strip().endswith("3 of the model's 5 terms, 1 light")
    image = read_png(path)
    make, eye, focal = rendering.SURFACES["patch"]
    expected, terms = rendering.render_frame(read_model(model_path), make(), eye, focal,
                                             [(0.2, 0.1, 1.0)], 3, (64, 48), 2.0)
    assert terms == 3
    assert image.shape == (48, 64, 3)
    assert np.array_equal(image, expected)
    background = np.round(np.array([0.12, 0.12, 0.15]) * 255)
    assert np.abs(image.reshape(-1, 3) - background).max(axis=1).max() > 20


OBJ = """# a 2 x 2 quad grid with texture coordinates
v 0 0 0
v 1 0 0
v 2 0 0
v 0 1 0.2
v 1 1 0.2
v 2 1 0.2
vt 0 0
vt 0.5 0
vt 1 0
vt 0 1
vt 0.5 1
vt 1 1
f 1/1 2/2 5/5 4/4
f 2/2 3/3 6/6 5/5
"""

OFF = """OFF
# the same quads, no texture coordinates
6 2 0
0 0 0
1 0 0
2 0 0
0 1 0.2
1 1 0.2
2 1 0.2
4 0 1 4 3
4 1 2 5 4
"""


def test_render_meshes(files, tmp_path, capsys, read_png):
    _, _, model_path = files
    (tmp_path / "quads.obj").write_text(OBJ)
    (tmp_path / "quads.off").write_text(OFF)
    for mesh, extra in (("quads.obj", []), ("quads.off", ["--tcoords", "plane"])):
        path = tmp_path / (mesh + ".png")
        status, _, err = call(capsys, "render", model_path, path, "--mesh", tmp_path / mesh,
                              "--size", "40", "30", "--light", "0", "0", "1", "--view-up", "0",
                              "1", "0", *extra)
        assert status == 0, err
        image = read_png(path)
        assert image.shape == (30, 40, 3)
        # The quads fill the middle of the frame.
        assert image[15, 20].max() > image[0, 0].max()
    # Without texture coordinates: one line, exit 1.
    status, _, err = call(capsys, "render", model_path, tmp_path / "no.png", "--mesh",
                          tmp_path / "quads.off")
    assert status == 1
    assert err == (f"vtkbtf: error: {tmp_path / 'quads.off'}: the mesh has no texture "
                   "coordinates; make some with --tcoords plane, sphere or cylinder\n")
    assert not (tmp_path / "no.png").exists()


def test_off_reader(tmp_path):
    path = tmp_path / "st.off"
    path.write_text("STOFF\n4 2 0\n0 0 0 0.25 0.5\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1 # a comment\n"
                    "3 0 1 2\n3 0 2 3 0.5 0.5 0.5\n")
    mesh = meshes.read_off(str(path))
    assert mesh.GetNumberOfPoints() == 4 and mesh.GetNumberOfPolys() == 2
    assert mesh.GetPointData().GetTCoords().GetTuple2(0) == (0.25, 0.5)
    ids = mesh.GetPolys().GetData()
    assert [int(ids.GetValue(i)) for i in range(ids.GetNumberOfValues())] == [3, 0, 1, 2, 3, 0, 2, 3]
    path.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
    with pytest.raises(ValueError, match="line 6: bad face"):
        meshes.read_off(str(path))


def test_inspect(files, capsys):
    _, sample_path, model_path = files
    info = json.loads(ok(run("inspect", model_path, "--json")))
    model = read_model(model_path)
    assert info["kind"] == "model" and info["terms"] == 5 and info["quantization"] == "int8"
    assert info["texels"] == [16, 16] and info["images"] == 256
    assert info["angular_grid"] == [4, 4, 4, 4] and info["colour_model"] == "RGB"
    assert info["spectrum_head"]["G"] == list(vtkbtf.spectra(model)[1][:8])
    assert info["file_bytes"] == os.path.getsize(model_path)
    assert info["float32_sample_bytes"] == 16 * 16 * 256 * 3 * 4
    assert cli.main(["inspect", str(model_path), "--progress", "off"]) == 0
    text = capsys.readouterr().out
    assert re.search(r"^  terms +5 per channel$", text, re.M)
    assert re.search(r"^  quantization +int8$", text, re.M)
    assert cli.main(["inspect", str(sample_path), "--json", "--progress", "off"]) == 0
    info = json.loads(capsys.readouterr().out)
    values = vtkbtf.sample_array(read_sample(sample_path))
    assert info["kind"] == "sample" and info["pixel_type"] == "float32"
    assert info["values"]["max"] == float(values.max())
    assert info["values"]["mean"] == pytest.approx(float(values.mean(dtype=np.float64)))


def test_progress_lines_in_a_pipe(files, tmp_path):
    _, sample_path, _ = files
    result = run("factorize", sample_path, tmp_path / "m.exr", "--terms", "2")
    assert result.returncode == 0
    # stderr is a pipe: plain lines, one closing line per stage.
    lines = result.stderr.splitlines()
    assert "\r" not in result.stderr
    for stage in ("reading hole.exr", "factorizing (randomized)", "writing m.exr"):
        assert any(re.fullmatch(re.escape(stage) + r": 100% \(\d+\.\d s\)", l) for l in lines), lines


def test_a_closed_stdout_is_no_traceback(files):
    # `vtkbtf inspect ... | head -1`: the reader closes the pipe early.
    _, _, model_path = files
    environment = dict(os.environ)
    environment.pop("PYTHONPATH", None)
    process = subprocess.Popen([SCRIPT, "inspect", str(model_path), "--progress", "off"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=environment)
    process.stdout.close()
    _, err = process.communicate(timeout=60)
    assert process.returncode == 1 and err == b""


def test_monitor_lines_follow_progress_events(monkeypatch, capsys):
    monkeypatch.setattr(progress, "LINE_INTERVAL", 0.0)
    monitor = progress.Monitor("lines", stream=sys.stdout)
    source = commands.height_field_source("tube", 8, 4, 1, 1)
    monitor.update(source, "generating", "ray tracing")
    lines = capsys.readouterr().out.splitlines()
    percents = [int(l.split(": ")[1].split("%")[0]) for l in lines]
    # The source reports between its lights and views: steps between the
    # first and the closing line, increasing.
    assert lines[-1].startswith("ray tracing: 100% (")
    assert len(percents) > 3 and percents == sorted(percents) and percents[0] == 0


def test_monitor_without_tqdm_falls_back_to_lines(monkeypatch):
    monkeypatch.setattr(progress, "_tqdm", None)
    assert progress.Monitor("bar").mode == "lines"
    assert progress.Monitor("auto").mode == "lines"


def test_monitor_collects_errors_as_one_message(tmp_path):
    reader = vtkbtf.vtkBTFSampleReader()
    reader.SetFileName(str(tmp_path / "missing.exr"))
    with pytest.raises(progress.StageError) as error:
        progress.Monitor("off").update(reader, "reading it")
    # The reader's own message, not the executive's, without VTK's prefix.
    assert str(error.value).startswith(
        f"reading it: Cannot read sample file '{tmp_path / 'missing.exr'}': the file does not exist")
    assert "\n" not in str(error.value)


def test_a_damaged_file_fails_in_one_line(files, tmp_path):
    _, sample_path, _ = files
    damaged = tmp_path / "damaged.exr"
    data = open(sample_path, "rb").read()
    damaged.write_bytes(data[:len(data) * 2 // 3])
    result = run("factorize", damaged, tmp_path / "m.exr", "--progress", "off")
    assert result.returncode == 1
    assert result.stderr.startswith(f"vtkbtf: error: reading {damaged}: ")
    assert len(result.stderr.splitlines()) == 1
    assert not (tmp_path / "m.exr").exists()


# --- bad arguments -----------------------------------------------------------


def bad_cases(folder, sample, model):
    text = folder / "notes.txt"
    text.write_text("not a BTF\n")
    return [
        (["generate", folder / "a.exr", "--size", "0"], "argument --size: must be at least 1, not 0"),
        (["generate", folder / "a.exr", "--size", "-3"], "argument --size: must be at least 1"),
        (["generate", folder / "a.exr", "--grid", "x"], "argument --grid: not an integer: 'x'"),
        (["generate", folder / "a.exr", "--rays", "0"], "argument --rays: must be at least 1"),
        (["generate", folder / "a.exr", "--seed", "-1"], "argument --seed: must be in [0, 4294967295]"),
        (["generate", folder / "a.exr", "--seed", "4294967296"], "argument --seed: must be in"),
        (["generate", folder / "a.exr", "--pattern", "user"], "argument --pattern: invalid choice"),
        (["generate", folder], "is a folder, not a file"),
        (["generate", text / "a.exr"], "is not a folder"),
        (["generate", folder / "missing" / "a.exr"], "is not a folder"),
        (["generate", folder / "a.png"], "the file name must end in .exr"),
        (["factorize", folder / "missing.exr", folder / "m.exr"], "missing.exr: no such file or folder"),
        (["factorize", sample, folder / "m.exr", "--terms", "0"], "argument --terms: must be at least 1"),
        (["factorize", sample, folder / "m.exr", "--terms", "3", "--error-budget", "0.1"],
         "not allowed with argument"),
        (["factorize", sample, folder / "m.exr", "--error-budget", "1.5"], "must be between 0 and 1"),
        (["factorize", sample, folder / "m.exr", "--max-terms", "9"], "--max-terms: only with --error-budget"),
        (["factorize", model, folder / "m.exr"], "is a model file, not a sample"),
        (["factorize", text, folder / "m.exr"], "is neither a vtkbtf sample file"),
        (["factorize", sample, sample], "the output would overwrite the input"),
        (["render", sample, folder / "r.png"], "is not a vtkbtf model file"),
        (["render", model, folder / "r.png", "--size", "0", "10"], "argument --size: must be at least 1"),
        (["render", model, folder / "r.png", "--terms", "0"], "argument --terms: must be at least 1"),
        (["render", model, folder / "r.exr"], "must end in .png"),
        (["render", model, folder / "r.png", "--mesh", text], "not a mesh file this reads"),
        (["render", model, folder / "r.png", "--tcoords", "plane"], "--tcoords: only with --mesh"),
        (["render", model, folder / "r.png", "--exposure", "nan"], "argument --exposure: must be finite"),
        (["render", model, folder / "r.png", "--view-up", "0", "0", "0"], "--view-up: must not be zero"),
        (["render", model, folder / "r.png", "--light", "0", "0", "0"], "--light: must not be zero"),
        (["inspect", folder / "missing.exr"], "no such file or folder"),
        (["inspect", text], "is neither a vtkbtf sample or model file"),
        (["main", "--output", text], "is a file, not a folder"),
        (["main", "--terms", "0"], "argument --terms: must be at least 1"),
        (["main", "--patterns", "hole", "--factorize", "weave"], "--factorize: weave is not among --patterns"),
        (["main", "--patterns", "hole", "--render", "tube"], "--render: tube not among --patterns"),
        (["main", "--patterns", "hole", "--synthesize", "weave"],
         "--synthesize: weave not among --patterns"),
        (["main", "--synthesis-vertices", "0"], "argument --synthesis-vertices: must be at least 1"),
        (["nonsense"], "invalid choice: 'nonsense'"),
    ]


def test_bad_arguments_exit_2_with_one_line(files, capsys):
    folder, sample, model = files
    before = sorted(os.listdir(folder))
    for argv, fragment in bad_cases(folder, sample, model):
        with pytest.raises(SystemExit) as exit_status:
            cli.main([str(a) for a in argv], prog="vtkbtf")
        captured = capsys.readouterr()
        assert exit_status.value.code == 2, argv
        assert captured.out == "", argv
        lines = captured.err.splitlines()
        assert len(lines) == 1 and lines[0].startswith("vtkbtf"), (argv, captured.err)
        assert ": error: " in lines[0] and fragment in lines[0], (argv, lines[0])
    assert sorted(os.listdir(folder)) == sorted(before + ["notes.txt"])


def test_bad_arguments_from_the_shell(files):
    folder, sample, _ = files
    result = run("render", sample, folder / "r.png")
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr == (f"vtkbtf render: error: argument model: {sample}: is not a vtkbtf "
                             "model file (see vtkbtf render --help)\n")


def test_help_shows_defaults(capsys):
    for command, default in (("generate", "(default: 128)"), ("factorize", "(default: randomized)"),
                             ("render", "(default: torus)"), ("main", "(default: build/main)"),
                             ("synthesize", "(default: 250000)")):
        with pytest.raises(SystemExit) as exit_status:
            cli.main([command, "--help"], prog="vtkbtf")
        assert exit_status.value.code == 0
        assert default in " ".join(capsys.readouterr().out.split()), command


def test_version_and_the_installed_entry_point(tmp_path):
    assert ok(run("--version")).strip() == f"vtkbtf {vtkbtf.__version__} (VTK {vtkbtf.VTK_VERSION})"
    # Installed into a prefix, bin/vtkbtf finds the prefix's package.
    build = os.path.dirname(os.path.dirname(os.path.realpath(SCRIPT)))
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True,
                   capture_output=True, timeout=120)
    installed = prefix / "bin" / "vtkbtf"
    environment = dict(os.environ)
    environment.pop("PYTHONPATH", None)
    # Nothing else on the path holds vtkbtf: it runs the prefix's package.
    result = subprocess.run([installed, "--version"], capture_output=True, text=True,
                            env=environment, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"vtkbtf {vtkbtf.__version__} (VTK {vtkbtf.VTK_VERSION})"
    shutil.rmtree(prefix)

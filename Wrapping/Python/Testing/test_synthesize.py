"""`vtkbtf synthesize` on a small torus (about 3,000 vertices after
retiling, a 32 x 32 weave sample on a 4^4 grid, 4 terms, 16 textons): the
files it writes, the arrays of the synthesized mesh checked against the
same textons and geometry maps computed here through the library, the
report's keys and times, the pictures, the progress lines; every mesh
format read alike; and bad input (exit 2 or 1, one line, no traceback,
nothing written)."""

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import vtkbtf
from vtkbtf import cli, progress, synthesis

SMALL = ["--vertices", "3000", "--max-hausdorff", "0.01", "--size", "32", "--grid", "4",
         "--rays", "1", "--terms", "4", "--textons", "16", "--image-size", "160", "120",
         "--pattern", "weave", "--seed", "3"]
STAGES = ("read", "clean", "retile", "orientation_field", "sample", "factorize", "textons",
          "synthesis", "vertex_shading", "texton_picture", "write")


def command(*args):
    return subprocess.run([sys.executable, "-m", "vtkbtf", *map(str, args)],
                          capture_output=True, text=True, env=os.environ, timeout=300)


def torus_mesh():
    """A triangulated torus: 2,400 points, of which 99 are the seam's
    duplicates."""
    torus = vtkParametricTorus()
    torus.SetRingRadius(1.0)
    torus.SetCrossSectionRadius(0.4)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(torus)
    source.SetUResolution(60)
    source.SetVResolution(40)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def write_off(mesh, path):
    points = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData())
    faces = numpy_support.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    with open(path, "w") as stream:
        stream.write(f"OFF\n{len(points)} {len(faces)} 0\n")
        stream.writelines(f"{x:.9g} {y:.9g} {z:.9g}\n" for x, y, z in points)
        stream.writelines(f"3 {a} {b} {c}\n" for a, b, c in faces)


def write_mesh(mesh, path):
    extension = os.path.splitext(str(path))[1]
    if extension == ".off":
        return write_off(mesh, path)
    writer = {".obj": vtkOBJWriter, ".ply": vtkPLYWriter, ".stl": vtkSTLWriter,
              ".vtp": vtkXMLPolyDataWriter}[extension]()
    writer.SetInputData(mesh)
    writer.SetFileName(str(path))
    assert writer.Write() == 1


@pytest.fixture(scope="module")
def synthesized(tmp_path_factory):
    folder = tmp_path_factory.mktemp("synthesize")
    mesh = folder / "torus.ply"
    write_mesh(torus_mesh(), mesh)
    output = folder / "out"
    result = command("synthesize", mesh, "--output", output, *SMALL, "--progress", "lines")
    assert result.returncode == 0, result.stderr
    return output, result


def test_files_and_report(synthesized):
    output, result = synthesized
    assert sorted(os.listdir(output)) == ["report.json", "weave_synthesized.vtp",
                                          "weave_textons.png", "weave_vertex_lights.png"]
    report = json.loads((output / "report.json").read_text())
    assert report["pattern"] == "weave" and report["terms"] == 4
    assert report["textons"]["count"] == 16
    assert list(report["seconds"]) == list(STAGES)
    assert all(seconds >= 0.0 for seconds in report["seconds"].values())
    mesh = report["mesh"]
    # The parametric seam's duplicate points merged: a closed 59 x 39 grid.
    assert mesh["input_vertices"] == 60 * 40 and mesh["clean"]["vertices"] == 59 * 39
    assert mesh["clean"]["CleanMergedPoints"] == 60 * 40 - 59 * 39
    assert mesh["clean"]["triangles"] == 2 * 59 * 39
    assert abs(mesh["vertices"] - 3000) <= 0.1 * 3000
    assert mesh["retile"]["RetileHausdorffDistance"] < 0.01
    assert mesh["orientation_field"]["OrientationIndexSum"] == 0  # a torus: chi = 0
    # One texel per mean edge by default.
    assert report["texels_per_edge"] == pytest.approx(1.0)
    metrics = report["synthesis"]
    assert metrics["SynthesisLevelSizes"][-1] == mesh["vertices"]
    assert 0.0 <= metrics["SynthesisNeighbourhoodErrorMean"] <= metrics["SynthesisNeighbourhoodErrorP95"]
    assert 0.0 < metrics["SynthesisCoherence"] <= 1.0
    # What stdout lists is what was written.
    for name in ("weave_vertex_lights.png", "weave_textons.png", "weave_synthesized.vtp",
                 "report.json"):
        assert str(output / name) in result.stdout.splitlines()


def test_progress_for_each_stage(synthesized):
    _, result = synthesized
    lines = result.stderr.splitlines()
    for stage in ("reading torus.ply", "torus.ply: cleaning", "torus.ply: retiling to 3000 vertices",
                  "torus.ply: orientation field", "weave: ray tracing", "weave: factorizing",
                  "weave: textons", "weave: synthesis", "weave: vertex shading, light 1",
                  "weave: vertex shading, light 2", "weave: vertex shading, light 3",
                  "writing weave_synthesized.vtp"):
        assert any(re.fullmatch(re.escape(stage) + r": 100% \(\d+\.\d s\)", l) for l in lines), \
            (stage, lines)


def test_the_mesh_carries_the_synthesis(synthesized):
    """SampleCoordinates, TextonLabels and GeometryMaps of every vertex
    agree with the textons and the factorization made here with the same
    settings: labels are t_in at the nearest texel, G' the bilinear G."""
    output, _ = synthesized
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(output / "weave_synthesized.vtp"))
    reader.Update()
    mesh = reader.GetOutput()
    n = mesh.GetNumberOfPoints()
    report = json.loads((output / "report.json").read_text())
    assert n == report["mesh"]["vertices"]

    def point(name):
        array = mesh.GetPointData().GetArray(name)
        assert array is not None, name
        return numpy_support.vtk_to_numpy(array)

    s = point("SampleCoordinates")
    labels = point("TextonLabels")
    g = point("GeometryMaps")
    assert s.shape == (n, 2) and labels.shape == (n,) and g.shape == (n, 3 * 4)
    assert point("Normals").shape == (n, 3) and point("Tangents").shape == (n, 3)
    assert np.all((s >= 0.0) & (s < 32.0))

    monitor, timer = progress.Monitor("off"), synthesis.Timer()
    _, model = synthesis.pattern_model("weave", 32, 4, 1, 3, 4, monitor, timer)
    textons = synthesis.texton_analysis(model, 4, 16, 3, monitor, timer, "weave")
    sample_labels = numpy_support.vtk_to_numpy(
        textons.GetPointData().GetArray("TextonLabels")).reshape(32, 32)
    nearest = np.floor(s + 0.5).astype(int) % 32
    assert np.array_equal(labels, sample_labels[nearest[:, 1], nearest[:, 0]])
    # Many textons are used on the surface, not one everywhere.
    assert len(np.unique(labels)) >= 8

    x0 = np.floor(s).astype(int)
    w = s - x0
    for c in range(3):
        maps = numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).reshape(32, 32, -1)[:, :, :4]

        def at(dx, dy):
            return maps[(x0[:, 1] + dy) % 32, (x0[:, 0] + dx) % 32]

        expected = (((1 - w[:, 0]) * (1 - w[:, 1]))[:, None] * at(0, 0)
                    + (w[:, 0] * (1 - w[:, 1]))[:, None] * at(1, 0)
                    + ((1 - w[:, 0]) * w[:, 1])[:, None] * at(0, 1)
                    + (w[:, 0] * w[:, 1])[:, None] * at(1, 1))
        assert np.max(np.abs(expected - g[:, 4 * c:4 * c + 4])) <= 1e-5 * np.max(np.abs(expected))


def test_pictures(synthesized, read_png):
    output, _ = synthesized
    lights = read_png(output / "weave_vertex_lights.png")
    # Three 160 x 120 panels side by side (sheets.strip: 4-pixel gaps).
    assert lights.shape == (120 + 8, 3 * 160 + 4 * 4, 3)
    background = np.round(np.array([0.12, 0.12, 0.15]) * 255).astype(int)
    panels = [lights[4:124, 4 + i * 164:164 + i * 164].astype(int) for i in range(3)]
    for panel in panels:
        covered = np.abs(panel - background).max(axis=2) > 8
        # The torus covers a good part of the frame, with the material's
        # variation on it (not one colour).
        assert 0.15 < covered.mean() < 0.95
        assert panel[covered].std() > 10.0
    # Each light shows something else.
    assert np.abs(panels[0] - panels[2]).mean() > 5.0
    textons = read_png(output / "weave_textons.png")
    # The sample's texton map (32 texels upscaled to 96) beside the mesh.
    assert textons.shape[0] == 120 + 8 and textons.shape[1] == 96 + 160 + 3 * 4
    sample_map = textons[4 + 120 - 96:124, 4:100].reshape(-1, 3)
    assert len(np.unique(sample_map, axis=0)) >= 8


def test_every_mesh_format_reads_alike(tmp_path):
    """The same torus from each format, cleaned (STL's triangle soup merged
    back): the same vertices and triangles."""
    mesh = torus_mesh()
    monitor = progress.Monitor("off")
    counts = {}
    for extension in (".off", ".obj", ".ply", ".stl", ".vtp"):
        path = tmp_path / f"torus{extension}"
        write_mesh(mesh, path)
        surface = synthesis.read_surface(str(path), monitor)
        clean = vtkbtf.vtkBTFCleanSurface()
        clean.SetInputData(surface)
        clean.Update()
        counts[extension] = (clean.GetOutput().GetNumberOfPoints(),
                             clean.GetOutput().GetNumberOfPolys())
    assert set(counts.values()) == {(59 * 39, 2 * 59 * 39)}, counts


def test_bad_input(tmp_path, capsys):
    good = tmp_path / "torus.off"
    write_mesh(torus_mesh(), good)
    (tmp_path / "torus.xyz").write_text("0 0 0\n")
    # Three triangles on one edge.
    (tmp_path / "fin.off").write_text("OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                      "3 0 1 2\n3 1 0 3\n3 0 1 4\n")
    out = tmp_path / "out"
    cases = [
        (["synthesize", tmp_path / "missing.off", "--output", out], 2,
         "argument mesh: " + str(tmp_path / "missing.off") + ": no such file or folder"),
        (["synthesize", tmp_path / "torus.xyz", "--output", out], 2,
         "not a mesh file this reads (.obj, .ply, .stl, .vtp, .off)"),
        (["synthesize", good], 2, "the following arguments are required: --output"),
        (["synthesize", good, "--output", out, "--vertices", "100", "--edge-length", "0.1"], 2,
         "not allowed with argument"),
        (["synthesize", good, "--output", out, "--scale", "-1"], 2,
         "argument --scale: must be positive"),
        (["synthesize", good, "--output", out, "--direction", "0", "0", "0"], 2,
         "argument --direction: must not be zero"),
        (["synthesize", good, "--output", out, "--view", "0", "1", "0"], 2,
         "argument --view-up: parallel to --view"),
        (["synthesize", tmp_path / "fin.off", "--output", out, "--vertices", "0"], 1,
         "non-manifold"),
    ]
    # From the shell once: one line, no traceback, nothing written.
    result = command(*cases[0][0], "--progress", "off")
    assert result.returncode == 2 and result.stdout == ""
    assert result.stderr.splitlines() == [
        "python3 -m vtkbtf synthesize: error: argument mesh: " + str(tmp_path / "missing.off")
        + ": no such file or folder (see python3 -m vtkbtf synthesize --help)"]
    for argv, status, fragment in cases:
        try:
            code = cli.main([str(a) for a in argv] + ["--progress", "off"], prog="vtkbtf")
        except SystemExit as exit_status:
            code = exit_status.code
        captured = capsys.readouterr()
        assert code == status, (argv, captured.err)
        lines = captured.err.splitlines()
        assert len(lines) == 1 and "error: " in lines[0] and fragment in lines[0], (argv, lines)
        assert captured.out == ""
        assert not out.exists() or not os.listdir(out), argv


def test_a_scale_below_half_a_texel_per_edge(tmp_path, capsys):
    """The synthesis refuses the scale (exit 1, its message, no report)."""
    path = tmp_path / "torus.off"
    write_mesh(torus_mesh(), path)
    code = cli.main(["synthesize", str(path), "--output", str(tmp_path / "out"), "--vertices", "0",
                     "--size", "16", "--grid", "4", "--rays", "1", "--terms", "2", "--textons",
                     "4", "--scale", "0.01", "--progress", "off"], prog="vtkbtf")
    # (After a warning of the orientation field: the user direction is
    # along the normal at a vertex.)
    lines = capsys.readouterr().err.splitlines()
    assert code == 1
    assert lines[-1].startswith("vtkbtf: error: hole: surface synthesis: Scale 0.01 makes the "
                                "mean edge"), lines
    assert all(line.startswith("warning: ") for line in lines[:-1]), lines
    assert not (tmp_path / "out" / "report.json").exists()

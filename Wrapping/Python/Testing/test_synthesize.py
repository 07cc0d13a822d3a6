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
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataTangents, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import vtkbtf
from vtkbtf import cli, commands, meshes, progress, synthesis

SMALL = ["--vertices", "3000", "--max-hausdorff", "0.01", "--size", "32", "--grid", "4",
         "--rays", "1", "--terms", "4", "--textons", "16", "--image-size", "160", "120",
         "--pattern", "weave", "--seed", "3", "--atlas-size", "256"]
STAGES = ("read", "atlas", "clean", "retile", "orientation_field", "orientation_transfer",
          "write_atlas", "sample", "factorize", "textons", "synthesis", "vertex_shading",
          "texton_picture", "write", "splat", "mapper_rendering", "write_model")
FILES = ["report.json", "torus_atlas.vtp", "weave_atlas_model.exr", "weave_mapper_lights.png",
         "weave_mapper_progressive.png", "weave_synthesized.vtp", "weave_textons.png",
         "weave_vertex_lights.png"]
# The least PSNR (dB) of the mapper's pictures against the per-vertex
# shading on the small torus: about 23 to 28 dB with the pipeline right;
# with the tangents turned by 90 degrees, tangents from the atlas's
# coordinates, the pattern's own maps instead of the splatted ones, or
# constant maps, at most about 19 dB (each light).
PSNR_BOUND = 21.0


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
    assert sorted(os.listdir(output)) == FILES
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
    atlas = report["atlas"]
    assert atlas["texture_size"] == 256 and atlas["gutter"] == synthesis.ATLAS_GUTTER
    assert atlas["AtlasCharts"] >= 2 and 0.2 < atlas["AtlasUtilization"] < 1.0
    assert 1.0 <= atlas["AtlasStretchL2"] < 1.1
    assert atlas["OrientationTransferMaximumDistance"] < 0.02
    splat = report["splat"]
    assert splat["texture_size"] == [256, 256]
    assert splat["SplatReadbackError"] < 0.05 and splat["SplatCoverage"] > 0.9
    frame = report["mapper_frame"]
    assert len(frame["milliseconds"]) == synthesis.FRAMES and frame["terms"] == 4
    assert frame["milliseconds_median"] == pytest.approx(np.median(frame["milliseconds"]), abs=1e-3)
    assert frame["frames_per_second"] > 0.0 and frame["lights"] == 3
    assert report["mapper_progressive_terms"] == [1, 2, 4, 4]  # N = 5 and 10 clamped to 4
    assert min(report["mapper_vs_vertex_psnr_db"]) >= PSNR_BOUND, report["mapper_vs_vertex_psnr_db"]
    assert all(n > 0.15 * 160 * 120 for n in report["mapper_vs_vertex_covered_pixels"])
    # What stdout lists is what was written.
    for name in FILES:
        assert str(output / name) in result.stdout.splitlines()


def test_progress_for_each_stage(synthesized):
    _, result = synthesized
    lines = result.stderr.splitlines()
    for stage in ("reading torus.ply", "torus.ply: atlas (256 texels)", "torus.ply: cleaning",
                  "torus.ply: retiling to 3000 vertices", "torus.ply: orientation field",
                  "torus.ply: orientation transfer", "writing torus_atlas.vtp",
                  "weave: ray tracing", "weave: factorizing",
                  "weave: textons", "weave: synthesis", "weave: vertex shading, light 1",
                  "weave: vertex shading, light 2", "weave: vertex shading, light 3",
                  "writing weave_synthesized.vtp", "weave: splatting (256 texels)",
                  "weave: GPU mapper", "writing weave_atlas_model.exr"):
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


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    mesh = vtkPolyData()
    mesh.ShallowCopy(reader.GetOutput())
    return mesh


def small_model():
    """The weave model of SMALL, made here through the library."""
    return synthesis.pattern_model("weave", 32, 4, 1, 3, 4, progress.Monitor("off"),
                                   synthesis.Timer())[1]


def panels(strip, count, width=160, height=120, gap=4):
    """The panels of a sheets.strip picture."""
    return [strip[gap:gap + height, gap + i * (width + gap):gap + i * (width + gap) + width]
            for i in range(count)]


def test_the_atlas_and_the_model_are_the_librarys(synthesized):
    """torus_atlas.vtp is vtkBTFAtlas's atlas of the mesh with the field of
    the synthesized mesh carried by vtkBTFTransferOrientation; the model
    file reads back equal to vtkBTFSplatGeometryMaps's splat of the
    synthesized mesh's G' into that atlas, with the pattern's PAFs."""
    output, _ = synthesized
    report = json.loads((output / "report.json").read_text())
    atlas = read_vtp(output / "torus_atlas.vtp")
    surface = read_vtp(output / "weave_synthesized.vtp")
    monitor = progress.Monitor("off")
    charted = vtkbtf.vtkBTFAtlas()
    charted.SetInputData(synthesis.read_surface(str(output.parent / "torus.ply"), monitor))
    charted.SetTextureSize(256)
    charted.SetGutter(synthesis.ATLAS_GUTTER)
    charted.Update()
    expected = charted.GetOutput()
    assert atlas.GetNumberOfPoints() == expected.GetNumberOfPoints() == report["atlas"]["vertices"]

    def array(mesh, name, cells=False):
        data = mesh.GetCellData() if cells else mesh.GetPointData()
        assert data.GetArray(name) is not None, name
        return numpy_support.vtk_to_numpy(data.GetArray(name))

    uv = array(atlas, "TCoords")
    assert np.array_equal(uv, array(expected, "TCoords"))
    assert uv.min() > 0.0 and uv.max() < 1.0
    charts = array(atlas, "ChartId", cells=True)
    assert charts.max() + 1 == report["atlas"]["AtlasCharts"]
    transfer = vtkbtf.vtkBTFTransferOrientation()
    transfer.SetInputData(expected)
    transfer.SetSourceData(surface)
    transfer.SetMaximumDistance(0.02)
    transfer.Update()
    for name in ("Normals", "Tangents", "Bitangents"):
        assert np.allclose(array(atlas, name), array(transfer.GetOutput(), name), atol=1e-6), name
    tangents, normals = array(atlas, "Tangents"), array(atlas, "Normals")
    assert np.abs(np.linalg.norm(tangents, axis=1) - 1.0).max() < 1e-5
    assert np.abs((tangents * normals).sum(axis=1)).max() < 1e-5

    model = small_model()
    written = commands.read_model(str(output / "weave_atlas_model.exr"), monitor)
    splat = vtkbtf.vtkBTFSplatGeometryMaps()
    splat.SetInputData(surface)
    splat.SetAtlasData(atlas)
    splat.SetModelData(model)
    splat.SetTextureSize(256, 256)
    splat.SetMaximumDistance(0.02)
    splat.Update()
    maps = splat.GetOutput()
    assert (written.GetWidth(), written.GetHeight()) == (256, 256)
    assert written.GetNumberOfTerms() == maps.GetNumberOfTerms() == 4
    for c in range(3):
        g = numpy_support.vtk_to_numpy(maps.GetGeometryMaps(c))
        assert np.allclose(numpy_support.vtk_to_numpy(written.GetGeometryMaps(c)), g,
                           rtol=0.0, atol=1e-6 * np.abs(g).max())
        assert np.array_equal(numpy_support.vtk_to_numpy(written.GetPAFs(c)),
                              numpy_support.vtk_to_numpy(model.GetPAFs(c)))
    assert report["splat"]["SplatReadbackError"] == pytest.approx(
        synthesis.field_value(maps, "SplatReadbackError"), rel=1e-6)


def test_the_mapper_against_the_vertex_shading(synthesized, read_png):
    """The mapper's pictures are the atlas mesh and the model file rendered
    by vtkBTFPolyDataMapper under the per-vertex pictures' camera and
    lights; their PSNR against the per-vertex pictures (the report's) is at
    least PSNR_BOUND, and each way of breaking the pipeline (the frame
    turned, tangents from the atlas's coordinates, G' not splatted) falls
    below it. The progressive strip: N = 1, 2, 4, 4 (clamped), labelled."""
    output, _ = synthesized
    report = json.loads((output / "report.json").read_text())
    vertex = panels(read_png(output / "weave_vertex_lights.png"), 3)
    mapper = panels(read_png(output / "weave_mapper_lights.png"), 3)
    psnr = [synthesis.covered_psnr(r, m, synthesis.BACKGROUND)[0] for r, m in zip(vertex, mapper)]
    assert psnr == pytest.approx(report["mapper_vs_vertex_psnr_db"], abs=0.01)
    assert min(psnr) >= PSNR_BOUND

    monitor = progress.Monitor("off")
    atlas = read_vtp(output / "torus_atlas.vtp")
    maps = commands.read_model(str(output / "weave_atlas_model.exr"), monitor)
    camera = synthesis.camera_for(read_vtp(output / "weave_synthesized.vtp"))
    lights = [synthesis.camera_light(camera, d)[1] for d in synthesis.CAMERA_LIGHTS]

    def least_psnr(model, mesh):
        pictures, strip, counts, _ = synthesis.mapper_figures(model, mesh, camera, lights, 4,
                                                              (160, 120), 3.0, 1)
        return min(synthesis.covered_psnr(r, m, synthesis.BACKGROUND)[0]
                   for r, m in zip(vertex, pictures)), pictures, strip, counts

    again, pictures, strip, counts = least_psnr(maps, atlas)
    assert again == pytest.approx(min(psnr), abs=0.05)
    assert counts == [1, 2, 4, 4]
    assert strip.shape == (120 + 8, 4 * 160 + 5 * 4, 3)
    one, two, four, clamped = panels(strip, 4)
    # The label: white text in the upper left corner (about 27 rows), the
    # rest the frame.
    assert (four[-28:, :70] > 200).all(axis=2).sum() > 20
    assert np.array_equal(four[:-34], clamped[:-34])
    assert np.abs(one.astype(int) - four).mean() > 2.0
    assert np.array_equal(four[:-34], pictures[0][:-34])

    turned = vtkPolyData()
    turned.DeepCopy(atlas)
    t = numpy_support.vtk_to_numpy(turned.GetPointData().GetArray("Tangents"))
    b = numpy_support.vtk_to_numpy(turned.GetPointData().GetArray("Bitangents"))
    t[:], b[:] = b.copy(), -t
    assert least_psnr(maps, turned)[0] < PSNR_BOUND
    derived = vtkPolyData()
    derived.DeepCopy(atlas)
    derived.GetPointData().RemoveArray("Bitangents")
    derived.GetPointData().RemoveArray("Tangents")
    tangents = vtkPolyDataTangents()
    tangents.SetInputData(derived)
    tangents.Update()
    assert least_psnr(maps, tangents.GetOutput())[0] < PSNR_BOUND
    # The pattern's own maps at the atlas's coordinates: G' not splatted.
    assert least_psnr(small_model(), atlas)[0] < PSNR_BOUND


def test_render_keeps_the_frames_of_the_atlas_mesh(synthesized, tmp_path, read_png):
    """`vtkbtf render MODEL --mesh ATLAS` draws the atlas mesh in the frame
    it carries (the synthesis's field), not in frames vtkBTFSurfaceFrames
    would derive from its per-chart texture coordinates."""
    output, _ = synthesized
    atlas = read_vtp(output / "torus_atlas.vtp")
    surface = meshes.surface(str(output / "torus_atlas.vtp"), "file", progress.Monitor("off"))
    for name in ("Normals", "Tangents"):
        assert np.array_equal(numpy_support.vtk_to_numpy(surface.GetPointData().GetArray(name)),
                              numpy_support.vtk_to_numpy(atlas.GetPointData().GetArray(name)))
    picture = tmp_path / "atlas.png"
    result = command("render", output / "weave_atlas_model.exr", picture, "--mesh",
                     output / "torus_atlas.vtp", "--size", 64, 48)
    assert result.returncode == 0, result.stderr
    assert read_png(picture).shape == (48, 64, 3)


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
        (["synthesize", good, "--output", out, "--atlas-size", "0"], 2,
         "argument --atlas-size: must be in [1, 32768], not 0"),
        (["synthesize", good, "--output", out, "--atlas-gutter", "65"], 2,
         "argument --atlas-gutter: must be in [0, 64], not 65"),
        (["synthesize", good, "--output", out, "--atlas-size", "8", "--atlas-gutter", "4"], 2,
         "argument --atlas-size: 8 texels leave no room inside a gutter of 4 at the border"),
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


def test_an_atlas_too_small_for_the_charts(tmp_path):
    """Refused by the atlas, before the retiling and the synthesis: exit 1,
    one line that gives the smallest size that works, nothing written; that
    size works and one texel less does not."""
    path = tmp_path / "torus.off"
    write_mesh(torus_mesh(), path)
    out = tmp_path / "out"
    result = command("synthesize", path, "--output", out, *SMALL, "--atlas-size", "12",
                     "--progress", "off")
    assert result.returncode == 1 and result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1, lines
    match = re.fullmatch(r"python3 -m vtkbtf: error: atlas of torus\.off: TextureSize 12 is too "
                         r"small for (\d+) charts with a gutter of 4 texels: the smallest that "
                         r"works is (\d+)", lines[0])
    assert match, lines
    assert not out.exists() or not os.listdir(out)
    smallest = int(match.group(2))
    mesh = synthesis.read_surface(str(path), progress.Monitor("off"))
    for size, works in ((smallest, 1), (smallest - 1, 0)):
        atlas = vtkbtf.vtkBTFAtlas()
        atlas.SetInputData(mesh)
        atlas.SetTextureSize(size)
        atlas.SetGutter(4)
        observer = progress.Monitor("off")
        assert observer.watch(atlas).GetExecutive().Update() == works, size

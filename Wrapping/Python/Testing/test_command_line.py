"""The main job's command line on a tiny sample and a coarsely retiled
bunny: the files it writes (named after the arguments) and what its report
says."""

import json
import os
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader


def png_size(path):
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput().GetDimensions()[:2]


def test_main_job_on_a_tiny_sample(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "vtkbtf", "main", "--output", str(tmp_path), "--size", "16",
         "--grid", "4", "--rays", "1", "--patterns", "hole", "tube", "--factorize", "tube",
         "--synthesis-vertices", "3000", "--synthesis-hausdorff", "0.05", "--synthesis-terms", "4",
         "--synthesis-textons", "16"],
        # No timeout of its own: ctest's bounds it (the bunny's atlas alone
        # takes minutes in the sanitized build).
        capture_output=True, text=True, env=os.environ)
    assert result.returncode == 0, result.stderr
    assert "Table 1 (R channel)" in result.stdout
    report = json.loads((tmp_path / "report.json").read_text())
    assert [s["pattern"] for s in report["samples"]] == ["hole", "tube"]
    for entry in report["samples"]:
        # 4 x 4 views in the columns, 6 lights in the rows, 16 x 16 texels.
        views = len(entry["columns_view_theta_phi_deg"])
        lights = len(entry["rows_light_theta_phi_deg"])
        width, height = png_size(tmp_path / entry["sheet"])
        assert (width, height) == (views * 16 + (views + 1) * 2, lights * 16 + (lights + 1) * 2)
        assert entry["max"] > entry["mean"] > 0.0
    factorization = report["factorization"]
    assert factorization["sample"] == "tube" and factorization["terms"] == 40
    table = factorization["table1"]["G"]
    e = [row["e_percent"] for row in table]
    assert all(a >= b for a, b in zip(e, e[1:])) and 0.0 <= e[-1] < e[0] < 100.0
    lambdas = [row["lambda"] for row in table]
    assert lambdas == sorted(lambdas, reverse=True)
    psnr = report["factorization"]["renderings_psnr"]
    # More terms, closer to the full sample.
    assert psnr["overhead_N40_psnr_db"] > psnr["overhead_N5_psnr_db"] > psnr["overhead_N1_psnr_db"]
    for name in ("tube_factors.png", "tube_renderings.png"):
        assert (tmp_path / name).stat().st_size > 1000
    assert not (tmp_path / "hole_factors.png").exists()
    # The GPU renderings: hole (the only default --render sample generated
    # here) on the patch and the torus, three lights; and the N strip.
    real_time = report["real_time"]
    assert real_time["terms"] == 12
    width, height = png_size(tmp_path / real_time["lights_sheet"])
    assert (width, height) == (3 * 300 + 4 * 4, 2 * (300 + 8) + 4)
    width, height = png_size(tmp_path / real_time["progressive_strip"])
    assert (width, height) == (4 * 300 + 5 * 4, 300 + 8)
    # The synthesis on the bunny: hole (the only default --synthesize
    # sample generated here), factorized once for both its uses.
    hole = report["samples"][0]
    assert hole["factorized_terms"] == 12 and hole["seconds_factorize"] > 0.0
    synthesis = report["synthesis"]
    mesh = synthesis["mesh"]
    assert mesh["input_vertices"] == 37706 and abs(mesh["vertices"] - 3000) <= 300
    assert mesh["retile"]["RetileHausdorffDistance"] < 0.05
    assert [p["pattern"] for p in synthesis["patterns"]] == ["hole"]
    entry = synthesis["patterns"][0]
    assert entry["terms"] == 4
    assert set(entry["seconds"]) == {"factorize", "textons", "synthesis", "vertex_shading",
                                     "texton_picture", "write", "splat", "mapper_rendering"}
    assert set(mesh["seconds"]) == {"read", "atlas", "clean", "retile", "orientation_field",
                                    "orientation_transfer", "write_atlas"}
    width, height = png_size(tmp_path / entry["vertex_lights"])
    assert (width, height) == (3 * 400 + 4 * 4, 400 + 8)
    # Through the atlas (of the whole bunny, 1024 texels) and the GPU
    # mapper: three lights and the N = 1, 2, 4, 4 strip (4 terms), the
    # frame rate, the PSNR against the per-vertex pictures; no model file.
    atlas = synthesis["atlas"]
    assert atlas["file"] == "bunny00_atlas.vtp" and atlas["texture_size"] == 1024
    assert atlas["AtlasCharts"] > 10 and (tmp_path / atlas["file"]).stat().st_size > 100000
    assert png_size(tmp_path / entry["mapper_lights"]) == (3 * 400 + 4 * 4, 400 + 8)
    assert png_size(tmp_path / entry["mapper_progressive"]) == (4 * 400 + 5 * 4, 400 + 8)
    assert entry["mapper_progressive_terms"] == [1, 2, 4, 4]
    assert entry["mapper_frame"]["frames_per_second"] > 0.0
    assert len(entry["mapper_vs_vertex_psnr_db"]) == 3
    # 20.4 dB at the least here; a frame turned by 90 degrees gives about 14-16.
    assert min(entry["mapper_vs_vertex_psnr_db"]) > 18.0
    assert "atlas_model" not in entry and not list(tmp_path.glob("*.exr"))
    assert (tmp_path / entry["textons_picture"]).stat().st_size > 1000
    assert (tmp_path / entry["synthesized_mesh"]).stat().st_size > 1000
    assert not (tmp_path / "data").exists()  # the bunny is not left behind

"""The splatting benchmark (issue 10, item 2): vtkBTFSplatGeometryMaps on
libcgal-demo's bunny00.off (extracted from /usr/share/doc/libcgal-dev/
data.tar.gz into the output folder), all in the same run:

- the atlas: vtkBTFAtlas with its defaults (1024 texels, gutter 2), once;
- the retiled mesh: vtkBTFRetile to --vertices (default 250,000), once
  (its Hausdorff distance reported, not bounded);
- the model: the --pattern height-field sample (64^2 texels, 4^4
  directions, 1 ray per texel) factorized to 12 terms;
- two per-vertex fields G' of 3 x 12 components: `smooth`, sinusoids of
  the position with a wavelength of an eighth of the diagonal, and
  `texture`, the model's own geometry maps projected onto the surface
  (G(s) bilinear and periodic at s = texels-per-edge / mean edge length
  times the position along two axes): the texel-scale content of a
  synthesized G' (one texel per retiled edge, vtkBTFSurfaceSynthesis's
  typical Scale) without the synthesis's time;
- splatting each field into atlas textures of 512, 1024 and 2048 texels
  with both kernels (Gaussian EWA and windowed sinc) at the default
  FootprintScale and Refinements; for the texture-scale field also the
  Gaussian without refinements (Refinements 0, the filter before them) at
  the three sizes, and at 1024 texels the --footprints scales: the
  filter's time, the readback error (the maps read bilinearly at every
  retiled vertex through its nearest atlas triangle's texture coordinates
  against its G', relative RMSE) against the 2 % goal, the off-vertex
  error (the maps read the same way at the centroids of 20,000 retiled
  triangles against the field's own value there, beside the error of the
  retiled mesh's linear interpolation of its vertices' G' there: what no
  reconstruction from the vertices can beat by much, and what a
  reconstruction exact only at the vertices would fail), the seam jump
  against the interior neighbours' jump, and the coverage.

Times are against the retiling's in the same run; wall-clock times suffer
from other load on the machine (the load average is recorded). Writes
splat.json and splat.png (readback error against texture size) into the
output folder.

    scripts/benchmark.sh splat [--vertices N] [--quick]

--quick: 30,000 vertices and textures of 256, 512 and 1024 texels.
"""

import argparse
import json
import os
import time

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticCellLocator

import vtkbtf
from vtkbtf import meshes

import plots  # beside this script
from benchmark_synthesis_common import BUNNY, extract_bunny, field, figure

TERMS = 12
GOAL = 0.02


def timed(algorithm):
    start = time.perf_counter()
    if not algorithm.GetExecutive().Update():
        raise RuntimeError(f"{algorithm.GetClassName()} failed")
    return time.perf_counter() - start


def model_of(pattern):
    source = vtkbtf.vtkBTFHeightFieldSource()
    getattr(source, f"SetPatternTo{pattern.capitalize()}")()
    source.SetTextureSize(64, 64)
    source.SetAngularResolution(4, 4, 4, 4)
    source.SetRaysPerTexel(1)
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    factorize.SetNumberOfTerms(TERMS)
    timed(factorize)
    model = vtkbtf.vtkBTFModel()
    model.ShallowCopy(factorize.GetOutput())
    return model


def smooth_field(points, diagonal):
    """3 x TERMS sinusoids of the position, wavelength diagonal / 8."""
    rng = np.random.default_rng(1)
    directions = rng.normal(size=(3 * TERMS, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    phases = rng.uniform(0, 2 * np.pi, 3 * TERMS)
    k = 2 * np.pi / (diagonal / 8)
    return 1.0 + 0.5 * np.sin(k * points @ directions.T + phases)


def texture_field(points, model, texels_per_unit):
    """The model's geometry maps projected along z, bilinear and periodic
    (texel centres at whole multiples of 1 / texels_per_unit)."""
    x = points[:, 0] * texels_per_unit
    y = points[:, 1] * texels_per_unit + 0.37 * points[:, 2] * texels_per_unit
    uv = np.stack([(x + 0.5) / model.GetWidth(), (y + 0.5) / model.GetHeight()], axis=1)
    return read_maps(model, uv, model.GetNumberOfTerms())


def centroids(retiled, count, seed=3):
    """The corner ids and centroids of `count` random retiled triangles."""
    cells = numpy_support.vtk_to_numpy(retiled.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    rng = np.random.default_rng(seed)
    chosen = cells[rng.choice(len(cells), size=min(count, len(cells)), replace=False)]
    points = numpy_support.vtk_to_numpy(retiled.GetPoints().GetData()).astype(float)
    return chosen, points[chosen].mean(axis=1)


def atlas_tcoords(atlas, points):
    """Texture coordinates of the closest points of the atlas surface."""
    locator = vtkStaticCellLocator()
    locator.SetDataSet(atlas)
    locator.BuildLocator()
    tcoords = numpy_support.vtk_to_numpy(atlas.GetPointData().GetTCoords()).astype(float)
    corners = numpy_support.vtk_to_numpy(atlas.GetPoints().GetData()).astype(float)
    cells = numpy_support.vtk_to_numpy(atlas.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    out = np.zeros((len(points), 2))
    closest, cell, sub, d2 = [0.0, 0.0, 0.0], reference(0), reference(0), reference(0.0)
    for n, x in enumerate(points):
        locator.FindClosestPoint(x, closest, cell, sub, d2)
        ids = cells[int(cell)]
        a, b, c = corners[ids]
        e0, e1, e2 = b - a, c - a, np.asarray(closest) - a
        d00, d01, d11, d20, d21 = e0 @ e0, e0 @ e1, e1 @ e1, e2 @ e0, e2 @ e1
        w1 = (d11 * d20 - d01 * d21) / (d00 * d11 - d01 * d01)
        w2 = (d00 * d21 - d01 * d20) / (d00 * d11 - d01 * d01)
        out[n] = (1 - w1 - w2) * tcoords[ids[0]] + w1 * tcoords[ids[1]] + w2 * tcoords[ids[2]]
    return out


def read_maps(model, uv, terms):
    """The model's first `terms` terms of every channel, bilinear, repeated."""
    w, h, n = model.GetWidth(), model.GetHeight(), model.GetNumberOfTerms()
    x, y = uv[:, 0] * w - 0.5, uv[:, 1] * h - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    ax, ay = (x - x0)[:, None], (y - y0)[:, None]
    columns = []
    for c in range(model.GetNumberOfChannels()):
        maps = numpy_support.vtk_to_numpy(model.GetGeometryMaps(c)).reshape(h, w, n)[..., :terms]
        def at(i, j):
            return maps[j % h, i % w]
        columns.append((1 - ax) * (1 - ay) * at(x0, y0) + ax * (1 - ay) * at(x0 + 1, y0)
                       + (1 - ax) * ay * at(x0, y0 + 1) + ax * ay * at(x0 + 1, y0 + 1))
    return np.hstack(columns)


def relative_rmse(values, reference_values):
    return float(np.sqrt(((values - reference_values) ** 2).sum() / (reference_values ** 2).sum()))


def with_field(mesh, values):
    out = vtkPolyData()
    out.ShallowCopy(mesh)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float32), deep=True)
    array.SetName("GeometryMaps")
    out.GetPointData().AddArray(array)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default="build/benchmarks")
    parser.add_argument("--vertices", type=int, default=250000)
    parser.add_argument("--pattern", default="weave")
    parser.add_argument("--texels-per-edge", type=float, default=1.0)
    parser.add_argument("--footprints", type=float, nargs="*", default=[0.35, 0.7],
                        help="FootprintScale values tried beside the default, at the middle size")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    sizes = [256, 512, 1024] if args.quick else [512, 1024, 2048]
    vertices = 30000 if args.quick else args.vertices
    os.makedirs(args.output, exist_ok=True)

    bunny = meshes.read_off(extract_bunny(args.output))
    atlas = vtkbtf.vtkBTFAtlas()
    atlas.SetInputData(bunny)
    atlas_seconds = timed(atlas)
    retile = vtkbtf.vtkBTFRetile()
    retile.SetInputData(bunny)
    retile.SetTargetNumberOfVertices(vertices)
    retile.SetMaximumHausdorffDistance(1.0)  # reported, not a bound here
    print(f"atlas: {atlas_seconds:.1f} s", flush=True)
    retile_seconds = timed(retile)
    print(f"retile: {retile_seconds:.1f} s", flush=True)
    retiled = retile.GetOutput()
    model = model_of(args.pattern)

    points = numpy_support.vtk_to_numpy(retiled.GetPoints().GetData()).astype(float)
    bounds = np.array(retiled.GetBounds()).reshape(3, 2)
    diagonal = float(np.linalg.norm(bounds[:, 1] - bounds[:, 0]))
    mean_edge = field(retiled, "RetileMeanEdgeLength")
    functions = {
        "smooth": lambda x: smooth_field(x, diagonal),
        "texture": lambda x: texture_field(x, model, args.texels_per_edge / mean_edge),
    }
    fields = {name: function(points) for name, function in functions.items()}
    corners, middles = centroids(retiled, 20000)
    middle_uv = atlas_tcoords(atlas.GetOutput(), middles)
    middle_values = {name: function(middles) for name, function in functions.items()}
    linear_error = {name: relative_rmse(fields[name][corners].mean(axis=1), middle_values[name])
                    for name in fields}

    runs = []
    for name, values in fields.items():
        mesh = with_field(retiled, values)
        default = vtkbtf.vtkBTFSplatGeometryMaps().GetFootprintScale()
        refinements = vtkbtf.vtkBTFSplatGeometryMaps().GetRefinements()
        cases = [(kernel, size, default, refinements) for kernel in ("gaussian", "windowed_sinc")
                 for size in sizes]
        if name == "texture":
            cases += [("gaussian", size, default, 0) for size in sizes]
            cases += [(kernel, sizes[1], scale, refinements)
                      for kernel in ("gaussian", "windowed_sinc")
                      for scale in args.footprints if scale != default]
        for kernel, size, scale, passes in cases:
            splat = vtkbtf.vtkBTFSplatGeometryMaps()
            splat.SetInputData(mesh)
            splat.SetAtlasConnection(atlas.GetOutputPort())
            splat.SetModelData(model)
            splat.SetTextureSize(size, size)
            splat.SetFootprintScale(scale)
            splat.SetRefinements(passes)
            if kernel == "windowed_sinc":
                splat.SetKernelToWindowedSinc()
            seconds = timed(splat)
            out = splat.GetOutput()
            shared = all(out.GetPAFs(c) is model.GetPAFs(c)
                         for c in range(model.GetNumberOfChannels()))
            run = {
                "field": name, "kernel": kernel, "texture_size": size,
                "footprint_scale": scale, "refinements": passes,
                "refinements_done": field(out, splat.REFINEMENTS()),
                "seconds": seconds,
                "filter_seconds": field(out, splat.SECONDS()),
                "readback_error": field(out, splat.READBACK_ERROR()),
                "off_vertex_error": relative_rmse(read_maps(out, middle_uv, values.shape[1] // 3),
                                                  middle_values[name]),
                "linear_interpolation_off_vertex_error": linear_error[name],
                "seam_jump": field(out, splat.SEAM_JUMP()),
                "interior_jump": field(out, splat.INTERIOR_JUMP()),
                "coverage": field(out, splat.COVERAGE()),
                "empty_charts": field(out, splat.EMPTY_CHARTS()),
                "maximum_distance_over_diagonal": field(out, splat.MAXIMUM_DISTANCE()),
                "pafs_shared": bool(shared),
            }
            run["figures"] = [
                figure("readback error", run["readback_error"], "relative RMSE", "goal", GOAL),
                figure("seam jump", run["seam_jump"], "RMS", "interior neighbours' jump",
                       run["interior_jump"]),
                figure("time", seconds, "s", "vtkBTFRetile", retile_seconds),
            ]
            del out, splat
            print(f"{name:8s} {kernel:13s} {size:5d} s={scale:.2f} R={passes} "
                  f"({run['refinements_done']:.0f} done): {seconds:7.2f} s, readback error "
                  f"{100 * run['readback_error']:.3f} %, off-vertex "
                  f"{100 * run['off_vertex_error']:.3f} % (linear "
                  f"{100 * run['linear_interpolation_off_vertex_error']:.3f} %), seam "
                  f"{run['seam_jump']:.4g} vs "
                  f"interior {run['interior_jump']:.4g}, coverage {run['coverage']:.4f}",
                  flush=True)
            runs.append(run)

    report = {
        "benchmark": "splat",
        "input": {"file": BUNNY, "vertices": bunny.GetNumberOfPoints()},
        "atlas": {"seconds": atlas_seconds, "texture_size": atlas.GetTextureSize(),
                  "gutter": atlas.GetGutter(), "charts": field(atlas.GetOutput(), atlas.CHARTS()),
                  "utilization": field(atlas.GetOutput(), atlas.UTILIZATION())},
        "retiled": {"vertices": retiled.GetNumberOfPoints(), "seconds": retile_seconds,
                    "mean_edge_length": mean_edge,
                    "hausdorff_over_diagonal": field(retiled, "RetileHausdorffDistance")},
        "model": {"pattern": args.pattern, "terms": TERMS, "texture": [64, 64]},
        "machine": {"load_average": list(os.getloadavg()), "cpus": os.cpu_count()},
        "goal_readback_error": GOAL,
        "runs": runs,
    }
    with open(os.path.join(args.output, "splat.json"), "w") as out:
        json.dump(report, out, indent=1)
    series = []
    for name in fields:
        for kernel in ("gaussian", "windowed_sinc"):
            for passes in sorted({r["refinements"] for r in runs}, reverse=True):
                chosen = [r for r in runs if r["field"] == name and r["kernel"] == kernel
                          and r["footprint_scale"] == default and r["refinements"] == passes]
                if chosen:
                    series.append((f"{name} ({kernel}, {passes} refinements)",
                                   [r["texture_size"] for r in chosen],
                                   [100 * r["readback_error"] for r in chosen]))
    plots.line_chart(series, os.path.join(args.output, "splat.png"),
                     "Splatting: readback error at the retiled vertices",
                     "atlas texture size (texels)", "readback error (%)", log_x=True)


if __name__ == "__main__":
    main()

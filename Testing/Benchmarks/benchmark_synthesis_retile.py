"""The retiling and orientation-field benchmark (issue 9, items 2 and 3).

On libcgal-demo's bunny00.off (37,706 vertices; extracted from
/usr/share/doc/libcgal-dev/data.tar.gz into the output folder), all in the
same run:

- vtkBTFRetile to 250,000 vertices (the paper's dense retiling) with the
  default settings, the Hausdorff bound of 0.1 % of the diagonal included:
  wall and CPU time, vertex count and passes, minimum angle and edge-length
  spread (beside the input's own), Hausdorff distance (beside the bound) and
  area (beside the input's);
- how the time grows with the vertex count: the same at 30,000 and 100,000
  vertices (with the bound lifted so that the smaller sizes report their
  Hausdorff distance instead of failing), the exponent of a power-law fit
  and the time per vertex against the smallest size's;
- vtkBTFOrientationField on the 250,000-vertex mesh from a global direction:
  time (beside the retiling's), smoothness against the unrelaxed projection
  of the same direction, singularities and index sum against the Euler
  characteristic; and a 4-direction field.

Wall-clock times suffer from other load on the machine (the load average is
recorded); CPU times less. Writes synthesis_retile.json and
synthesis_retile.png (time against vertex count) into the output folder.

    scripts/benchmark.sh synthesis [--quick]

--quick retiles to 10,000, 20,000 and 40,000 vertices instead.
"""

import argparse
import json
import os
import resource
import tarfile
import time

import numpy as np
from vtkmodules.util import numpy_support

import vtkbtf
from vtkbtf import meshes

import plots  # beside this script

ARCHIVE = "/usr/share/doc/libcgal-dev/data.tar.gz"
BUNNY = "data/meshes/bunny00.off"


def figure(name, value, unit, baseline_name, baseline, note=""):
    """A figure against the baseline measured in the same run."""
    ratio = value / baseline if baseline and np.isfinite(value / baseline) else None
    return {"name": name, "value": value, "unit": unit,
            "baseline": {"name": baseline_name, "value": baseline, "unit": unit},
            "ratio": ratio, "note": note}


def cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def timed(algorithm):
    wall, cpu = time.perf_counter(), cpu_seconds()
    ok = algorithm.GetExecutive().Update()
    return ok, time.perf_counter() - wall, cpu_seconds() - cpu


def field(surface, name):
    return numpy_support.vtk_to_numpy(surface.GetFieldData().GetArray(name)).ravel().tolist()


def quality(surface):
    """Minimum angle (degrees), edge-length spread (std / mean) and area."""
    points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    triangles = numpy_support.vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    p = points[triangles]
    smallest = 180.0
    for k in range(3):
        a = p[:, (k + 1) % 3] - p[:, k]
        b = p[:, (k + 2) % 3] - p[:, k]
        cosine = np.einsum("ij,ij->i", a, b) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
        smallest = min(smallest, float(np.degrees(np.arccos(np.clip(cosine, -1, 1))).min()))
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    lengths = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1)
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
    euler = len(points) - len(edges) + len(triangles)
    return {"minimum_angle_deg": smallest, "edge_length_std_over_mean": float(lengths.std() / lengths.mean()),
            "area": float(area), "euler_characteristic": int(euler)}


def retile(bunny, count, bound):
    algorithm = vtkbtf.vtkBTFRetile()
    algorithm.SetInputData(bunny)
    algorithm.SetTargetNumberOfVertices(count)
    algorithm.SetMaximumHausdorffDistance(bound)
    ok, wall, cpu = timed(algorithm)
    if not ok:
        raise RuntimeError(f"retiling to {count} vertices failed")
    out = algorithm.GetOutput()
    spread = field(out, "RetileEdgeLengthSpread")
    row = {"requested_vertices": count, "vertices": out.GetNumberOfPoints(),
           "passes": int(field(out, "RetilePasses")[0]), "seconds": wall, "cpu_seconds": cpu,
           "filter_seconds": field(out, "RetileSeconds")[0],
           "target_edge_length": field(out, "RetileTargetEdgeLength")[0],
           "mean_edge_length": field(out, "RetileMeanEdgeLength")[0],
           "minimum_angle_deg": field(out, "RetileMinimumAngle")[0],
           "edge_length_spread": {"std_over_mean": spread[0], "min_over_mean": spread[1],
                                  "max_over_mean": spread[2]},
           "hausdorff_over_diagonal": field(out, "RetileHausdorffDistance")[0],
           "hausdorff_bound_over_diagonal": bound}
    row.update({"measured_here": quality(out)})
    print(f"retile to {count}: {row['vertices']} vertices in {row['passes']} passes, "
          f"{wall:.1f} s (cpu {cpu:.1f} s), minimum angle {row['minimum_angle_deg']:.2f} deg, "
          f"edge spread {spread[0]:.3f} (min {spread[1]:.2f}, max {spread[2]:.2f} of the mean), "
          f"Hausdorff {100 * row['hausdorff_over_diagonal']:.4f} % of the diagonal", flush=True)
    return row, out


def orientation(surface, relax, symmetry):
    algorithm = vtkbtf.vtkBTFOrientationField()
    algorithm.SetInputData(surface)
    algorithm.SetDirection(0.0, 1.0, 0.0)
    algorithm.SetRelax(relax)
    algorithm.SetSymmetry(symmetry)
    ok, wall, cpu = timed(algorithm)
    if not ok:
        raise RuntimeError("the orientation field failed")
    out = algorithm.GetOutput()
    row = {"relax": bool(relax), "symmetry": symmetry, "seconds": wall, "cpu_seconds": cpu,
           "smoothness_deg": field(out, "OrientationSmoothness")[0],
           "deviation_deg": field(out, "OrientationDeviation")[0],
           "singular_triangles": int(field(out, "OrientationSingularities")[0]),
           "index_sum": field(out, "OrientationIndexSum")[0]}
    print(f"orientation field (relax {bool(relax)}, N = {symmetry}): {wall:.2f} s, smoothness "
          f"{row['smoothness_deg']:.3f} deg, deviation {row['deviation_deg']:.3f} deg, "
          f"{row['singular_triangles']} singular triangles, index sum {row['index_sum']:.3f}", flush=True)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default="build/benchmarks")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    with tarfile.open(ARCHIVE) as archive:
        archive.extract(BUNNY, os.path.join(args.output, "cgal"))
    bunny = meshes.read_off(os.path.join(args.output, "cgal", BUNNY))
    load = os.getloadavg()
    print(f"bunny00: {bunny.GetNumberOfPoints()} vertices, load average {load[0]:.2f}", flush=True)

    clean = vtkbtf.vtkBTFCleanSurface()
    clean.SetInputData(bunny)
    _, clean_seconds, _ = timed(clean)
    source = quality(clean.GetOutput())

    sizes = (10000, 20000, 40000) if args.quick else (30000, 100000, 250000)
    rows, dense = [], None
    for count in sizes:
        bound = 1e-3 if count == sizes[-1] else 1.0
        row, out = retile(bunny, count, bound)
        rows.append(row)
        dense = out
    vertices = np.array([r["vertices"] for r in rows], dtype=float)
    seconds = np.array([r["seconds"] for r in rows])
    exponent = float(np.polyfit(np.log(vertices), np.log(seconds), 1)[0])
    per_vertex = seconds / vertices * 1e6

    fields = [orientation(dense, False, 1), orientation(dense, True, 1), orientation(dense, True, 4)]
    projection, relaxed, cross = fields
    euler = rows[-1]["measured_here"]["euler_characteristic"]

    largest = rows[-1]
    figures = {
        "vertex_count": figure("vertices of the dense retiling", largest["vertices"], "vertices",
                               "requested", largest["requested_vertices"]),
        "hausdorff": figure("Hausdorff distance over the diagonal", largest["hausdorff_over_diagonal"],
                            "fraction", "the bound", largest["hausdorff_bound_over_diagonal"],
                            "must stay below 1 (ratio)"),
        "minimum_angle": figure("minimum angle", largest["minimum_angle_deg"], "deg",
                                "the input's minimum angle", source["minimum_angle_deg"]),
        "edge_spread": figure("edge-length std / mean", largest["edge_length_spread"]["std_over_mean"],
                              "", "the input's", source["edge_length_std_over_mean"]),
        "area": figure("area", largest["measured_here"]["area"], "", "the input's area", source["area"]),
        "time_per_vertex": figure(f"time per vertex at {sizes[-1]}", float(per_vertex[-1]), "us",
                                  f"time per vertex at {sizes[0]}", float(per_vertex[0]),
                                  "1 for linear growth"),
        "retile_time_vs_clean": figure("retiling time", largest["seconds"], "s",
                                       "vtkBTFCleanSurface alone on the input", clean_seconds),
        "orientation_time": figure("orientation field time (relaxed, N = 1)", relaxed["seconds"], "s",
                                   "the dense retiling's time", largest["seconds"]),
        "smoothness": figure("smoothness of the relaxed field", relaxed["smoothness_deg"], "deg",
                             "the unrelaxed projection of the same direction",
                             projection["smoothness_deg"], "below 1: smoother"),
        "index_sum": figure("index sum of the relaxed field", relaxed["index_sum"], "",
                            "the Euler characteristic", float(euler), "Poincare-Hopf: equal"),
    }
    report = {
        "benchmark": "synthesis_retile",
        "input": {"file": BUNNY, "vertices": bunny.GetNumberOfPoints(), **source},
        "machine": {"load_average": load, "cpus": os.cpu_count()},
        "retile": rows,
        "scaling": {"vertices": vertices.tolist(), "seconds": seconds.tolist(),
                    "microseconds_per_vertex": per_vertex.tolist(),
                    "power_law_exponent": exponent},
        "orientation_field": {"direction": [0.0, 1.0, 0.0], "runs": fields,
                              "euler_characteristic": euler},
        "figures": figures,
    }
    path = os.path.join(args.output, "synthesis_retile.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)
    print(f"time grows as vertices^{exponent:.2f}; wrote {path}")
    reference = seconds[0] * vertices / vertices[0]
    plots.line_chart([("vtkBTFRetile", vertices.tolist(), seconds.tolist()),
                      ("linear from the smallest", vertices.tolist(), reference.tolist())],
                     os.path.join(args.output, "synthesis_retile.png"),
                     "Retiling bunny00: time against vertex count", "vertices", "seconds",
                     log_x=True, log_y=True)


if __name__ == "__main__":
    main()

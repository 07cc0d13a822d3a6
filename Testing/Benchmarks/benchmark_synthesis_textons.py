"""The texton benchmark (issue 9, item 1): vtkBTFTextonAnalysis.

On one ray-traced sample (128^2 texels on an 8^4 grid, 4 rays per texel;
--quick: 64^2, 1 ray), all in the same run:

- textons on the geometry maps of a 12-term model (all 3 channels: 36
  images) against the same analysis on the full sample (Tong et al. 2002):
  n_s images of the sample (spread over the (view, light) grid by the
  filter's farthest-point selection), each as its 3 RGB channels, for each
  n_s of --selected; time ratio (sample / geometry maps; the factorization
  is reported apart, not in the ratio) and the adjusted Rand index between
  the two texton maps, beside the ARI of two seeds on the geometry maps
  (how much K-means itself varies); the ratio is also given with the
  factorization counted on the geometry-map side;
- FLANN's searches (hierarchical k-means tree, randomized kd-trees) against
  the brute-force linear scan on the geometry maps: the time of one Lloyd
  iteration (assignment + update, from runs of 0 and of a few iterations)
  and its speed-up, the share of labels identical to the linear scan for the
  assignment to the same centres (the k-means++ seeds), and the ARI and
  relative quantization error of the converged texton maps; for several
  Checks;
- the quantization error against the number of textons.

Writes synthesis_textons.json and synthesis_textons.png into the output
folder.

    scripts/benchmark.sh synthesis [--quick]
"""

import argparse
import json
import os
import time

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkSMPTools

import vtkbtf
from vtkbtf import plots

Analysis = vtkbtf.vtkBTFTextonAnalysis
SEARCHES = {"kmeans_tree": "KMeansTree", "kdtree_forest": "KDTreeForest", "linear": "Linear"}


def figure(name, value, unit, baseline_name, baseline, note=""):
    """A figure against the baseline measured in the same run."""
    ratio = value / baseline if baseline and np.isfinite(value / baseline) else None
    return {"name": name, "value": value, "unit": unit,
            "baseline": {"name": baseline_name, "value": baseline, "unit": unit},
            "ratio": ratio, "note": note}


def adjusted_rand_index(a, b):
    """Hubert and Arabie's ARI of two labellings."""
    _, a = np.unique(a, return_inverse=True)
    _, b = np.unique(b, return_inverse=True)
    table = np.zeros((a.max() + 1, b.max() + 1), dtype=np.int64)
    np.add.at(table, (a, b), 1)

    def pairs(x):
        return (x * (x - 1) // 2).sum()

    n = len(a)
    index = pairs(table)
    rows, columns = pairs(table.sum(axis=1)), pairs(table.sum(axis=0))
    expected = rows * columns / (n * (n - 1) / 2)
    maximum = (rows + columns) / 2
    return float((index - expected) / (maximum - expected)) if maximum != expected else 1.0


def run(input_port, textons, search="KMeansTree", seed=1, iterations=100, checks=32, **options):
    """One analysis: (labels, field arrays, (wall seconds, CPU seconds of the process))."""
    analysis = Analysis()
    analysis.SetInputConnection(input_port)
    analysis.SetNumberOfTextons(textons)
    getattr(analysis, "SetSearchMethodTo" + search)()
    analysis.SetSeed(seed)
    analysis.SetMaximumIterations(iterations)
    analysis.SetChecks(checks)
    for key, value in options.items():
        getattr(analysis, "Set" + key)(value)
    start, cpu = time.perf_counter(), time.process_time()
    analysis.Update()
    seconds = (time.perf_counter() - start, time.process_time() - cpu)
    output = analysis.GetOutput()
    labels = numpy_support.vtk_to_numpy(output.GetPointData().GetArray(Analysis.TEXTON_LABELS())).copy()
    fields = {}
    for name in (Analysis.QUANTIZATION_ERROR(), Analysis.RELATIVE_QUANTIZATION_ERROR(),
                 Analysis.KMEANS_ITERATIONS(), Analysis.KMEANS_CONVERGED()):
        fields[name] = numpy_support.vtk_to_numpy(output.GetFieldData().GetArray(name))[0].item()
    return labels, fields, seconds


def summary(fields, seconds):
    return {"seconds": seconds[0], "cpu_seconds": seconds[1], "iterations": fields[Analysis.KMEANS_ITERATIONS()],
            "converged": bool(fields[Analysis.KMEANS_CONVERGED()]),
            "quantization_error": fields[Analysis.QUANTIZATION_ERROR()],
            "relative_quantization_error": fields[Analysis.RELATIVE_QUANTIZATION_ERROR()]}


def search_comparison(model_port, textons, checks_list, probe_iterations):
    """FLANN's searches against the linear scan on the geometry maps."""
    rows = []
    reference = {}
    for key, method in [("linear", "Linear")] + [(k, m) for k, m in SEARCHES.items() if k != "linear"]:
        for checks in ([0] if key == "linear" else checks_list):
            seeds_labels, _, t0 = run(model_port, textons, method, iterations=0, checks=max(checks, 1))
            _, probe, tp = run(model_port, textons, method, iterations=probe_iterations,
                               checks=max(checks, 1))
            labels, fields, seconds = run(model_port, textons, method, checks=max(checks, 1))
            done = max(1, probe[Analysis.KMEANS_ITERATIONS()])
            row = {"search": key, "checks": checks if key != "linear" else None,
                   "seconds_per_iteration": max(0.0, tp[0] - t0[0]) / done,
                   "cpu_seconds_per_iteration": max(0.0, tp[1] - t0[1]) / done,
                   "seconds_seeding_and_first_assignment": t0[0], **summary(fields, seconds)}
            if key == "linear":
                reference = {"seeds": seeds_labels, "labels": labels, "row": row}
            else:
                base = reference["row"]
                row["assignment_identical_share"] = float(np.mean(seeds_labels == reference["seeds"]))
                row["iteration_time"] = figure(
                    f"{key} (checks {checks}): one Lloyd iteration, CPU", row["cpu_seconds_per_iteration"],
                    "s", "linear scan (brute force), same run", base["cpu_seconds_per_iteration"],
                    "ratio below 1 is a speed-up; speed-up = 1 / ratio")
                row["iteration_speedup_cpu"] = (base["cpu_seconds_per_iteration"] /
                                                row["cpu_seconds_per_iteration"]
                                                if row["cpu_seconds_per_iteration"] > 0 else None)
                row["kmeans_speedup_cpu"] = base["cpu_seconds"] / seconds[1] if seconds[1] > 0 else None
                row["ari_to_linear"] = adjusted_rand_index(labels, reference["labels"])
                row["labels_identical_to_linear_share"] = float(np.mean(labels == reference["labels"]))
            rows.append(row)
            print(f"  {key:14s} checks {checks:3d}: {row['cpu_seconds_per_iteration']:.3f} CPU s/iteration, "
                  f"{row['iterations']} iterations, {seconds[0]:.1f} s ({seconds[1]:.1f} CPU s), relative QE "
                  f"{row['relative_quantization_error']:.4f}"
                  + (f", same assignment {row['assignment_identical_share']:.4f}, ARI to linear "
                     f"{row['ari_to_linear']:.3f}" if key != "linear" else ""))
    return rows


def plot(report, path):
    """Relative quantization error against the number of textons."""
    sweep = report["textons_sweep"]
    plots.line_chart([("geometry maps", [r["textons"] for r in sweep],
                       [r["relative_quantization_error"] for r in sweep])], path,
                     f"{report['pattern']}: quantization error (N = {report['terms']})",
                     "number of textons n_t", "relative quantization error", log_x=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="build/benchmarks")
    parser.add_argument("--quick", action="store_true", help="64^2 texels and 1 ray instead of 128^2 and 4")
    parser.add_argument("--pattern", default="hole")
    parser.add_argument("--terms", type=int, default=12)
    parser.add_argument("--textons", type=int, default=64)
    parser.add_argument("--selected", type=int, nargs="+", default=None,
                        help="n_s values of the full-sample side (default 12 64 192; quick 12 64)")
    parser.add_argument("--sweep", type=int, nargs="+", default=[16, 32, 64, 128])
    parser.add_argument("--checks", type=int, nargs="+", default=[8, 16, 32])
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    size, grid, rays = (64, 8, 1) if args.quick else (128, 8, 4)
    selected = args.selected or ([12, 64] if args.quick else [12, 64, 192])

    report = {"benchmark": "synthesis_textons", "pattern": args.pattern, "texels": [size, size],
              "angular_grid": [grid] * 4, "rays_per_texel": rays, "terms": args.terms,
              "textons": args.textons,
              "machine": {"cpus": os.cpu_count(), "smp_backend": vtkSMPTools.GetBackend(),
                          "threads": vtkSMPTools.GetEstimatedNumberOfThreads(),
                          "load_average_at_start": os.getloadavg()}}
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternByName(args.pattern)
    source.SetTextureSize(size, size)
    source.SetAngularResolution(grid, grid, grid, grid)
    source.SetRaysPerTexel(rays)
    start = time.perf_counter()
    source.Update()
    report["sample_seconds"] = time.perf_counter() - start
    print(f"{args.pattern}: {size}^2 x {grid}^4 sample in {report['sample_seconds']:.1f} s")

    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    factorize.SetNumberOfTerms(args.terms)
    start = time.perf_counter()
    factorize.Update()
    report["factorization_seconds"] = time.perf_counter() - start
    print(f"factorization, N = {args.terms}: {report['factorization_seconds']:.1f} s")
    model_port = factorize.GetOutputPort()

    # Geometry maps against the full sample.
    maps_labels, maps_fields, maps_seconds = run(model_port, args.textons)
    other_seed, _, _ = run(model_port, args.textons, seed=2)
    report["geometry_maps"] = {"images": 3 * args.terms, "dimension": 3 * args.terms * 48,
                               **summary(maps_fields, maps_seconds),
                               "ari_between_seeds_1_and_2": adjusted_rand_index(maps_labels, other_seed)}
    print(f"geometry maps: {maps_seconds[0]:.1f} s, {maps_fields[Analysis.KMEANS_ITERATIONS()]} iterations, "
          f"ARI between two seeds {report['geometry_maps']['ari_between_seeds_1_and_2']:.3f}")
    report["full_sample"] = []
    for n_s in selected:
        labels, fields, seconds = run(source.GetOutputPort(), args.textons, NumberOfSelectedImages=n_s)
        row = {"selected_images": n_s, "images": 3 * n_s, "dimension": 3 * n_s * 48,
               **summary(fields, seconds),
               "time_ratio": figure(f"texton analysis of {n_s} selected images of the sample (RGB)",
                                    seconds[0], "s", f"the same on the geometry maps of N = {args.terms} terms",
                                    maps_seconds[0], "ratio = full sample / geometry maps (wall clock)"),
               "cpu_time_ratio": figure(f"texton analysis of {n_s} selected images of the sample (RGB)",
                                        seconds[1], "CPU s",
                                        f"the same on the geometry maps of N = {args.terms} terms",
                                        maps_seconds[1], "ratio = full sample / geometry maps (CPU time)"),
               "time_ratio_with_factorization": figure(
                   f"texton analysis of {n_s} selected images of the sample (RGB)", seconds[0], "s",
                   f"factorization (N = {args.terms}) and texton analysis of its geometry maps",
                   report["factorization_seconds"] + maps_seconds[0], "ratio (wall clock)"),
               "ari_to_geometry_maps": adjusted_rand_index(labels, maps_labels)}
        report["full_sample"].append(row)
        print(f"full sample, n_s = {n_s}: {seconds[0]:.1f} s ({seconds[0] / maps_seconds[0]:.1f}x the geometry "
              f"maps; CPU {seconds[1] / maps_seconds[1]:.1f}x), "
              f"ARI to the geometry maps' texton map {row['ari_to_geometry_maps']:.3f}")
        del labels

    print("searches on the geometry maps:")
    report["search"] = search_comparison(model_port, args.textons, args.checks, probe_iterations=3)

    report["textons_sweep"] = []
    for textons in args.sweep:
        _, fields, seconds = run(model_port, textons)
        report["textons_sweep"].append({"textons": textons, **summary(fields, seconds)})
        print(f"n_t = {textons}: relative QE {fields[Analysis.RELATIVE_QUANTIZATION_ERROR()]:.4f}, "
              f"{seconds[0]:.1f} s")

    path = os.path.join(args.output, "synthesis_textons.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=1)
    plot(report, os.path.join(args.output, "synthesis_textons.png"))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

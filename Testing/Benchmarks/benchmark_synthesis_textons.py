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
  the exact search (Linear, the default: Elkan's bounds, then comparisons
  with the centres they leave) on the geometry maps: the time of one Lloyd
  iteration and its speed-up, the share of labels identical to the exact
  search's after one update (the same centres: both start from the same
  seeding, which assigns every texel to its nearest seed), the share of
  texels searched, and the ARI and relative quantization error of the
  texton maps (at most --search-iterations updates); for several Checks;

Both sides of the first comparison run the filter's default search and
ConvergenceShare. Times per Lloyd iteration (centre update, bounds, search)
come from a run without updates (filtering and the seeding) and the full
run: their difference over the updates made. Wall-clock times suffer from
other load on the machine; CPU times (of the whole process, all threads)
less.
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

import plots  # beside this script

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


def run(input_port, textons, search=None, seed=1, iterations=100, checks=32, **options):
    """One analysis (search None: the filter's default): (labels, field
    arrays, (wall seconds, CPU seconds of the process))."""
    analysis = Analysis()
    analysis.SetInputConnection(input_port)
    analysis.SetNumberOfTextons(textons)
    if search:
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
                 Analysis.KMEANS_ITERATIONS(), Analysis.KMEANS_CONVERGED(),
                 Analysis.KMEANS_SEARCH_SHARE()):
        fields[name] = numpy_support.vtk_to_numpy(output.GetFieldData().GetArray(name))[0].item()
    return labels, fields, seconds


def summary(fields, seconds):
    return {"seconds": seconds[0], "cpu_seconds": seconds[1], "iterations": fields[Analysis.KMEANS_ITERATIONS()],
            "converged": bool(fields[Analysis.KMEANS_CONVERGED()]),
            "search_share": fields[Analysis.KMEANS_SEARCH_SHARE()],
            "quantization_error": fields[Analysis.QUANTIZATION_ERROR()],
            "relative_quantization_error": fields[Analysis.RELATIVE_QUANTIZATION_ERROR()]}


def timed(input_port, textons, search=None, iterations=100, **options):
    """A run with no Lloyd update (filtering and the seeding) and a full
    one: the full run's labels and its summary with the time per Lloyd
    iteration (the difference over the updates made)."""
    _, _, start = run(input_port, textons, search, iterations=0, **options)
    labels, fields, seconds = run(input_port, textons, search, iterations=iterations, **options)
    done = max(1, fields[Analysis.KMEANS_ITERATIONS()])
    row = summary(fields, seconds)
    row.update({"seconds_before_first_update": start[0], "cpu_seconds_before_first_update": start[1],
                "seconds_per_iteration": max(0.0, seconds[0] - start[0]) / done,
                "cpu_seconds_per_iteration": max(0.0, seconds[1] - start[1]) / done})
    return labels, row


def search_comparison(model_port, textons, checks_list, iterations):
    """FLANN's searches against the exact search on the geometry maps."""
    rows = []
    reference = {}
    for key, method in [("linear", "Linear")] + [(k, m) for k, m in SEARCHES.items() if k != "linear"]:
        for checks in ([0] if key == "linear" else checks_list):
            labels, row = timed(model_port, textons, method, iterations=iterations, checks=max(checks, 1))
            one_update, _, _ = run(model_port, textons, method, iterations=1, checks=max(checks, 1))
            row = {"search": key, "checks": checks if key != "linear" else None, **row}
            if key == "linear":
                reference = {"one_update": one_update, "labels": labels, "row": row}
            else:
                base = reference["row"]
                row["assignment_identical_share"] = float(np.mean(one_update == reference["one_update"]))
                row["iteration_time"] = figure(
                    f"{key} (checks {checks}): one Lloyd iteration, CPU", row["cpu_seconds_per_iteration"],
                    "s", "exact search (Linear), same run", base["cpu_seconds_per_iteration"],
                    "ratio below 1 is a speed-up; speed-up = 1 / ratio")
                row["iteration_speedup_cpu"] = (base["cpu_seconds_per_iteration"] /
                                                row["cpu_seconds_per_iteration"]
                                                if row["cpu_seconds_per_iteration"] > 0 else None)
                row["kmeans_speedup_cpu"] = (base["cpu_seconds"] / row["cpu_seconds"]
                                             if row["cpu_seconds"] > 0 else None)
                row["ari_to_linear"] = adjusted_rand_index(labels, reference["labels"])
                row["labels_identical_to_linear_share"] = float(np.mean(labels == reference["labels"]))
            rows.append(row)
            print(f"  {key:14s} checks {checks:3d}: {row['cpu_seconds_per_iteration']:.3f} CPU s/iteration, "
                  f"{row['iterations']} iterations, {row['seconds']:.1f} s ({row['cpu_seconds']:.1f} CPU s), "
                  f"relative QE {row['relative_quantization_error']:.4f}, searched {row['search_share']:.3f}"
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
    parser.add_argument("--convergence-share", type=float, default=None,
                        help="ConvergenceShare of both sides (default the filter's)")
    parser.add_argument("--search-iterations", type=int, default=30,
                        help="MaximumIterations of the search comparison's runs")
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
    share = {} if args.convergence_share is None else {"ConvergenceShare": args.convergence_share}
    report["convergence_share"] = (args.convergence_share if args.convergence_share is not None
                                   else Analysis().GetConvergenceShare())
    report["search_method"] = ["KMeansTree", "KDTreeForest", "Linear"][Analysis().GetSearchMethod()]
    maps_labels, maps = timed(model_port, args.textons, **share)
    other_seed, _, _ = run(model_port, args.textons, seed=2)
    report["geometry_maps"] = {"images": 3 * args.terms, "dimension": 3 * args.terms * 48, **maps,
                               "ari_between_seeds_1_and_2": adjusted_rand_index(maps_labels, other_seed)}
    print(f"geometry maps ({report['search_method']}): {maps['seconds']:.1f} s "
          f"({maps['cpu_seconds']:.1f} CPU s), {maps['iterations']} iterations "
          f"({maps['cpu_seconds_per_iteration']:.2f} CPU s each, {maps['search_share']:.3f} searched), "
          f"ARI between two seeds "
          f"{report['geometry_maps']['ari_between_seeds_1_and_2']:.3f}")
    report["full_sample"] = []
    for n_s in selected:
        labels, row = timed(source.GetOutputPort(), args.textons, NumberOfSelectedImages=n_s, **share)
        name = f"texton analysis of {n_s} selected images of the sample (RGB)"
        baseline = f"the same on the geometry maps of N = {args.terms} terms"
        row = {"selected_images": n_s, "images": 3 * n_s, "dimension": 3 * n_s * 48, **row,
               "time_ratio": figure(name, row["seconds"], "s", baseline, maps["seconds"],
                                    "ratio = full sample / geometry maps (wall clock, to convergence)"),
               "cpu_time_ratio": figure(name, row["cpu_seconds"], "CPU s", baseline, maps["cpu_seconds"],
                                        "ratio = full sample / geometry maps (CPU time, to convergence)"),
               "iteration_cpu_time_ratio": figure(
                   name + ": one Lloyd iteration", row["cpu_seconds_per_iteration"], "CPU s",
                   baseline + ": one Lloyd iteration", maps["cpu_seconds_per_iteration"],
                   "ratio of the costs per iteration (the iteration counts differ)"),
               "time_ratio_with_factorization": figure(
                   name, row["seconds"], "s",
                   f"factorization (N = {args.terms}) and texton analysis of its geometry maps",
                   report["factorization_seconds"] + maps["seconds"], "ratio (wall clock)"),
               "ari_to_geometry_maps": adjusted_rand_index(labels, maps_labels)}
        report["full_sample"].append(row)
        print(f"full sample, n_s = {n_s}: {row['seconds']:.1f} s ({row['cpu_seconds']:.1f} CPU s), "
              f"{row['iterations']} iterations ({row['cpu_seconds_per_iteration']:.2f} CPU s each, "
              f"{row['search_share']:.3f} searched): {row['time_ratio']['ratio']:.1f}x the "
              f"geometry maps (CPU {row['cpu_time_ratio']['ratio']:.1f}x, per iteration "
              f"{row['iteration_cpu_time_ratio']['ratio']:.1f}x), ARI to the geometry maps' texton map "
              f"{row['ari_to_geometry_maps']:.3f}")
        del labels

    print("searches on the geometry maps:")
    report["search_iteration_cap"] = args.search_iterations
    report["search"] = search_comparison(model_port, args.textons, args.checks, args.search_iterations)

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

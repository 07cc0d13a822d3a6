"""The synthesis search benchmark (issue 9, item 4 and the benchmarks'
third and second points): vtkBTFSurfaceSynthesis with k-coherence + FLANN
against its exhaustive candidate mode, and its FLANN searches against a
linear scan.

On libcgal-demo's bunny00.off (extracted from
/usr/share/doc/libcgal-dev/data.tar.gz into the output folder) retiled to
--vertices vertices (vtkBTFRetile) with a relaxed orientation field
(vtkBTFOrientationField, direction y), at Scale = --texels-per-edge over
the mean edge length, and the textons (--textons) of a --texture^2 x 4^4
ray-traced sample (--pattern, 1 ray per texel) factorized to --terms terms,
all in the same run:

- k-coherence + FLANN (the defaults: KCoherence 4, FLANNNeighbours 2,
  Checks 32) against CandidateMode Exhaustive (every texel a candidate) on
  the same mesh, sample and seed: the synthesis time (SynthesisSeconds less
  the quality measurements, SynthesisMeasureSeconds; median of --repeats
  runs for k-coherence, one exhaustive run) and its speed-up (goal at least
  20x; also in CPU time, all threads, less the quality measurements'
  SynthesisMeasureCPUSeconds, and less SynthesisSampleSeconds, the part that
  depends on the sample only, which runs beside the mesh's hierarchy, so
  that this speed-up is an upper bound), the mean and 95th-percentile neighbourhood
  errors and their ratio
  (goal at most 1.05), beside the sample's own error and a random
  assignment's;
- the FLANN searches of the synthesis (the vertex neighbourhoods resampled
  on the level's grid, against the sample's grid neighbourhoods) against
  FLANN's linear scan of the same queries (CompareSearch): the searches'
  summed time and the speed-up, the share of searches with the linear
  scan's texels and the share with its distances (exact answers), for each
  of --checks. (The texton assignment's FLANN against brute force is in
  benchmark_synthesis_textons.py.)

Wall-clock times suffer from other load on the machine (the load average
and the process's CPU time are recorded). Writes synthesis_search.json into
the output folder.

    scripts/benchmark.sh synthesis [--quick]

--quick: 2,000 vertices, a 32^2 sample and one repeat.
"""

import argparse
import json
import os
import statistics
import time

import numpy as np
from vtkmodules.vtkCommonCore import vtkSMPTools

import vtkbtf
from vtkbtf import meshes
from benchmark_synthesis_common import BUNNY, extract_bunny, field, figure

Synthesis = vtkbtf.vtkBTFSurfaceSynthesis


def update(algorithm, what):
    if not algorithm.GetExecutive().Update():
        raise RuntimeError(f"{what} failed")
    return algorithm.GetOutput()


def synthesize(mesh, textons, model, scale, seed, **options):
    """One synthesis: its output and a row of figures."""
    synthesis = Synthesis()
    synthesis.SetInputData(mesh)
    synthesis.SetInputData(1, textons)
    synthesis.SetInputData(2, model)
    synthesis.SetScale(scale)
    synthesis.SetSeed(seed)
    for key, value in options.items():
        getattr(synthesis, "Set" + key)(value)
    wall, cpu = time.perf_counter(), time.process_time()
    output = update(synthesis, "the synthesis")
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    names = {"error_mean": Synthesis.NEIGHBOURHOOD_ERROR_MEAN(),
             "error_p95": Synthesis.NEIGHBOURHOOD_ERROR_P95(),
             "coherence": Synthesis.COHERENCE(),
             "sample_error_mean": Synthesis.SAMPLE_ERROR_MEAN(),
             "sample_error_p95": Synthesis.SAMPLE_ERROR_P95(),
             "random_error_mean": Synthesis.RANDOM_ERROR_MEAN(),
             "random_error_p95": Synthesis.RANDOM_ERROR_P95(),
             "histogram_chi_squared": Synthesis.HISTOGRAM_CHI_SQUARED(),
             "random_histogram_chi_squared": Synthesis.RANDOM_HISTOGRAM_CHI_SQUARED(),
             "searches": Synthesis.SEARCHES(), "search_seconds": Synthesis.SEARCH_SECONDS(),
             "linear_search_seconds": Synthesis.LINEAR_SEARCH_SECONDS(),
             "search_identical_share": Synthesis.SEARCH_IDENTICAL_SHARE(),
             "search_equal_distance_share": Synthesis.SEARCH_EQUAL_DISTANCE_SHARE(),
             "filter_seconds": Synthesis.SECONDS(), "measure_seconds": Synthesis.MEASURE_SECONDS(),
             "measure_cpu_seconds": Synthesis.MEASURE_CPU_SECONDS(),
             "sample_seconds": Synthesis.SAMPLE_SECONDS(), "levels": Synthesis.LEVELS(),
             "embedding_size": Synthesis.EMBEDDING_SIZE()}
    row = {key: field(output, name) for key, name in names.items()}
    row = {key: value for key, value in row.items() if value is not None}
    row.update({"options": options, "seconds": wall, "cpu_seconds": cpu,
                "synthesis_seconds": row["filter_seconds"] - row["measure_seconds"],
                "synthesis_cpu_seconds": cpu - row["measure_cpu_seconds"]})
    return output, row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default="build/benchmarks")
    parser.add_argument("--quick", action="store_true")
    # 30,000 by default: the sample's part of the fast path is fixed, so its
    # speed-up grows with the mesh (17.7x at 10,000 vertices, 20.6x at
    # 30,000 in one run); the main job's bunny has 250,000.
    parser.add_argument("--vertices", type=int, default=None, help="default 30000 (quick 2000)")
    parser.add_argument("--texture", type=int, default=None, help="sample width, default 64 (quick 32)")
    parser.add_argument("--pattern", default="hole")
    parser.add_argument("--terms", type=int, default=8)
    parser.add_argument("--textons", type=int, default=32)
    parser.add_argument("--texels-per-edge", type=float, default=1.0)
    parser.add_argument("--checks", type=int, nargs="+", default=[8, 32, 128])
    parser.add_argument("--repeats", type=int, default=None, help="k-coherence runs, default 3 (quick 1)")
    parser.add_argument("--seed", type=int, default=1)
    args, _ = parser.parse_known_args()
    vertices = args.vertices or (2000 if args.quick else 30000)
    texture = args.texture or (32 if args.quick else 64)
    repeats = args.repeats or (1 if args.quick else 3)
    os.makedirs(args.output, exist_ok=True)
    bunny = meshes.read_off(extract_bunny(args.output))

    retile = vtkbtf.vtkBTFRetile()
    retile.SetInputData(bunny)
    retile.SetTargetNumberOfVertices(vertices)
    retile.SetMaximumHausdorffDistance(1.0)
    oriented = vtkbtf.vtkBTFOrientationField()
    oriented.SetInputConnection(retile.GetOutputPort())
    oriented.SetDirection(0.0, 1.0, 0.0)
    mesh = update(oriented, "retiling and the orientation field")
    edge = field(retile.GetOutput(), vtkbtf.vtkBTFRetile.MEAN_EDGE_LENGTH())
    scale = args.texels_per_edge / edge

    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternByName(args.pattern)
    source.SetTextureSize(texture, texture)
    source.SetAngularResolution(4, 4, 4, 4)
    source.SetRaysPerTexel(1)
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    factorize.SetNumberOfTerms(args.terms)
    analysis = vtkbtf.vtkBTFTextonAnalysis()
    analysis.SetInputConnection(factorize.GetOutputPort())
    analysis.SetNumberOfTextons(args.textons)
    textons = update(analysis, "the texton analysis")
    model = factorize.GetOutput()
    print(f"bunny00 retiled to {mesh.GetNumberOfPoints()} vertices (mean edge {edge:.5g}, Scale "
          f"{scale:.5g}); {args.pattern} {texture}^2 sample, {args.terms} terms, {args.textons} textons; "
          f"load average {os.getloadavg()[0]:.2f}", flush=True)

    report = {"benchmark": "synthesis_search", "mesh": {"file": BUNNY, "vertices": mesh.GetNumberOfPoints(),
                                                        "mean_edge_length": edge, "scale": scale},
              "sample": {"pattern": args.pattern, "texels": [texture, texture], "angular_grid": [4] * 4,
                         "terms": args.terms, "textons": args.textons},
              "seed": args.seed,
              "machine": {"cpus": os.cpu_count(), "smp_backend": vtkSMPTools.GetBackend(),
                          "threads": vtkSMPTools.GetEstimatedNumberOfThreads(),
                          "load_average_at_start": os.getloadavg()}}

    # k-coherence + FLANN against the exhaustive search.
    fast_rows = []
    for _ in range(repeats):
        fast_output, row = synthesize(mesh, textons, model, scale, args.seed)
        fast_rows.append(row)
    fast = dict(fast_rows[0])
    fast["synthesis_seconds"] = statistics.median(r["synthesis_seconds"] for r in fast_rows)
    fast["synthesis_seconds_runs"] = [r["synthesis_seconds"] for r in fast_rows]
    fast["cpu_seconds"] = statistics.median(r["cpu_seconds"] for r in fast_rows)
    fast["synthesis_cpu_seconds"] = statistics.median(r["synthesis_cpu_seconds"] for r in fast_rows)
    fast["sample_seconds"] = statistics.median(r["sample_seconds"] for r in fast_rows)
    print(f"{int(fast['levels'])} levels, {int(fast['searches'])} searches on {int(fast['embedding_size'])} "
          f"embedding dimensions per offset", flush=True)
    print(f"k-coherence + FLANN: {fast['synthesis_seconds']:.2f} s (median of {repeats}), error "
          f"{fast['error_mean']:.4f} (p95 {fast['error_p95']:.4f}), coherence {fast['coherence']:.3f}; "
          f"sample's own {fast['sample_error_mean']:.4f}, random {fast['random_error_mean']:.4f}",
          flush=True)
    _, full = synthesize(mesh, textons, model, scale, args.seed, CandidateMode=Synthesis.Exhaustive)
    print(f"k-coherence + FLANN CPU {fast['synthesis_cpu_seconds']:.2f} s, exhaustive CPU "
          f"{full['synthesis_cpu_seconds']:.2f} s (less the quality figures); "
          f"less the sample's precomputation: {fast['synthesis_seconds'] - fast['sample_seconds']:.2f} s "
          f"against {full['synthesis_seconds'] - full['sample_seconds']:.2f} s", flush=True)
    print(f"exhaustive: {full['synthesis_seconds']:.2f} s, error {full['error_mean']:.4f} "
          f"(p95 {full['error_p95']:.4f}), coherence {full['coherence']:.3f}", flush=True)
    speedup = full["synthesis_seconds"] / fast["synthesis_seconds"]
    speedup_cpu = full["synthesis_cpu_seconds"] / fast["synthesis_cpu_seconds"]
    error_ratio = fast["error_mean"] / full["error_mean"] if full["error_mean"] > 0 else None
    report["kcoherence"] = fast
    report["exhaustive"] = full
    report["figures"] = {
        "speedup": figure("k-coherence + FLANN synthesis time", fast["synthesis_seconds"], "s",
                          "exhaustive search, same mesh and seed", full["synthesis_seconds"],
                          "speed-up = 1 / ratio; goal at least 20"),
        "speedup_cpu": figure("k-coherence + FLANN synthesis CPU time (all threads, less the quality "
                              "figures' SynthesisMeasureCPUSeconds)", fast["synthesis_cpu_seconds"],
                              "CPU s", "exhaustive search's", full["synthesis_cpu_seconds"],
                              "less affected by other load; speed-up = 1 / ratio"),
        "speedup_per_mesh": figure(
            "k-coherence + FLANN synthesis time less the sample's precomputation (grid neighbourhoods, "
            "FLANN indices: SynthesisSampleSeconds; the k-coherence sets are searched for during the "
            "passes, where needed)",
            fast["synthesis_seconds"] - fast["sample_seconds"], "s", "exhaustive search's, less its own",
            full["synthesis_seconds"] - full["sample_seconds"],
            "what one more mesh from the same sample costs, at least (the sample's part runs beside the "
            "mesh's hierarchy, so the difference also leaves out time of the mesh's); speed-up = 1 / "
            "ratio, an upper bound"),
        "error_mean": figure("k-coherence + FLANN mean neighbourhood error", fast["error_mean"], "",
                             "exhaustive search's", full["error_mean"], "goal at most 1.05"),
        "error_p95": figure("k-coherence + FLANN 95th-percentile neighbourhood error", fast["error_p95"],
                            "", "exhaustive search's", full["error_p95"]),
        "error_vs_sample": figure("k-coherence + FLANN mean neighbourhood error", fast["error_mean"], "",
                                  "the sample's own (best match elsewhere)", fast["sample_error_mean"]),
        "error_vs_random": figure("k-coherence + FLANN mean neighbourhood error", fast["error_mean"], "",
                                  "a random assignment's", fast["random_error_mean"]),
    }
    report["speedup"] = speedup
    report["speedup_cpu"] = speedup_cpu
    report["error_ratio"] = error_ratio
    print(f"speed-up {speedup:.1f}x (CPU time {speedup_cpu:.1f}x; goal >= 20), error ratio {error_ratio:.3f} (goal <= 1.05)", flush=True)

    # FLANN's searches against the linear scan, on the same queries.
    report["search"] = []
    for checks in args.checks:
        _, row = synthesize(mesh, textons, model, scale, args.seed, Checks=checks, CompareSearch=True)
        row["checks"] = checks
        row["search_speedup"] = (row["linear_search_seconds"] / row["search_seconds"]
                                 if row["search_seconds"] > 0 else None)
        report["search"].append(row)
        print(f"checks {checks}: {int(row['searches'])} searches, FLANN {row['search_seconds']:.3f} s, "
              f"linear {row['linear_search_seconds']:.3f} s (summed over threads): "
              f"{row['search_speedup']:.1f}x; same texels {row['search_identical_share']:.4f}, "
              f"same distances {row['search_equal_distance_share']:.4f}; synthesis error "
              f"{row['error_mean']:.4f}", flush=True)

    path = os.path.join(args.output, "synthesis_search.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=1)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

"""The synthesis pipeline benchmark (issue 9, the benchmarks' last point):
per-stage time and peak memory on libcgal-demo's bunny00.off at the
largest of --sizes vertices, and how the time of each stage grows with the
vertex count over all of --sizes.

Stages, each in a child process of its own (so that its peak resident set,
getrusage's ru_maxrss, is its own), reading its inputs from and writing its
output to files in the output folder's synthesis_stages/ (reading and
writing are not timed):

- clean: vtkBTFCleanSurface on bunny00 (37,706 vertices; once);
- textons: the --texture^2 x 4^4 sample of --pattern (1 ray per texel),
  vtkBTFFactorize to --terms terms (its time apart) and vtkBTFTextonAnalysis
  (--textons; once: it does not depend on the mesh);
- per size: retile (vtkBTFRetile to the size; the Hausdorff bound lifted,
  its distance reported), orientation (vtkBTFOrientationField, direction
  y, relaxed), synthesis (vtkBTFSurfaceSynthesis, the defaults, Scale =
  --texels-per-edge over the mean edge), shading (vtkBTFVertexShading,
  one camera and three lights).

For each stage: wall and CPU seconds, the child's peak resident set after
its inputs were read and after the stage (the stage's own peak is at most
the difference plus what the inputs took), and the output's size. The time
of each stage over the sizes gives the exponent of a power-law fit.
Wall-clock times suffer from other load on the machine (the load average
is recorded). Writes synthesis_stages.json and synthesis_stages.png.

    scripts/benchmark.sh synthesis stages [--sizes 30000 100000 250000] [--quick]

--quick: sizes 5,000, 10,000 and 20,000 and a 32^2 sample.
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time

import numpy as np

import plots  # beside this script
from benchmark_synthesis_common import BUNNY, extract_bunny, field

STAGES = ("clean", "textons", "retile", "orientation", "synthesis", "shading")


def peak_mib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def child(args):
    """One stage in this process: prints one JSON line of figures."""
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLImageDataWriter,
                                     vtkXMLPolyDataReader, vtkXMLPolyDataWriter)
    from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight, vtkLightCollection

    import vtkbtf
    from vtkbtf import meshes

    def read_surface(path):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    def read_model(path):
        reader = vtkbtf.vtkBTFModelReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    def read_image(path):
        reader = vtkXMLImageDataReader()
        reader.SetFileName(path)
        reader.Update()
        return reader.GetOutput()

    def write(data, path, writer):
        writer.SetFileName(path)
        writer.SetInputData(data)
        if not writer.Write():
            raise RuntimeError(f"cannot write {path}")

    def run(algorithm, what):
        wall, cpu = time.perf_counter(), time.process_time()
        if not algorithm.GetExecutive().Update():
            raise RuntimeError(f"{what} failed")
        return algorithm.GetOutput(), time.perf_counter() - wall, time.process_time() - cpu

    folder = args.work
    size = args.size
    extra = {}
    if args.stage == "clean":
        inputs = meshes.read_off(os.path.join(args.output, "cgal", BUNNY))
        before = peak_mib()
        algorithm = vtkbtf.vtkBTFCleanSurface()
        algorithm.SetInputData(inputs)
        out, wall, cpu = run(algorithm, "cleaning")
        write(out, os.path.join(folder, "clean.vtp"), vtkXMLPolyDataWriter())
    elif args.stage == "textons":
        source = vtkbtf.vtkBTFHeightFieldSource()
        source.SetPatternByName(args.pattern)
        source.SetTextureSize(args.texture, args.texture)
        source.SetAngularResolution(4, 4, 4, 4)
        source.SetRaysPerTexel(1)
        model, sample_wall, _ = run(source, "the sample")
        factorize = vtkbtf.vtkBTFFactorize()
        factorize.SetInputConnection(source.GetOutputPort())
        factorize.SetNumberOfTerms(args.terms)
        model, factor_wall, factor_cpu = run(factorize, "the factorization")
        before = peak_mib()
        analysis = vtkbtf.vtkBTFTextonAnalysis()
        analysis.SetInputData(model)
        out, wall, cpu = run(analysis, "the texton analysis")
        writer = vtkbtf.vtkBTFModelWriter()
        writer.SetFileName(os.path.join(folder, "model.exr"))
        writer.SetInputData(model)
        writer.Write()
        write(out, os.path.join(folder, "textons.vti"), vtkXMLImageDataWriter())
        extra = {"sample_seconds": sample_wall, "factorization_seconds": factor_wall,
                 "factorization_cpu_seconds": factor_cpu,
                 "relative_quantization_error": field(out, "RelativeQuantizationError")}
    elif args.stage == "retile":
        inputs = read_surface(os.path.join(folder, "clean.vtp"))
        before = peak_mib()
        algorithm = vtkbtf.vtkBTFRetile()
        algorithm.SetInputData(inputs)
        algorithm.SetTargetNumberOfVertices(size)
        algorithm.SetMaximumHausdorffDistance(1.0)
        out, wall, cpu = run(algorithm, "retiling")
        write(out, os.path.join(folder, f"retile-{size}.vtp"), vtkXMLPolyDataWriter())
        extra = {"hausdorff_over_diagonal": field(out, "RetileHausdorffDistance"),
                 "mean_edge_length": field(out, "RetileMeanEdgeLength")}
    elif args.stage == "orientation":
        inputs = read_surface(os.path.join(folder, f"retile-{size}.vtp"))
        before = peak_mib()
        algorithm = vtkbtf.vtkBTFOrientationField()
        algorithm.SetInputData(inputs)
        algorithm.SetDirection(0.0, 1.0, 0.0)
        out, wall, cpu = run(algorithm, "the orientation field")
        write(out, os.path.join(folder, f"orientation-{size}.vtp"), vtkXMLPolyDataWriter())
        extra = {"smoothness_deg": field(out, "OrientationSmoothness")}
    elif args.stage == "synthesis":
        inputs = read_surface(os.path.join(folder, f"orientation-{size}.vtp"))
        edge = field(read_surface(os.path.join(folder, f"retile-{size}.vtp")), "RetileMeanEdgeLength")
        model = read_model(os.path.join(folder, "model.exr"))
        textons = read_image(os.path.join(folder, "textons.vti"))
        before = peak_mib()
        Synthesis = vtkbtf.vtkBTFSurfaceSynthesis
        algorithm = Synthesis()
        algorithm.SetInputData(inputs)
        algorithm.SetInputData(1, textons)
        algorithm.SetInputData(2, model)
        algorithm.SetScale(args.texels_per_edge / edge)
        out, wall, cpu = run(algorithm, "the synthesis")
        write(out, os.path.join(folder, f"synthesis-{size}.vtp"), vtkXMLPolyDataWriter())
        extra = {name: field(out, getattr(Synthesis, name.upper())()) for name in
                 ("neighbourhood_error_mean", "neighbourhood_error_p95", "coherence",
                  "sample_error_mean", "random_error_mean", "histogram_chi_squared",
                  "measure_seconds", "search_seconds")}
        extra["scale"] = args.texels_per_edge / edge
    elif args.stage == "shading":
        inputs = read_surface(os.path.join(folder, f"synthesis-{size}.vtp"))
        model = read_model(os.path.join(folder, "model.exr"))
        before = peak_mib()
        bounds = inputs.GetBounds()
        centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
        camera = vtkCamera()
        camera.SetFocalPoint(centre)
        camera.SetPosition(centre[0], centre[1], centre[2] + 3 * (bounds[5] - bounds[4]))
        lights = vtkLightCollection()
        for direction in ((-0.6, 0.5, 1.0), (0.7, -0.6, 0.8), (1.0, 0.15, 0.3)):
            light = vtkLight()
            light.SetFocalPoint(centre)
            light.SetPosition([c + d for c, d in zip(centre, direction)])
            lights.AddItem(light)
        algorithm = vtkbtf.vtkBTFVertexShading()
        algorithm.SetInputData(inputs)
        algorithm.SetBTFData(model)
        algorithm.SetCamera(camera)
        algorithm.SetLights(lights)
        algorithm.SetNumberOfTerms(model.GetNumberOfTerms())
        out, wall, cpu = run(algorithm, "the vertex shading")
        radiance = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Radiance"))
        extra = {"lit_share": float(np.mean(np.any(radiance > 0, axis=1)))}
    else:
        raise ValueError(f"unknown stage {args.stage}")
    row = {"stage": args.stage, "size": size, "seconds": wall, "cpu_seconds": cpu,
           "peak_mib_before": before, "peak_mib": peak_mib(),
           "output_points": out.GetNumberOfPoints(), **extra}
    print("RESULT " + json.dumps(row), flush=True)


def stage(args, name, size=0):
    """Runs one stage in a child process and returns its row."""
    command = [sys.executable, os.path.abspath(__file__), "--stage", name, "--size", str(size),
               "--output", args.output, "--work", args.work, "--pattern", args.pattern,
               "--texture", str(args.texture), "--terms", str(args.terms),
               "--textons", str(args.textons), "--texels-per-edge", str(args.texels_per_edge)]
    done = subprocess.run(command, capture_output=True, text=True)
    lines = [line for line in done.stdout.splitlines() if line.startswith("RESULT ")]
    if done.returncode != 0 or not lines:
        raise RuntimeError(f"stage {name} ({size}) failed:\n{done.stdout}\n{done.stderr}")
    row = json.loads(lines[-1][len("RESULT "):])
    print(f"{name:12s} {size or '':>7}: {row['seconds']:8.2f} s (CPU {row['cpu_seconds']:8.2f} s), "
          f"peak {row['peak_mib']:7.1f} MiB (after reading its inputs {row['peak_mib_before']:7.1f}), "
          f"{row['output_points']} points", flush=True)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default="build/benchmarks")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--sizes", type=int, nargs="+", default=None,
                        help="vertex counts, default 30000 100000 250000 (quick 5000 10000 20000)")
    parser.add_argument("--pattern", default="hole")
    parser.add_argument("--texture", type=int, default=None, help="sample width, default 64 (quick 32)")
    parser.add_argument("--terms", type=int, default=8)
    parser.add_argument("--textons", type=int, default=32)
    parser.add_argument("--texels-per-edge", type=float, default=1.0)
    parser.add_argument("--stage", choices=STAGES, help=argparse.SUPPRESS)
    parser.add_argument("--size", type=int, default=0, help=argparse.SUPPRESS)
    parser.add_argument("--work", help=argparse.SUPPRESS)
    args, _ = parser.parse_known_args()
    args.texture = args.texture or (32 if args.quick else 64)
    if args.stage:
        child(args)
        return
    sizes = sorted(args.sizes or ([5000, 10000, 20000] if args.quick else [30000, 100000, 250000]))
    os.makedirs(args.output, exist_ok=True)
    args.work = os.path.join(os.path.abspath(args.output), "synthesis_stages")
    os.makedirs(args.work, exist_ok=True)
    extract_bunny(args.output)
    load = os.getloadavg()
    print(f"sizes {sizes}, {args.pattern} {args.texture}^2 sample, load average {load[0]:.2f}", flush=True)

    rows = [stage(args, "clean"), stage(args, "textons")]
    for size in sizes:
        for name in ("retile", "orientation", "synthesis", "shading"):
            rows.append(stage(args, name, size))
    scaling = {}
    for name in ("retile", "orientation", "synthesis", "shading"):
        series = [r for r in rows if r["stage"] == name]
        vertices = np.array([r["output_points"] for r in series], dtype=float)
        seconds = np.array([r["seconds"] for r in series])
        exponent = (float(np.polyfit(np.log(vertices), np.log(seconds), 1)[0])
                    if len(series) > 1 and np.all(seconds > 0) else None)
        scaling[name] = {"vertices": vertices.tolist(), "seconds": seconds.tolist(),
                         "microseconds_per_vertex": (seconds / vertices * 1e6).tolist(),
                         "power_law_exponent": exponent}
        if exponent is not None:
            print(f"{name}: time grows as vertices^{exponent:.2f}")
    largest = sizes[-1]
    at_largest = [r for r in rows if r["size"] in (0, largest)]
    report = {"benchmark": "synthesis_stages", "input": BUNNY, "sizes": sizes,
              "sample": {"pattern": args.pattern, "texels": [args.texture] * 2, "angular_grid": [4] * 4,
                         "terms": args.terms, "textons": args.textons},
              "texels_per_edge": args.texels_per_edge,
              "machine": {"cpus": os.cpu_count(), "load_average_at_start": load,
                          "load_average_at_end": os.getloadavg()},
              "stages": rows,
              "at_largest": {r["stage"]: {"seconds": r["seconds"], "cpu_seconds": r["cpu_seconds"],
                                          "peak_mib": r["peak_mib"]} for r in at_largest},
              "total_seconds_at_largest": sum(r["seconds"] for r in at_largest),
              "scaling": scaling}
    path = os.path.join(args.output, "synthesis_stages.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=1)
    print(f"wrote {path}")
    plots.line_chart([(name, scaling[name]["vertices"], scaling[name]["seconds"]) for name in scaling],
                     os.path.join(args.output, "synthesis_stages.png"),
                     "Synthesis stages on bunny00: time against vertex count", "vertices", "seconds",
                     log_x=True, log_y=True)


if __name__ == "__main__":
    main()

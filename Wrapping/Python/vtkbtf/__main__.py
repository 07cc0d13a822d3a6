"""Command line of vtkbtf: ``python3 -m vtkbtf main --output DIR``."""

import argparse
import json
import os
import sys
import time

import vtkbtf
from vtkbtf import sheets

BUILT_IN_PATTERNS = ("tube", "hole", "bean", "weave")


def generate(pattern, size, grid_n, rays, seed):
    source = vtkbtf.vtkBTFHeightFieldSource()
    if not source.SetPatternByName(pattern):
        raise SystemExit(f"unknown pattern {pattern!r}")
    source.SetTextureSize(size, size)
    source.SetAngularResolution(grid_n, grid_n, grid_n, grid_n)
    source.SetRaysPerTexel(rays)
    source.SetSeed(seed)
    start = time.perf_counter()
    source.Update()
    seconds = time.perf_counter() - start
    if source.GetErrorCode() or source.GetOutput().GetNumberOfPoints() == 0:
        raise SystemExit(f"generating {pattern} failed")
    return source.GetOutput(), seconds


def run_main(args):
    os.makedirs(args.output, exist_ok=True)
    report = {"samples": []}
    for pattern in args.patterns:
        sample, seconds = generate(pattern, args.size, args.grid, args.rays, args.seed)
        problem = vtkbtf.vtkBTFSample.Validate(sample)
        if problem:
            raise SystemExit(f"{pattern}: invalid sample: {problem}")
        grid = vtkbtf.vtkBTFAngularGrid()
        grid.ReadFrom(sample)
        rgb, description = sheets.figure1_sheet(sample, grid)
        path = os.path.join(args.output, f"{pattern}_sheet.png")
        sheets.write_png(rgb, path)
        values = sheets.sample_images(sample)
        entry = {
            "pattern": pattern,
            "texels": [args.size, args.size],
            "angular_grid": list(grid.GetResolution()),
            "images": int(sample.GetDimensions()[2]),
            "rays_per_texel": args.rays,
            "seconds": round(seconds, 3),
            "min": float(values.min()),
            "max": float(values.max()),
            "mean": float(values.mean()),
            "sheet": os.path.basename(path),
        }
        entry.update(description)
        report["samples"].append(entry)
        print(f"{pattern}: {entry['images']} images of {args.size}x{args.size} in "
              f"{seconds:.1f} s, mean {entry['mean']:.4f}, max {entry['max']:.4f} -> {path}")
        del sample, values
    with open(os.path.join(args.output, "report.json"), "w") as stream:
        json.dump(report, stream, indent=2)
    print(f"report: {os.path.join(args.output, 'report.json')}")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m vtkbtf", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    job = commands.add_parser("main", help="generate the built-in samples and their sheets")
    job.add_argument("--output", default="build/main", help="folder for the pictures and report")
    job.add_argument("--patterns", nargs="+", default=list(BUILT_IN_PATTERNS),
                     choices=BUILT_IN_PATTERNS)
    job.add_argument("--size", type=int, default=128, help="texels per side")
    job.add_argument("--grid", type=int, default=8, help="samples per angular dimension")
    job.add_argument("--rays", type=int, default=4, help="jittered rays per texel")
    job.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    if args.command == "main":
        run_main(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Command line of vtkbtf: ``python3 -m vtkbtf main --output DIR``."""

import argparse
import json
import os
import sys
import time

import vtkbtf
from vtkbtf import evaluation, sheets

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


def print_table1(model, channel_names):
    """The paper's Table 1 for each channel: lambda_i, lambda_i^2 and the
    relative residual e_i = sum_{j>i} lambda_j^2 / sum lambda^2 in percent."""
    energy = model.GetFieldData().GetArray("TotalEnergy")
    tables = {}
    for c, name in enumerate(channel_names):
        sigma = [model.GetSpectrum(c).GetValue(i) for i in range(model.GetSpectrum(c).GetNumberOfTuples())]
        total = energy.GetValue(c)
        rows = []
        kept = 0.0
        for i, s in enumerate(sigma[:10]):
            kept += s * s
            rows.append({"i": i + 1, "lambda": s, "lambda2": s * s,
                         "e_percent": 100.0 * max(0.0, total - kept) / total})
        tables[name] = rows
        print(f"Table 1 ({name} channel): i, lambda_i, lambda_i^2, e_i (%)")
        for row in rows:
            print(f"  {row['i']:2d}  {row['lambda']:12.4f}  {row['lambda2']:14.4f}  {row['e_percent']:8.3f}")
    return tables


def factorization_figures(sample, output):
    """Factorize the sample (randomized SVD, 40 terms), print Table 1, and
    write the Fig. 1 sheet of factors and the Fig. 9-style renderings."""
    report = {}
    per_channel = vtkbtf.vtkBTFFactorize()
    per_channel.SetInputData(sample)
    per_channel.SetNumberOfTerms(40)
    start = time.perf_counter()
    per_channel.Update()
    report["seconds_randomized_40_terms"] = round(time.perf_counter() - start, 3)
    model = per_channel.GetOutput()
    report["table1"] = print_table1(model, ("R", "G", "B"))
    # Fig. 1: the luminance-like first channel of the decorrelated model.
    decorrelated = vtkbtf.vtkBTFFactorize()
    decorrelated.SetInputData(sample)
    decorrelated.SetColorModeToDecorrelated()
    decorrelated.SetNumberOfTerms(5)
    decorrelated.Update()
    factors = sheets.factors_sheet(decorrelated.GetOutput(), 0, 5)
    path = os.path.join(output, "hole_factors.png")
    sheets.write_png(factors, path)
    report["factors_sheet"] = os.path.basename(path)
    # Fig. 9: the full sample beside N = 1, 5, 12, 40 on the tiled patch.
    surface = evaluation.quadric_patch(tiling=2.0)
    rows = []
    errors = {}
    for setting in evaluation.SETTINGS[:2]:
        panels = [evaluation.show_textured(surface, sample, setting, size=(300, 300))]
        reference, mask = evaluation.software_render(sample, surface, setting)
        for terms in (1, 5, 12, 40):
            panels.append(evaluation.show_textured(surface, model, setting, terms, size=(300, 300)))
            image, _ = evaluation.software_render(model, surface, setting, terms)
            errors[f"{setting[0]}_N{terms}_psnr_db"] = round(evaluation.psnr(reference, image, mask), 2)
        rows.append(sheets.strip(panels))
    path = os.path.join(output, "hole_renderings.png")
    sheets.write_png(sheets.stack(rows), path)
    report["renderings"] = os.path.basename(path)
    report["renderings_layout"] = "columns: full sample, N = 1, 5, 12, 40; rows: " + ", ".join(
        s[0] for s in evaluation.SETTINGS[:2])
    report["renderings_psnr"] = errors
    print("software renderings of the patch, PSNR against the full sample:",
          ", ".join(f"{k} {v}" for k, v in errors.items()))
    return report


def real_time_model(sample, terms):
    """The model the GPU renderings use (randomized SVD, per channel), with
    the terms of the renderings and of the progressive strip."""
    from vtkbtf.rendering import PROGRESSIVE_TERMS

    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    factorize.SetNumberOfTerms(max(terms, *PROGRESSIVE_TERMS))
    factorize.Update()
    model = vtkbtf.vtkBTFModel()
    model.DeepCopy(factorize.GetOutput())
    return model


def real_time_figures(models, output, terms):
    """vtkBTFPolyDataMapper renderings: each model on the patch and the torus
    under three lights, and a progressive N = 1, 2, 5, 10 strip."""
    from vtkbtf import rendering

    start = time.perf_counter()
    rows = rendering.light_sheet(models, terms)
    path = os.path.join(output, "real_time_lights.png")
    sheets.write_png(sheets.stack([sheets.strip(row) for row in rows]), path)
    last = list(models)[-1]
    strip = rendering.progressive_strip(models[last])
    strip_path = os.path.join(output, f"real_time_progressive_{last}.png")
    sheets.write_png(sheets.strip(strip), strip_path)
    seconds = time.perf_counter() - start
    print(f"real-time renderings ({terms} terms): {path}, {strip_path} in {seconds:.1f} s")
    return {
        "lights_sheet": os.path.basename(path),
        "lights_layout": "rows: " + ", ".join(f"{p} on {s}" for p in models for s in rendering.SURFACES)
        + "; columns: light directions " + ", ".join(str(l) for l in rendering.LIGHTS),
        "progressive_strip": os.path.basename(strip_path),
        "progressive_terms": list(rendering.PROGRESSIVE_TERMS),
        "terms": terms,
        "seconds": round(seconds, 2),
    }


def run_main(args):
    os.makedirs(args.output, exist_ok=True)
    report = {"samples": []}
    models = {}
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
        if pattern == args.factorize:
            report["factorization"] = factorization_figures(sample, args.output)
        if pattern in args.render:
            models[pattern] = real_time_model(sample, args.terms)
        del sample, values
    if models:
        report["real_time"] = real_time_figures(models, args.output, args.terms)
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
    job.add_argument("--render", nargs="*", default=["hole", "bean", "weave"],
                     choices=BUILT_IN_PATTERNS,
                     help="samples rendered with the GPU mapper (none: --render)")
    job.add_argument("--terms", type=int, default=12, help="terms of the GPU renderings")
    job.add_argument("--factorize", default="hole", choices=BUILT_IN_PATTERNS + ("none",),
                     help="the sample to factorize for Table 1 and Figs. 1 and 9")
    args = parser.parse_args(argv)
    if args.command == "main":
        run_main(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The main job (`vtkbtf main`): generate the built-in samples, their Fig.
1-style sheets, Table 1 and the factorization figures of one sample, the
real-time renderings of some, the synthesis of some on libcgal-demo's
bunny (per vertex, and through an atlas and the GPU mapper), and
report.json. Each sample is factorized once, with the most terms
any figure needs; the figures that need fewer take the leading terms
(evaluation.truncate)."""

import json
import os
import tarfile
import tempfile
import time
import types

import vtkbtf
from vtkbtf import commands, evaluation, sheets, synthesis
from vtkbtf.progress import StageError

# Terms of the factorization figures: Table 1 and the software renderings
# of Fig. 9 (clamped to the terms the sample's rank allows).
FIGURE_TERMS = 40
RENDERING_TERMS = (1, 5, 12, 40)

# The synthesis target: libcgal-demo's bunny (CC0), read from the archive
# at run time.
CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"
BUNNY = "data/meshes/bunny00.off"


def say(text):
    print(text, flush=True)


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
        say(f"Table 1 ({name} channel): i, lambda_i, lambda_i^2, e_i (%)")
        for row in rows:
            say(f"  {row['i']:2d}  {row['lambda']:12.4f}  {row['lambda2']:14.4f}  {row['e_percent']:8.3f}")
    return tables


def factorize(pattern, sample, terms, monitor):
    """The sample's one factorization (randomized SVD, per channel) with
    `terms` terms: (the model, seconds)."""
    per_channel = vtkbtf.vtkBTFFactorize()
    per_channel.SetInputData(sample)
    per_channel.SetNumberOfTerms(terms)
    start = time.perf_counter()
    model = vtkbtf.vtkBTFModel()
    model.ShallowCopy(monitor.update(per_channel, f"factorizing {pattern}",
                                     f"{pattern}: factorizing"))
    return model, round(time.perf_counter() - start, 3)


def factorization_figures(pattern, sample, model, output, monitor):
    """Print Table 1 of the sample's factorization (randomized SVD, 40
    terms), and write the Fig. 1 sheet of factors and the Fig. 9-style
    renderings."""
    report = {"sample": pattern}
    terms = model.GetNumberOfTerms()
    report["terms"] = terms
    report["table1"] = print_table1(model, ("R", "G", "B"))
    # Fig. 1: the luminance-like first channel of the decorrelated model.
    decorrelated = vtkbtf.vtkBTFFactorize()
    decorrelated.SetInputData(sample)
    decorrelated.SetColorModeToDecorrelated()
    decorrelated.SetNumberOfTerms(5)
    factors = sheets.factors_sheet(
        monitor.update(decorrelated, f"factorizing {pattern} (decorrelated)",
                       f"{pattern}: factorizing (decorrelated)"), 0, 5)
    path = os.path.join(output, f"{pattern}_factors.png")
    sheets.write_png(factors, path)
    report["factors_sheet"] = os.path.basename(path)
    # Fig. 9: the full sample beside N = 1, 5, 12, 40 on the tiled patch.
    counts = sorted({min(n, terms) for n in RENDERING_TERMS})
    surface = evaluation.quadric_patch(tiling=2.0)
    rows = []
    errors = {}
    for setting in evaluation.SETTINGS[:2]:
        panels = [evaluation.show_textured(surface, sample, setting, size=(300, 300))]
        reference, mask = evaluation.software_render(sample, surface, setting)
        for n in counts:
            panels.append(evaluation.show_textured(surface, model, setting, n, size=(300, 300)))
            image, _ = evaluation.software_render(model, surface, setting, n)
            errors[f"{setting[0]}_N{n}_psnr_db"] = round(evaluation.psnr(reference, image, mask), 2)
        rows.append(sheets.strip(panels))
    path = os.path.join(output, f"{pattern}_renderings.png")
    sheets.write_png(sheets.stack(rows), path)
    report["renderings"] = os.path.basename(path)
    report["renderings_terms"] = counts
    report["renderings_layout"] = "columns: full sample, " + ", ".join(
        f"N = {n}" for n in counts) + "; rows: " + ", ".join(s[0] for s in evaluation.SETTINGS[:2])
    report["renderings_psnr"] = errors
    say(f"{pattern}: factorized with {terms} terms; software renderings of the patch, PSNR against "
        "the full sample: " + ", ".join(f"{k} {v}" for k, v in errors.items()))
    return report


def real_time_terms(terms):
    """The terms of the GPU renderings and of the progressive strip."""
    from vtkbtf.rendering import PROGRESSIVE_TERMS

    return max(terms, *PROGRESSIVE_TERMS)


def real_time_figures(models, output, terms):
    """vtkBTFPolyDataMapper renderings: each model on the patch and the torus
    under three lights, and a progressive N = 1, 2, 5, 10 strip."""
    from vtkbtf import rendering

    # The mapper sums at most the terms a model holds.
    used = min([terms] + [model.GetNumberOfTerms() for model in models.values()])
    start = time.perf_counter()
    rows = rendering.light_sheet(models, used)
    path = os.path.join(output, "real_time_lights.png")
    sheets.write_png(sheets.stack([sheets.strip(row) for row in rows]), path)
    last = list(models)[-1]
    strip = rendering.progressive_strip(models[last])
    strip_path = os.path.join(output, f"real_time_progressive_{last}.png")
    sheets.write_png(sheets.strip(strip), strip_path)
    seconds = time.perf_counter() - start
    say(f"real-time renderings ({used} terms): {path}, {strip_path} in {seconds:.1f} s")
    return {
        "lights_sheet": os.path.basename(path),
        "lights_layout": "rows: " + ", ".join(f"{p} on {s}" for p in models
                                              for s in rendering.SHEET_SURFACES)
        + "; columns: light directions " + ", ".join(str(l) for l in rendering.LIGHTS),
        "progressive_strip": os.path.basename(strip_path),
        "progressive_terms": list(rendering.PROGRESSIVE_TERMS),
        "terms": used,
        "seconds": round(seconds, 2),
    }


def synthesis_options(args):
    """The settings of vtkbtf synthesize that the main job uses."""
    return types.SimpleNamespace(
        size=args.size, grid=args.grid, rays=args.rays, seed=args.seed,
        terms=args.synthesis_terms, textons=args.synthesis_textons, scale=None, levels=None,
        exposure=3.0,
        image_size=(400, 400), view=synthesis.VIEW_FROM, view_up=synthesis.VIEW_UP,
        max_hausdorff=args.synthesis_hausdorff,
        # The splatted models (150 MB each at 1024^2 texels and 12 terms)
        # are not kept: the pictures, times and PSNR are the main job's.
        write_model=False)


def read_bunny(monitor):
    """bunny00.off from libcgal-demo's data archive, through a temporary
    folder (the mesh is not kept)."""
    try:
        with tarfile.open(CGAL_DATA) as archive, tempfile.TemporaryDirectory() as folder:
            archive.extract(BUNNY, folder)
            return synthesis.read_surface(os.path.join(folder, BUNNY), monitor)
    except (OSError, KeyError, tarfile.TarError) as error:
        raise StageError(f"reading {BUNNY} from {CGAL_DATA} (Debian's libcgal-demo, which "
                         f"scripts/setup.sh installs): {error}") from None


def synthesis_figures(models, factorize_seconds, args, monitor):
    """Each model synthesized on the bunny, retiled and oriented once for
    all of them, with one atlas of the bunny (synthesis.ATLAS_SIZE texels,
    written as bunny00_atlas.vtp) carrying the orientation field: the
    per-vertex pictures, texton maps, meshes, the GPU mapper's pictures,
    progressive strip, frame rate and PSNR against the per-vertex pictures,
    and the times of every stage."""
    timer = synthesis.Timer()
    start = time.perf_counter()
    bunny = read_bunny(monitor)
    timer.add("read", time.perf_counter() - start)
    atlas = synthesis.atlas_of(bunny, "bunny00", synthesis.ATLAS_SIZE, synthesis.ATLAS_GUTTER,
                               monitor, timer)
    mesh, mesh_report = synthesis.prepare_mesh(
        bunny, "bunny00", args.synthesis_vertices, None, args.synthesis_hausdorff,
        synthesis.VIEW_UP, monitor, timer)
    atlas = synthesis.carry_orientation(atlas, mesh, "bunny00", args.synthesis_hausdorff, monitor,
                                        timer, os.path.join(args.output, "bunny00_atlas.vtp"))
    mesh_report["seconds"] = dict(timer.seconds)
    say(f"bunny00: {mesh_report['input_vertices']} vertices, retiled to "
        f"{mesh_report['vertices']} and oriented, its atlas made in "
        + ", ".join(f"{k} {v:.1f} s" for k, v in timer.seconds.items()))
    options = synthesis_options(args)
    patterns = []
    for pattern, model in models.items():
        pattern_timer = synthesis.Timer()
        pattern_timer.add("factorize", factorize_seconds[pattern])
        entry = synthesis.synthesize_pattern(pattern, mesh, mesh_report, options, args.output,
                                             monitor, pattern_timer, (None, model), atlas)
        say(f"{pattern} on bunny00: " + ", ".join(synthesis.written_files(entry)) + " in "
            + ", ".join(f"{k} {v:.1f} s" for k, v in entry["seconds"].items()))
        say(f"{pattern} on bunny00: " + synthesis.mapper_summary(entry, atlas[1]))
        patterns.append(entry)
    return {"mesh": {"file": f"{CGAL_DATA}:{BUNNY}", **mesh_report}, "atlas": atlas[1],
            "patterns": patterns}


def run(args, monitor):
    os.makedirs(args.output, exist_ok=True)
    report = {"samples": []}
    models, synthesis_models, factorize_seconds = {}, {}, {}
    for pattern in args.patterns:
        source = commands.height_field_source(pattern, args.size, args.grid, args.rays, args.seed)
        start = time.perf_counter()
        sample = monitor.update(source, f"generating {pattern}", f"{pattern}: ray tracing")
        seconds = time.perf_counter() - start
        problem = vtkbtf.vtkBTFSample.Validate(sample)
        if problem:
            raise StageError(f"{pattern}: invalid sample: {problem}")
        grid = vtkbtf.vtkBTFAngularGrid()
        grid.ReadFrom(sample)
        rgb, description = sheets.figure1_sheet(sample, grid)
        path = os.path.join(args.output, f"{pattern}_sheet.png")
        sheets.write_png(rgb, path)
        values = vtkbtf.sample_array(sample)
        entry = {
            "pattern": pattern,
            "texels": [args.size, args.size],
            "angular_grid": list(grid.GetResolution()),
            "images": int(sample.GetDimensions()[2]),
            "rays_per_texel": args.rays,
            "seed": args.seed,
            "seconds": round(seconds, 3),
            "min": float(values.min()),
            "max": float(values.max()),
            "mean": float(values.mean()),
            "sheet": os.path.basename(path),
        }
        entry.update(description)
        report["samples"].append(entry)
        say(f"{pattern}: {entry['images']} images of {args.size}x{args.size} in "
            f"{seconds:.1f} s, mean {entry['mean']:.4f}, max {entry['max']:.4f} -> {path}")
        needed = [FIGURE_TERMS] if pattern == args.factorize else []
        needed += [real_time_terms(args.terms)] if pattern in args.render else []
        needed += [args.synthesis_terms] if pattern in args.synthesize else []
        if needed:
            model, seconds = factorize(pattern, sample, max(needed), monitor)
            entry["factorized_terms"] = model.GetNumberOfTerms()
            entry["seconds_factorize"] = factorize_seconds[pattern] = seconds
            if pattern == args.factorize:
                report["factorization"] = factorization_figures(pattern, sample, model,
                                                                args.output, monitor)
                report["factorization"]["seconds_randomized"] = seconds
            if pattern in args.render:
                models[pattern] = evaluation.truncate(model, real_time_terms(args.terms))
            if pattern in args.synthesize:
                synthesis_models[pattern] = evaluation.truncate(model, args.synthesis_terms)
            del model
        del sample, values, source
    if models:
        report["real_time"] = real_time_figures(models, args.output, args.terms)
    if synthesis_models:
        report["synthesis"] = synthesis_figures(synthesis_models, factorize_seconds, args,
                                                monitor)
    path = os.path.join(args.output, "report.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)
    say(f"report: {path}")

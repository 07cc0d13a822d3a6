"""The work of the command line's subcommands: generate, factorize, render,
inspect and synthesize. Each takes the parsed (and already checked) arguments and a
progress.Monitor, prints what it did to stdout, and raises
progress.StageError when a VTK algorithm fails."""

import json
import os
import time

from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

import vtkbtf
from vtkbtf import arrays, evaluation, meshes, sheets
from vtkbtf.progress import StageError

Source = vtkbtf.vtkBTFHeightFieldSource
PATTERNS = tuple(Source.GetPatternName(p) for p in range(Source.Tube, Source.User))
METHODS = {"exact": vtkbtf.vtkBTFFactorize.Exact, "gram": vtkbtf.vtkBTFFactorize.Gram,
           "randomized": vtkbtf.vtkBTFFactorize.Randomized}
COLOUR_MODES = {"per-channel": vtkbtf.vtkBTFFactorize.PerChannel,
                "decorrelated": vtkbtf.vtkBTFFactorize.Decorrelated}
QUANTIZATIONS = {"float32": vtkbtf.vtkBTFModel.Float32, "float16": vtkbtf.vtkBTFModel.Float16,
                 "int8": vtkbtf.vtkBTFModel.Int8}
COLOUR_MODELS = {vtkbtf.vtkBTFModel.RGB: "RGB", vtkbtf.vtkBTFModel.LinearTransform: "linear transform",
                 vtkbtf.vtkBTFModel.LogYUV: "log-YUV", vtkbtf.vtkBTFModel.LogRGB: "log-RGB"}
PIXEL_TYPES = {vtkbtf.vtkBTFSampleWriter.FLOAT32: "float32", vtkbtf.vtkBTFSampleWriter.HALF: "half"}


def say(text):
    print(text, flush=True)


def input_kind(path):
    """What a path holds: "folder" (an image folder), "ubo2014" (a `.btf`
    file), "model" or "sample" (vtkbtf OpenEXR files, told by their
    header), or None."""
    if os.path.isdir(path):
        return "folder"
    if not os.path.isfile(path):
        return None
    if path.lower().endswith(".btf"):
        return "ubo2014"
    readers = (("model", vtkbtf.vtkBTFModelReader), ("sample", vtkbtf.vtkBTFSampleReader))
    for kind, reader in readers:
        if reader().CanReadFile(path):
            return kind
    # CanReadFile also wants the file whole; a damaged one goes to the reader
    # whose information pass (the header alone) accepts it, to say what is
    # wrong when it reads.
    for kind, reader in readers:
        quiet = reader()
        for target in (quiet, quiet.GetExecutive()):
            target.AddObserver("ErrorEvent", lambda *args: None)
        quiet.SetFileName(path)
        if quiet.GetExecutive().UpdateInformation():
            return kind
    return None


def grid_text(resolution):
    if resolution is None:
        return "irregular directions (no angular grid)"
    return "grid " + " x ".join(str(n) for n in resolution) + " (s_v, t_v, s_l, t_l)"


def height_field_source(pattern, size, grid_n, rays, seed):
    """A vtkBTFHeightFieldSource for a built-in pattern on an n^4 grid."""
    source = Source()
    if not source.SetPatternByName(pattern):
        raise StageError(f"unknown pattern {pattern!r}")
    source.SetTextureSize(size, size)
    source.SetAngularResolution(grid_n, grid_n, grid_n, grid_n)
    source.SetRaysPerTexel(rays)
    source.SetSeed(seed)
    return source


def generate(args, monitor):
    source = height_field_source(args.pattern, args.size, args.grid, args.rays, args.seed)
    start = time.perf_counter()
    sample = monitor.update(source, f"generating {args.pattern}", f"ray tracing {args.pattern}")
    seconds = time.perf_counter() - start
    writer = vtkbtf.vtkBTFSampleWriter()
    writer.SetInputData(sample)
    writer.SetFileName(args.output)
    monitor.write(writer, f"writing {args.output}", f"writing {os.path.basename(args.output)}")
    x, y, m = sample.GetDimensions()
    rays = f"{args.rays} ray{'s' if args.rays > 1 else ''}"
    say(f"{args.output}: {args.pattern}, {x} x {y} texels, {m} images on the "
        f"{grid_text(arrays.grid_resolution(sample))}, {rays} per texel, seed {args.seed}; "
        f"ray traced in {seconds:.1f} s, {os.path.getsize(args.output)} bytes")


def read_sample(path, monitor):
    """A BTF sample from a vtkbtf sample file, a UBO2014 `.btf` file or an
    image folder."""
    kind = input_kind(path)
    if kind == "folder":
        reader = vtkbtf.vtkBTFImageFolderReader()
        reader.SetDirectoryName(path)
    else:
        reader = vtkbtf.vtkBTFUBO2014Reader() if kind == "ubo2014" else vtkbtf.vtkBTFSampleReader()
        reader.SetFileName(path)
    return monitor.read(reader, path)


def factorize(args, monitor):
    sample = read_sample(args.input, monitor)
    x, y, m = sample.GetDimensions()
    say(f"{args.input}: {x} x {y} texels, {m} images, "
        f"{grid_text(arrays.grid_resolution(sample))}")
    if arrays.grid_resolution(sample) is None:
        reparameterize = vtkbtf.vtkBTFReparameterize()
        reparameterize.SetInputData(sample)
        reparameterize.SetResolution(args.grid)
        sample = monitor.update(reparameterize, "reparameterizing",
                                f"reparameterizing onto {args.grid}^4")
        say(f"reparameterized onto the {grid_text(arrays.grid_resolution(sample))}: "
            f"{sample.GetDimensions()[2]} images")
    factorization = vtkbtf.vtkBTFFactorize()
    factorization.SetInputData(sample)
    factorization.SetMethod(METHODS[args.method])
    factorization.SetColorMode(COLOUR_MODES[args.colour])
    factorization.SetSeed(args.seed)
    if args.error_budget is not None:
        factorization.SetResidualBudget(args.error_budget)
        factorization.SetMaximumNumberOfTerms(args.max_terms)
        asked = f"relative residual at most {args.error_budget:g} with at most {args.max_terms} terms"
    else:
        factorization.SetNumberOfTerms(args.terms)
        asked = f"{args.terms} terms"
    start = time.perf_counter()
    model = monitor.update(factorization, "factorizing", f"factorizing ({args.method})")
    seconds = time.perf_counter() - start
    terms = model.GetNumberOfTerms()
    residual = factorization.GetRelativeResidual()
    say(f"factorized ({args.method}, {args.colour}, asked for {asked}): {terms} terms per "
        f"channel, relative residual e = {residual:.4g} (largest over the channels), "
        f"{seconds:.1f} s")
    if args.quantization != "float32":
        quantize = vtkbtf.vtkBTFQuantize()
        quantize.SetInputData(model)
        quantize.SetQuantization(QUANTIZATIONS[args.quantization])
        model = monitor.update(quantize, "quantizing", f"quantizing to {args.quantization}")
        say(f"quantized to {args.quantization}: added RMSE {quantize.GetAddedRMSE():.4g} "
            f"({100.0 * quantize.GetAddedRelativeError():.3g}% of the model's RMS)")
    writer = vtkbtf.vtkBTFModelWriter()
    writer.SetInputData(model)
    writer.SetFileName(args.output)
    monitor.write(writer, f"writing {args.output}", f"writing {os.path.basename(args.output)}")
    size = writer.GetFileSize()
    raw = vtkbtf.vtkBTFModelWriter.GetRawSampleSize(model)
    say(f"{args.output}: {terms} terms x {model.GetNumberOfChannels()} channels, "
        f"{args.quantization}, {size} bytes (the float32 sample: {raw} bytes, "
        f"{raw / size:.1f} : 1)")


def read_model(path, monitor):
    reader = vtkbtf.vtkBTFModelReader()
    reader.SetFileName(path)
    model = vtkbtf.vtkBTFModel()
    model.ShallowCopy(monitor.read(reader, path))
    return model


def render(args, monitor):
    from vtkbtf import rendering

    model = read_model(args.model, monitor)
    if arrays.grid_resolution(model) is None:
        raise StageError(f"{args.model}: the model has irregular directions (no angular grid), "
                         "which the GPU mapper cannot use: factorize the sample again with "
                         "'factorize', which reparameterizes it onto a grid")
    if args.mesh is not None:
        surface = meshes.surface(args.mesh, args.tcoords, monitor)
        eye, focal, name = args.camera, args.focal, os.path.basename(args.mesh)
    else:
        make, eye, focal = rendering.SURFACES[args.surface]
        surface, name = make(), args.surface
        if args.camera is not None:
            eye, focal = args.camera, args.focal
        elif args.focal is not None:
            focal = args.focal
    terms = args.terms if args.terms is not None else model.GetNumberOfTerms()
    lights = args.light if args.light else [rendering.LIGHTS[0]]
    with monitor.stage("rendering"):
        try:
            image, rendered = rendering.render_frame(
                model, surface, eye, focal, lights, terms, tuple(args.size), args.exposure,
                view_up=args.view_up, view_angle=args.view_angle, background=args.background,
                tiling=args.tiling, light_intensity=args.light_intensity)
        except RuntimeError as error:
            raise StageError(f"rendering: {error}") from None
    sheets.write_png(image, args.output)
    say(f"{args.output}: {args.size[0]} x {args.size[1]}, {args.model} on {name}, {rendered} of "
        f"the model's {model.GetNumberOfTerms()} terms, {len(lights)} "
        f"light{'s' if len(lights) > 1 else ''}")


def describe_sample(path, monitor):
    reader = vtkbtf.vtkBTFSampleReader()
    reader.SetFileName(path)
    sample = monitor.read(reader, path)
    x, y, m = sample.GetDimensions()
    values = arrays.sample_array(sample)
    return {
        "file": path,
        "kind": "sample",
        "format": "vtkbtf sample file (OpenEXR)",
        "pixel_type": PIXEL_TYPES.get(reader.GetFilePixelType(), "unknown"),
        "texels": [x, y],
        "images": m,
        "angular_grid": arrays.grid_resolution(sample),
        "values": {"min": float(values.min()), "max": float(values.max()),
                   "mean": float(values.mean(dtype="float64"))},
        "file_bytes": os.path.getsize(path),
        "float32_bytes": x * y * m * 3 * 4,
    }


def describe_model(path, monitor):
    model = read_model(path, monitor)
    channels = model.GetNumberOfChannels()
    names = ["R", "G", "B"] if model.GetColorModel() == model.RGB and channels == 3 else \
        [f"c{c}" for c in range(channels)]
    spectra = arrays.spectra(model)
    transform = [0.0] * 9
    model.GetColorTransform(transform)
    energy = model.GetFieldData().GetArray("TotalEnergy")
    terms = model.GetNumberOfTerms()
    raw = vtkbtf.vtkBTFModelWriter.GetRawSampleSize(model)
    size = os.path.getsize(path)
    quantization = {v: k for k, v in QUANTIZATIONS.items()}[model.GetQuantization()]
    return {
        "file": path,
        "kind": "model",
        "format": "vtkbtf model file (OpenEXR)",
        "texels": [model.GetWidth(), model.GetHeight()],
        "images": int(model.GetNumberOfImages()),
        "terms": terms,
        "channels": names,
        "colour_model": COLOUR_MODELS[model.GetColorModel()],
        "colour_transform": transform,
        "light_cosine_factor": bool(model.GetLightCosineFactor()),
        "quantization": quantization,
        "angular_grid": arrays.grid_resolution(model),
        "tiling": list(model.GetTiling()),
        "spectrum_head": {name: [float(s) for s in spectrum[:8]]
                          for name, spectrum in zip(names, spectra)},
        "relative_residual": evaluation.residual(model, terms) if energy is not None else None,
        "file_bytes": size,
        "float32_sample_bytes": raw,
        "compression": raw / size,
    }


def describe_ubo2014(path, monitor):
    """The header of a UBO2014 file (the payload is not decoded)."""
    reader = vtkbtf.vtkBTFUBO2014Reader()
    reader.SetFileName(path)
    monitor.watch(reader)
    reader.UpdateInformation()
    monitor.check(f"reading {path}")
    views, lights = reader.GetNumberOfViews(), reader.GetNumberOfLights()
    width, height = reader.GetWidth(), reader.GetHeight()
    return {
        "file": path,
        "kind": "ubo2014",
        "format": f"UBO2014 .btf ({reader.GetSignature()}, header version {reader.GetHeaderVersion()})",
        "texels": [width, height],
        "images": views * lights,
        "views": views,
        "lights_per_view": lights,
        "channels": reader.GetNumberOfChannels(),
        "colour_model": reader.GetColorModel(),
        "cosine_flag": reader.GetCosineFlag(),
        "angular_grid": None,
        "file_bytes": os.path.getsize(path),
        "float32_bytes": width * height * views * lights * 3 * 4,
    }


def describe_folder(path, monitor):
    """The images an image folder holds (their names; the pixels are not read)."""
    reader = vtkbtf.vtkBTFImageFolderReader()
    reader.SetDirectoryName(path)
    monitor.watch(reader)
    reader.UpdateInformation()
    monitor.check(f"reading {path}")
    extent = reader.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
    width, height = extent[1] - extent[0] + 1, extent[3] - extent[2] + 1
    images = reader.GetNumberOfImages()
    return {
        "file": path,
        "kind": "folder",
        "format": "image folder (UTIA-style names)",
        "texels": [width, height],
        "images": images,
        "ignored_files": reader.GetNumberOfIgnoredFiles(),
        "angular_grid": None,
        "float32_bytes": width * height * images * 3 * 4,
    }


def text_lines(info):
    """The human-readable form of an inspect dictionary."""
    kinds = {"sample": "BTF sample", "model": "BTF model", "ubo2014": "BTF sample",
             "folder": "BTF sample"}
    lines = [f"{info['file']}: {kinds[info['kind']]}, {info['format']}"]

    def row(name, value):
        lines.append(f"  {name:<20} {value}")

    row("texels", f"{info['texels'][0]} x {info['texels'][1]}")
    row("images", info["images"])
    row("directions", grid_text(info["angular_grid"]))
    if info["kind"] == "sample":
        row("pixel type", info["pixel_type"])
        v = info["values"]
        row("values", f"min {v['min']:.6g}, max {v['max']:.6g}, mean {v['mean']:.6g}")
    if info["kind"] == "model":
        row("terms", f"{info['terms']} per channel")
        row("channels", ", ".join(info["channels"]))
        row("colour model", info["colour_model"])
        if info["colour_model"] != "RGB":
            row("colour transform", " ".join(f"{t:.6g}" for t in info["colour_transform"]))
        row("light cosine factor", "on" if info["light_cosine_factor"] else "off")
        row("quantization", info["quantization"])
        row("tiling", f"{info['tiling'][0]:g} x {info['tiling'][1]:g}")
        for name, head in info["spectrum_head"].items():
            row(f"spectrum {name}", ", ".join(f"{s:.6g}" for s in head))
        if info["relative_residual"] is not None:
            row("relative residual", f"{info['relative_residual']:.6g} at {info['terms']} terms")
    if info["kind"] == "ubo2014":
        row("views x lights", f"{info['views']} x {info['lights_per_view']}")
        row("channels", info["channels"])
        row("colour model", info["colour_model"])
        row("cosine flag", info["cosine_flag"])
    if info["kind"] == "folder":
        row("ignored files", info["ignored_files"])
    sizes = []
    if "file_bytes" in info:
        sizes.append(f"{info['file_bytes']} bytes on disk")
    raw = info.get("float32_bytes", info.get("float32_sample_bytes"))
    sizes.append(f"{raw} bytes as a float32 RGB sample")
    if "compression" in info:
        sizes.append(f"compression {info['compression']:.1f} : 1")
    row("size", ", ".join(sizes))
    return lines


def inspect(args, monitor):
    describe = {"sample": describe_sample, "model": describe_model, "ubo2014": describe_ubo2014,
                "folder": describe_folder}[input_kind(args.file)]
    info = describe(args.file, monitor)
    if args.json:
        say(json.dumps(info, indent=2))
    else:
        say("\n".join(text_lines(info)))


def synthesize(args, monitor):
    from vtkbtf import synthesis

    os.makedirs(args.output, exist_ok=True)
    timer = synthesis.Timer()
    start = time.perf_counter()
    name = os.path.basename(args.mesh)
    mesh = synthesis.read_surface(args.mesh, monitor)
    timer.add("read", time.perf_counter() - start)
    atlas = synthesis.atlas_of(mesh, name, args.atlas_size, args.atlas_gutter, monitor, timer)
    prepared, mesh_report = synthesis.prepare_mesh(
        mesh, name, args.vertices, args.edge_length, args.max_hausdorff, args.direction,
        monitor, timer)
    say(f"{args.mesh}: {mesh_report['input_vertices']} vertices; retiled and oriented: "
        f"{mesh_report['vertices']} vertices, mean edge {mesh_report['mean_edge_length']:.4g}")
    atlas = synthesis.carry_orientation(
        atlas, prepared, name, args.max_hausdorff, monitor, timer,
        os.path.join(args.output, os.path.splitext(name)[0] + "_atlas.vtp"))
    report = synthesis.synthesize_pattern(args.pattern, prepared, mesh_report, args, args.output,
                                          monitor, timer, atlas=atlas)
    report = {"mesh": {"file": args.mesh, **mesh_report}, "atlas": atlas[1], **report}
    path = os.path.join(args.output, "report.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)
    metrics = report["synthesis"]
    say(f"{args.pattern} on {name}: {args.terms} terms, {args.textons} textons, "
        f"{report['texels_per_edge']:.3g} texels per edge; neighbourhood error mean "
        f"{metrics[vtkbtf.vtkBTFSurfaceSynthesis.NEIGHBOURHOOD_ERROR_MEAN()]:.4g}, coherence "
        f"{metrics[vtkbtf.vtkBTFSurfaceSynthesis.COHERENCE()]:.3f}")
    say(synthesis.mapper_summary(report, report["atlas"]))
    say("seconds: " + ", ".join(f"{k} {v:.1f}" for k, v in report["seconds"].items()))
    for file_name in synthesis.written_files(report):
        say(os.path.join(args.output, file_name))
    say(path)

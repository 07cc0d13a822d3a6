"""The factorization trade-off benchmark (issue: factorization, item 6).

For each built-in sample: N x {float32, float16, 8-bit} x {per channel,
decorrelated}: the residual e and the RMSE on the sample, the PSNR of
software renderings of the model against the full sample on the tiled
quadric patch under three view/light settings (one grazing), and the model
size against the raw size. On the first sample, the exact dense SVD, the
Gram eigen-decomposition and the randomized SVD to N = 40: time, peak
memory, residuals, and the Gram method's loss of precision on small
singular values; and the randomized SVD against scikit-learn's
randomized_svd (when scikit-learn is installed, e.g. in a virtual
environment with the system site packages; not installed by setup). Writes factorization.json and PNG plots (the spectrum, as
the paper's Fig. 8, and error against size) into the output folder.

    scripts/benchmark.sh factorization [--quick]
"""

import argparse
import json
import os
import tempfile
import time

import numpy as np
from vtkmodules.util import numpy_support

from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbtf
from vtkbtf import evaluation

import plots  # beside this script

TERMS = (1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 24, 32, 40)
QUANTIZATIONS = (("float32", "Float32"), ("float16", "Float16"), ("int8", "Int8"))
COLOUR_MODES = (("per_channel", "PerChannel"), ("decorrelated", "Decorrelated"))


def peak_rss_bytes():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    return 0


def reset_peak_rss():
    """Linux: writing 5 to clear_refs resets the peak RSS (VmHWM)."""
    try:
        with open("/proc/self/clear_refs", "w") as refs:
            refs.write("5")
        return True
    except OSError:
        return False


def current_rss_bytes():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    return 0


def factorize(sample, method, terms, colour="PerChannel", seed=None):
    """(model, seconds, bytes the run added to the resident set at its peak);
    seed: the randomized method's, when given."""
    f = vtkbtf.vtkBTFFactorize()
    f.SetInputData(sample)
    getattr(f, "SetMethodTo" + method)()
    getattr(f, "SetColorModeTo" + colour)()
    f.SetNumberOfTerms(terms)
    if seed is not None:
        f.SetSeed(seed)
    reset_peak_rss()
    before = current_rss_bytes()
    start = time.perf_counter()
    f.Update()
    seconds = time.perf_counter() - start
    peak = max(0, peak_rss_bytes() - before)
    model = vtkbtf.vtkBTFModel()
    model.ShallowCopy(f.GetOutput())
    return model, seconds, peak


def compare_methods(sample, sample_bytes, terms=40):
    """Exact, Gram and randomized SVD on one sample, same run."""
    results = {}
    spectra = {}
    for name in ("Exact", "Gram", "Randomized"):
        model, seconds, extra = factorize(sample, name, terms)
        # Peak memory of the factorization: the input plus what it added.
        peak = sample_bytes + extra
        spectra[name] = numpy_support.vtk_to_numpy(model.GetSpectrum(0)).copy()
        results[name.lower()] = {
            "seconds": {"value": seconds, "unit": "s"},
            "added_memory": {"value": extra, "unit": "bytes",
                             "note": "peak resident set during the run minus the resident set before it"},
            "peak_memory_over_input": {"value": peak / sample_bytes, "unit": "ratio",
                                       "baseline": "the sample's BTF array (input)",
                                       "target": "<= 1.5 for randomized"},
            "residual_e": {"value": evaluation.residual(model, terms), "unit": "ratio"},
        }
        print(f"  {name:10s} N={terms}: {seconds:8.2f} s, peak {peak / 2**20:8.0f} MiB "
              f"({peak / sample_bytes:.2f} x input), e = {results[name.lower()]['residual_e']['value']:.6g}")
    exact, randomized = results["exact"], results["randomized"]
    results["randomized_speedup_over_exact"] = {
        "value": exact["seconds"]["value"] / randomized["seconds"]["value"], "unit": "ratio",
        "baseline": "exact dense SVD, same run", "target": ">= 20"}
    results["randomized_residual_over_exact"] = {
        "value": randomized["residual_e"]["value"] / max(exact["residual_e"]["value"], 1e-300),
        "unit": "ratio", "baseline": "exact dense SVD, same run", "target": "<= 1.001"}
    # Gram: relative error of each singular value against the exact one.
    exact_sigma, gram_sigma = spectra["Exact"], spectra["Gram"]
    count = min(len(exact_sigma), len(gram_sigma))
    relative = np.abs(gram_sigma[:count] - exact_sigma[:count]) / np.maximum(exact_sigma[:count], 1e-300)
    ratio = exact_sigma[:count] / exact_sigma[0]
    lost = np.nonzero(relative > 1e-3)[0]
    results["gram_precision"] = {
        "first_index_off_by_1e-3": int(lost[0]) if len(lost) else None,
        "sigma_over_sigma1_there": float(ratio[lost[0]]) if len(lost) else None,
        "max_relative_error_first_40": float(relative[:40].max()),
        "relative_error_by_sigma_ratio": [
            {"sigma_over_sigma1": float(ratio[i]), "relative_error": float(relative[i])}
            for i in np.unique(np.geomspace(1, count, 24).astype(int) - 1)],
        "note": "eigenvalues of A^T A are accurate to eps * sigma_1^2, so sigma_i below about "
                "sqrt(eps) sigma_1 (1e-8 in double) lose their precision",
    }
    print(f"  Gram: first singular value off by > 1e-3 at index {results['gram_precision']['first_index_off_by_1e-3']}"
          f" (sigma/sigma_1 = {results['gram_precision']['sigma_over_sigma1_there']})")
    return results, spectra["Exact"]


def compare_scikit_learn(sample, exact_residual, terms=40, repeats=3):
    """vtkBTFFactorize's randomized SVD against scikit-learn's randomized_svd
    with the same parameters (N + 20 columns, 3 power iterations) on float32
    channel matrices (texels x images, made before the clock starts), same
    process, runs interleaved, each repeat with its own seed on both sides
    (the residual of one seed is noise of a few 1e-4 around the median): the
    medians' time ratio and both median residuals over the exact one.
    Recorded as not measured when scikit-learn is not installed."""
    try:
        from sklearn.utils.extmath import randomized_svd
    except ImportError:
        return {"measured": False, "note": "scikit-learn is not installed"}
    dims = sample.GetDimensions()
    texels, images = dims[0] * dims[1], dims[2]
    values = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample)).reshape(images, texels, 3)
    channels = [np.ascontiguousarray(values[:, :, c].T) for c in range(3)]
    total = sum(float(np.sum(channel.astype(np.float64) ** 2)) for channel in channels)
    times = {"scikit_learn": [], "vtkbtf": []}
    residuals = {"scikit_learn": [], "vtkbtf": []}
    for repeat in range(repeats):
        start = time.perf_counter()
        kept = 0.0
        for channel in channels:
            _, sigma, _ = randomized_svd(channel, terms, n_oversamples=20, n_iter=3,
                                         random_state=repeat)
            kept += float(np.sum(sigma.astype(np.float64) ** 2))
        times["scikit_learn"].append(time.perf_counter() - start)
        residuals["scikit_learn"].append(max(0.0, total - kept) / total)
        model, seconds, _ = factorize(sample, "Randomized", terms, seed=repeat + 1)
        times["vtkbtf"].append(seconds)
        residuals["vtkbtf"].append(evaluation.residual(model, terms))
    median = {name: float(np.median(t)) for name, t in times.items()}
    over_exact = {name: float(np.median(r)) / max(exact_residual, 1e-300)
                  for name, r in residuals.items()}
    result = {
        "measured": True,
        "parameters": {"terms": terms, "oversampling": 20, "power_iterations": 3,
                       "scikit_learn_input": "float32, one texels x images matrix per channel",
                       "seeds": "repeat r: random_state r, vtkBTFFactorize Seed r + 1"},
        "seconds": {name: {"values": t, "median": median[name], "unit": "s"} for name, t in times.items()},
        "residual_over_exact": {name: {"values": [r / max(exact_residual, 1e-300) for r in residuals[name]],
                                       "median": over_exact[name]} for name in residuals},
        "speedup_over_scikit_learn": {
            "value": median["scikit_learn"] / median["vtkbtf"], "unit": "ratio",
            "baseline": "scikit-learn randomized_svd, same run, interleaved, medians", "target": ">= 1.5"},
        "residual_not_higher": over_exact["vtkbtf"] <= over_exact["scikit_learn"],
    }
    print(f"  scikit-learn randomized_svd: {median['scikit_learn']:.2f} s (median e / exact "
          f"{over_exact['scikit_learn']:.6f}), vtkBTFFactorize {median['vtkbtf']:.2f} s "
          f"(median e / exact {over_exact['vtkbtf']:.6f}): "
          f"{result['speedup_over_scikit_learn']['value']:.2f} x faster")
    return result


def gram_precision_synthetic():
    """The Gram method against the exact SVD on a sample whose spectrum
    falls from 1 to 1e-12 (64 x 32 texels, 512 images): where the singular
    values it computes part from the exact ones."""
    rng = np.random.default_rng(8)
    texels, images, rank = 64 * 32, 512, 512
    u, _ = np.linalg.qr(rng.standard_normal((texels, rank)))
    v, _ = np.linalg.qr(rng.standard_normal((images, rank)))
    sigma = np.logspace(0, -12, rank)
    a = (u * sigma) @ v.T  # texels x images
    grid = vtkbtf.vtkBTFAngularGrid()
    grid.SetResolution(4, 4, 4, 8)
    sample = vtkImageData()
    vtkbtf.vtkBTFSample.Allocate(sample, 64, 32, images)
    grid.StoreIn(sample)
    values = numpy_support.vtk_to_numpy(vtkbtf.vtkBTFSample.GetBTFArray(sample)).reshape(images, texels, 3)
    values[:] = (a.T * 1e3)[:, :, None]
    spectra = {}
    for method in ("Exact", "Gram"):
        model, _, _ = factorize(sample, method, 1)
        spectra[method] = numpy_support.vtk_to_numpy(model.GetSpectrum(0)).copy()
    exact, gram = spectra["Exact"], spectra["Gram"]
    relative = np.abs(gram - exact) / exact
    ratio = exact / exact[0]
    parted = np.nonzero(relative > 1e-3)[0]
    return {
        "note": "a float32 sample; both methods see the same rounded matrix, so the exact SVD "
                "is the reference",
        "first_index_off_by_1e-3": int(parted[0]) if len(parted) else None,
        "sigma_over_sigma1_there": float(ratio[parted[0]]) if len(parted) else None,
        "by_sigma_ratio": [{"sigma_over_sigma1": float(ratio[i]), "relative_error": float(relative[i])}
                           for i in range(0, len(exact), 32)],
    }


def trade_off(sample, surface, references, name, scratch):
    """Every (N, quantization, colour mode) of one sample; model files are
    written into `scratch` to measure their size on disk."""
    rows = []
    error = vtkbtf.vtkBTFModelError()
    dims = sample.GetDimensions()
    raw_bytes = dims[0] * dims[1] * dims[2] * 3 * 4
    spectra = {}
    for colour_key, colour in COLOUR_MODES:
        full, seconds, _ = factorize(sample, "Randomized", max(TERMS), colour)
        spectra[colour_key] = [numpy_support.vtk_to_numpy(full.GetSpectrum(c)).tolist()
                               for c in range(3)]
        for n in TERMS:
            model = evaluation.truncate(full, n)
            e = evaluation.residual(full, n)
            quantize = vtkbtf.vtkBTFQuantize()
            quantize.SetInputData(model)
            for quant_key, quant in QUANTIZATIONS:
                getattr(quantize, "SetQuantizationTo" + quant)()
                quantize.Update()
                stored = quantize.GetOutput()
                error.Compute(sample, stored, n)
                psnrs = {}
                for setting in evaluation.SETTINGS:
                    image, mask = evaluation.software_render(stored, surface, setting, n)
                    reference, reference_mask = references[setting[0]]
                    psnrs[setting[0]] = evaluation.psnr(reference, image, reference_mask)
                size = plots.storage_bytes(stored)
                writer = vtkbtf.vtkBTFModelWriter()
                writer.SetInputData(stored)
                writer.SetFileName(os.path.join(scratch, "model.exr"))
                writer.Write()
                file_bytes = writer.GetFileSize()
                rows.append({
                    "sample": name, "terms": n, "quantization": quant_key, "colour": colour_key,
                    "allocation": "uniform", "residual_e": e, "rmse": error.GetRMSE(), "relative_error": error.GetRelativeError(),
                    "psnr_db": psnrs, "model_bytes": size, "model_file_bytes": file_bytes,
                    "raw_bytes": raw_bytes, "compression_ratio": raw_bytes / size,
                    "file_compression_ratio": raw_bytes / file_bytes if file_bytes else None,
                    "factorization_seconds_at_40": seconds,
                })
            # Equal size, terms where the energy is: 3 N terms split among
            # the channels by their singular values (float32).
            counts = plots.allocate_terms(full, 3 * n)
            allocated = plots.keep_terms(full, counts)
            error.Compute(sample, allocated, max(counts))
            size = sum(counts) * (dims[0] * dims[1] + dims[2]) * 4
            rows.append({
                "sample": name, "terms": n, "quantization": "float32", "colour": colour_key,
                "allocation": "by_energy", "terms_per_channel": counts,
                "rmse": error.GetRMSE(), "relative_error": error.GetRelativeError(),
                "model_bytes": size, "raw_bytes": raw_bytes, "compression_ratio": raw_bytes / size,
            })
            last = rows[-4:-1]
            print(f"  {name} {colour_key:12s} N={n:2d}: e={e:.4g} " + "  ".join(
                f"{r['quantization']}: rmse {r['rmse']:.4g} psnr {min(r['psnr_db'].values()):.1f} "
                f"file {r['model_file_bytes'] / 1e6:.2f} MB" for r in last))
    return rows, spectra


def compare_scikit_learn_only(pattern, size, grid, rays, output):
    """compare_scikit_learn on one pattern's sample, against the residual of
    the Gram method (the optimum to double precision at N = 40)."""
    source = vtkbtf.vtkBTFHeightFieldSource()
    source.SetPatternByName(pattern)
    source.SetTextureSize(size, size)
    source.SetAngularResolution(grid, grid, grid, grid)
    source.SetRaysPerTexel(rays)
    source.Update()
    gram, _, _ = factorize(source.GetOutput(), "Gram", 40)
    result = compare_scikit_learn(source.GetOutput(), evaluation.residual(gram, 40))
    result.update({"sample": pattern, "texels": [size, size], "angular_grid": [grid] * 4,
                   "rays_per_texel": rays, "load_average": os.getloadavg()})
    with open(os.path.join(output, "scikit_learn.json"), "w") as stream:
        json.dump(result, stream, indent=2)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="build/benchmarks")
    parser.add_argument("--quick", action="store_true",
                        help="32x32 texels on a 4^4 grid instead of 128x128 on 8^4")
    parser.add_argument("--patterns", nargs="+", default=["hole", "tube", "bean", "weave"])
    parser.add_argument("--scikit-learn-only", action="store_true",
                        help="only the randomized SVD against scikit-learn on the first pattern "
                        "(the exact residual from the Gram method), into scikit_learn.json")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    size, grid, rays = (32, 4, 1) if args.quick else (128, 8, 4)
    if args.scikit_learn_only:
        compare_scikit_learn_only(args.patterns[0], size, grid, rays, args.output)
        return
    surface = evaluation.quadric_patch(tiling=2.0)
    report = {"benchmark": "factorization", "texels": [size, size], "angular_grid": [grid] * 4,
              "rays_per_texel": rays, "terms": list(TERMS), "settings": [s[0] for s in evaluation.SETTINGS],
              "methods": None, "trade_off": [], "spectra": {}}
    report["gram_precision_synthetic"] = gram_precision_synthetic()
    print("Gram against exact on a spectrum from 1 to 1e-12: singular values part (1e-3) at "
          f"sigma/sigma_1 = {report['gram_precision_synthetic']['sigma_over_sigma1_there']}")
    for index, pattern in enumerate(args.patterns):
        source = vtkbtf.vtkBTFHeightFieldSource()
        source.SetPatternByName(pattern)
        source.SetTextureSize(size, size)
        source.SetAngularResolution(grid, grid, grid, grid)
        source.SetRaysPerTexel(rays)
        start = time.perf_counter()
        source.Update()
        sample = source.GetOutput()
        print(f"{pattern}: generated in {time.perf_counter() - start:.1f} s")
        sample_bytes = sample.GetPointData().GetArray("BTF").GetNumberOfValues() * 4
        if index == 0:
            report["methods"], exact_spectrum = compare_methods(sample, sample_bytes)
            report["methods"]["sample"] = pattern
            report["methods"]["randomized_against_scikit_learn"] = compare_scikit_learn(
                sample, report["methods"]["exact"]["residual_e"]["value"])
            report["exact_spectrum"] = exact_spectrum[:256].tolist()
        references = {s[0]: evaluation.software_render(sample, surface, s) for s in evaluation.SETTINGS}
        with tempfile.TemporaryDirectory() as scratch:
            rows, spectra = trade_off(sample, surface, references, pattern, scratch)
        report["trade_off"].extend(rows)
        report["spectra"][pattern] = spectra
        del source, sample
    # Per channel against decorrelated at equal size (float32, 3 N terms in
    # all): which has the lower RMSE, with uniform and energy allocations.
    def rmse_of(sample, n, colour, allocation):
        return next(r["rmse"] for r in report["trade_off"] if r["sample"] == sample and
                    r["terms"] == n and r["colour"] == colour and r["allocation"] == allocation
                    and r["quantization"] == "float32")
    comparison = []
    for pattern in report["spectra"]:
        for n in TERMS:
            entry = {"sample": pattern, "terms_per_channel_average": n}
            for colour_key, _ in COLOUR_MODES:
                for allocation in ("uniform", "by_energy"):
                    entry[f"{colour_key}_{allocation}_rmse"] = rmse_of(pattern, n, colour_key, allocation)
            entry["best"] = min((k for k in entry if k.endswith("_rmse")), key=lambda k: entry[k])
            comparison.append(entry)
    wins = {}
    for entry in comparison:
        wins[entry["best"]] = wins.get(entry["best"], 0) + 1
    report["equal_size_colour_comparison"] = comparison
    report["equal_size_lowest_rmse_count"] = wins
    path = os.path.join(args.output, "factorization.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=1)
    plots.spectrum_plot(report, os.path.join(args.output, "factorization_spectrum.png"))
    plots.error_size_plot(report, os.path.join(args.output, "factorization_error_size.png"))
    print(f"equal size, lowest RMSE (float32, count over samples and N): {wins}")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

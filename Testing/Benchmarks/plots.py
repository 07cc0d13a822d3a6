"""Benchmark helpers (not installed): PNG plots with VTK's charts
(offscreen, in a window of evaluation.new_window) - the spectrum of the
samples (paper Fig. 8), error against model size, line charts - and the
term bookkeeping of the factorization benchmark (storage size, terms
allocated among the channels). The benchmark scripts beside this file
import it as `plots`."""

import math

from vtkmodules.util import numpy_support
from vtkmodules.vtkChartsCore import vtkAxis, vtkChart, vtkChartXY
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter
from vtkmodules.vtkViewsContext2D import vtkContextView
import vtkmodules.vtkRenderingContextOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from vtkbtf import evaluation

COLOURS = ((31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
           (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207),
           (0, 0, 0), (255, 187, 120))


def line_chart(series, path, title, x_title, y_title, log_x=False, log_y=False,
               size=(720, 480)):
    """series: list of (name, xs, ys). Writes a PNG."""
    view = vtkContextView()
    view.SetRenderWindow(evaluation.new_window())
    view.GetRenderWindow().SetSize(*size)
    view.GetRenderer().SetBackground(1.0, 1.0, 1.0)
    chart = vtkChartXY()
    view.GetScene().AddItem(chart)
    chart.SetTitle(title)
    chart.SetShowLegend(True)
    tables = []
    for index, (name, xs, ys) in enumerate(series):
        points = [(x, y) for x, y in zip(xs, ys)
                  if math.isfinite(x) and math.isfinite(y) and (not log_y or y > 0)
                  and (not log_x or x > 0)]
        if not points:
            continue
        table = vtkTable()
        for column in ("x", name):
            array = vtkFloatArray()
            array.SetName(column)
            table.AddColumn(array)
        table.SetNumberOfRows(len(points))
        for row, (x, y) in enumerate(points):
            table.SetValue(row, 0, x)
            table.SetValue(row, 1, y)
        plot = chart.AddPlot(vtkChart.LINE)
        plot.SetInputData(table, 0, 1)
        plot.SetColor(*COLOURS[index % len(COLOURS)], 255)
        plot.SetWidth(2.0)
        tables.append(table)
    bottom, left = chart.GetAxis(vtkAxis.BOTTOM), chart.GetAxis(vtkAxis.LEFT)
    bottom.SetTitle(x_title)
    left.SetTitle(y_title)
    bottom.SetLogScale(log_x)
    left.SetLogScale(log_y)
    view.GetRenderWindow().Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    view.GetRenderWindow().Finalize()


def spectrum_plot(report, path):
    """Normalized singular values of channel 0 (per-channel factorization)
    of each sample against their index, log scale, like the paper's Fig. 8."""
    series = []
    for sample, spectra in report["spectra"].items():
        sigma = spectra["per_channel"][0]
        series.append((sample, [i + 1 for i in range(len(sigma))],
                       [s / sigma[0] for s in sigma]))
    line_chart(series, path, "Power spectrum (red channel)", "term i", "lambda_i / lambda_1",
               log_y=True)


def error_size_plot(report, path):
    """RMSE against the model file's size on disk for each sample and
    quantization (per-channel colour)."""
    series = []
    for sample in report["spectra"]:
        for quantization in ("float32", "float16", "int8"):
            rows = [r for r in report["trade_off"] if r["sample"] == sample and
                    r["quantization"] == quantization and r["colour"] == "per_channel"
                    and r["allocation"] == "uniform"]
            series.append((f"{sample} {quantization}", [r["model_file_bytes"] for r in rows],
                           [r["rmse"] for r in rows]))
    line_chart(series, path, "Error against size", "model file bytes", "RMSE", log_x=True,
               log_y=True)


def storage_bytes(model):
    """Bytes of the model's values in its quantization: geometry maps and
    PAFs of every channel (scales and spectrum are negligible)."""
    per_value = {0: 4, 1: 2, 2: 1}[model.GetQuantization()]
    values = (model.GetWidth() * model.GetHeight() + model.GetNumberOfImages()) * \
        model.GetNumberOfTerms() * model.GetNumberOfChannels()
    return values * per_value


def allocate_terms(model, total):
    """Split `total` terms among the channels where the energy is: greedily
    take the largest remaining singular value of any channel."""
    spectra = [numpy_support.vtk_to_numpy(model.GetSpectrum(c)) for c in
               range(model.GetNumberOfChannels())]
    limit = model.GetNumberOfTerms()
    counts = [0] * len(spectra)
    for _ in range(total):
        candidates = [(spectra[c][counts[c]] if counts[c] < min(limit, len(spectra[c])) else -1.0, c)
                      for c in range(len(spectra))]
        value, best = max(candidates)
        if value < 0.0:
            break
        counts[best] += 1
    return counts


def keep_terms(model, counts):
    """A copy of `model` with max(counts) terms, channel c keeping its first
    counts[c] and zero after (the stored size is that of sum(counts) terms)."""
    out = evaluation.truncate(model, max(max(counts), 1))
    n = out.GetNumberOfTerms()
    for c, count in enumerate(counts):
        for array in (out.GetGeometryMaps(c), out.GetPAFs(c)):
            numpy_support.vtk_to_numpy(array).reshape(-1, n)[:, count:] = 0.0
    return out

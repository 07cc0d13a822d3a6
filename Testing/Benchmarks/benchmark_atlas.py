"""The atlas benchmark (issue 10, item 1): vtkBTFAtlas on three of
libcgal-demo's meshes of different genus (extracted from
/usr/share/doc/libcgal-dev/data.tar.gz into the output folder), bunny00.off
(75,408 triangles, genus 0), knot2.off (11,520, genus 1) and eight.off (634,
genus 2), against xatlas run in the same process on the same mesh.

For each mesh: chart count, utilization, Sander et al.'s L2 and Linf
stretch and time, with the default method (the better of LSCM and ARAP per
chart) and with each method alone (same run, same settings), so that the
gain of keeping the better one is measured. The genus is measured here from
the Euler characteristic (closed meshes).

xatlas (the `xatlas` Python package, when it imports: e.g. a virtual
environment with the system site packages and `pip install xatlas`; not
installed by setup) gets the mesh vtkBTFAtlas charts, vtkBTFCleanSurface's
output with its default settings as vtkBTFAtlas cleans its input, and the
nearest settings it has: padding = the gutter, bilinear on (padding counted
from the texels bilinear filtering reads, as the gutter is counted from the
texels a chart touches), its default charting (the chart count is not
forced). It runs twice: with resolution = the texture size and its texel
density estimated (its atlas grows past that size when the charts do not
fit, as xatlas is commonly used), then with a fixed atlas of exactly that
size at that density scaled so that the first run's atlas would fit (lowered
by 2 % until all charts fit in one atlas): the same texture as vtkBTFAtlas
fills, so this run is the one compared. Both sides are measured by the same
code (measure() below, the formulas of vtkBTFAtlas's field data, which it
reproduces on vtkBTFAtlas's output: the check is in the JSON) from each
atlas's triangles, texture coordinates in texels and chart per triangle; a
chart that xatlas mirrors is measured with its orientation reversed (a
mirror is no flip). Without xatlas, bunny00 is compared with xatlas's
figures measured outside the project (issue 10: 31.1 s, 190 charts, 63 %
utilization, L2 stretch 1.015, Linf 8.04), recorded as not measured here.
Goal (issue 10): at most xatlas's time, at least its utilization, at most
its L2 stretch. Wall-clock times suffer from other load on the machine (the
load average is recorded); the ratios are of the same run. Writes
atlas.json into the output folder.

    scripts/benchmark.sh atlas [--texture-size N] [--gutter G] [--meshes NAME...]
"""

import argparse
import json
import os
import tarfile
import time

import numpy as np
from vtkmodules.util import numpy_support

import vtkbtf
from vtkbtf import meshes

ARCHIVE = "/usr/share/doc/libcgal-dev/data.tar.gz"
MESHES = ["bunny00.off", "knot2.off", "eight.off"]
XATLAS_BUNNY = {"measured": False, "seconds": 31.1, "charts": 190, "utilization": 0.63,
                "stretch_l2": 1.015, "stretch_linf": 8.04,
                "note": "xatlas on bunny00.off, measured outside the project (issue 10); "
                "the xatlas package is not installed here"}
METHODS = {"best": vtkbtf.vtkBTFAtlas.BEST, "lscm": vtkbtf.vtkBTFAtlas.LSCM,
           "arap": vtkbtf.vtkBTFAtlas.ARAP}
COMPARED = ["seconds", "charts", "utilization", "texel_coverage", "stretch_l2", "stretch_linf"]


def field(surface, name):
    return float(numpy_support.vtk_to_numpy(surface.GetFieldData().GetArray(name))[0])


def points_and_triangles(surface):
    points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    triangles = numpy_support.vtk_to_numpy(surface.GetPolys().GetConnectivityArray())
    return points, triangles.reshape(-1, 3)


def genus(surface):
    _, triangles = points_and_triangles(surface)
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges, counts = np.unique(np.sort(edges, axis=1), axis=0, return_counts=True)
    used = len(np.unique(triangles))
    euler = used - len(edges) + len(triangles)
    return {"euler_characteristic": int(euler), "border_edges": int((counts == 1).sum()),
            "genus_if_closed_and_connected": (2 - euler) / 2}


def cross2(u, v):
    return u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]


def texel_coverage(uvs, width, height, chunk=1 << 22):
    """The texels of a width x height atlas whose centre lies in (or on the
    border of) at least one triangle; uvs: (F, 3, 2) corners in texels."""
    taken = np.zeros(width * height, dtype=bool)
    signed = cross2(uvs[:, 1] - uvs[:, 0], uvs[:, 2] - uvs[:, 0])
    uvs, sign = uvs[signed != 0], np.sign(signed[signed != 0])
    low = np.maximum(np.ceil(uvs.min(axis=1) - 0.5), 0).astype(np.int64)
    high = np.minimum(np.floor(uvs.max(axis=1) - 0.5), [width - 1, height - 1]).astype(np.int64)
    span = np.maximum(high - low + 1, 0)
    counts = span[:, 0] * span[:, 1]
    ends = np.cumsum(counts)
    first = 0
    while first < len(uvs):
        # Triangles whose candidate texels (their bounding boxes) fit in one chunk.
        last = max(first + 1, int(np.searchsorted(ends, ends[first] - counts[first] + chunk)))
        rows = np.repeat(np.arange(first, last), counts[first:last])
        k = np.arange(len(rows)) - np.repeat(ends[first:last] - counts[first:last] - (
            ends[first] - counts[first]), counts[first:last])
        x = low[rows, 0] + k % span[rows, 0]
        y = low[rows, 1] + k // span[rows, 0]
        centre = np.stack([x + 0.5, y + 0.5], axis=1)
        inside = np.ones(len(rows), dtype=bool)
        for a, b in ((0, 1), (1, 2), (2, 0)):
            edge = cross2(uvs[rows, b] - uvs[rows, a], centre - uvs[rows, a]) * sign[rows]
            inside &= edge >= 0
        taken[y[inside] * width + x[inside]] = True
        first = last
    return int(taken.sum())


def measure(corners, uvs, charts, width, height):
    """The figures of one atlas, the same code for vtkBTFAtlas and xatlas.
    corners: (F, 3, 3) the triangles' corners on the surface; uvs: (F, 3, 2)
    their texture coordinates in texels of a width x height texture;
    charts: (F,) the chart of each triangle. As vtkBTFAtlas's field data:
    utilization = the triangles' texture area over the texture's; Sander et
    al.'s stretch of each triangle (G >= g the singular values of the
    Jacobian of the map from texture to surface: L2 = sqrt((G^2 + g^2) / 2),
    Linf = G), L2 = sqrt(sum A L2^2 / sum A) weighted by the 3D area A, Linf
    the largest, both times sqrt(texture area / 3D area) (1 for an isometry
    up to a global scale); triangles of non-positive texture area (in their
    chart's orientation: a chart whose texture area is negative is mirrored)
    are counted as flipped and left out. Also the texel coverage (texels
    whose centre a triangle covers) over the texture's texels."""
    q1, q2, q3 = corners[:, 0], corners[:, 1], corners[:, 2]
    p1, p2, p3 = uvs[:, 0], uvs[:, 1], uvs[:, 2]
    signed = 0.5 * cross2(p2 - p1, p3 - p1)
    labels, chart = np.unique(charts, return_inverse=True)
    mirrored = np.bincount(chart, weights=signed) < 0
    a2 = np.where(mirrored[chart], -signed, signed)
    a3 = 0.5 * np.linalg.norm(np.cross(q2 - q1, q3 - q1), axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ss = (q1 * (p2[:, 1] - p3[:, 1])[:, None] + q2 * (p3[:, 1] - p1[:, 1])[:, None]
              + q3 * (p1[:, 1] - p2[:, 1])[:, None]) / (2 * signed)[:, None]
        st = (q1 * (p3[:, 0] - p2[:, 0])[:, None] + q2 * (p1[:, 0] - p3[:, 0])[:, None]
              + q3 * (p2[:, 0] - p1[:, 0])[:, None]) / (2 * signed)[:, None]
        a, b, c = (ss * ss).sum(1), (ss * st).sum(1), (st * st).sum(1)
        l2 = 0.5 * (a + c)
        linf = np.sqrt(0.5 * ((a + c) + np.sqrt((a - c) ** 2 + 4 * b * b)))
    ok = (a2 > 0) & np.isfinite(l2) & np.isfinite(linf)
    area3, area2 = a3[ok].sum(), a2[ok].sum()
    scale = np.sqrt(area2 / area3)
    texels = width * height
    return {"charts": len(labels), "mirrored_charts": int(mirrored.sum()),
            "utilization": float(area2 / texels),
            "texel_coverage": texel_coverage(uvs, width, height) / texels,
            "stretch_l2": float(np.sqrt((a3[ok] * l2[ok]).sum() / area3) * scale),
            "stretch_linf": float(linf[ok].max() * scale),
            "flipped_triangles": int((~ok).sum())}


def atlas(surface, method, size, gutter):
    algorithm = vtkbtf.vtkBTFAtlas()
    algorithm.SetInputData(surface)
    algorithm.SetMethod(method)
    algorithm.SetTextureSize(size)
    algorithm.SetGutter(gutter)
    wall = time.perf_counter()
    ok = algorithm.GetExecutive().Update()
    wall = time.perf_counter() - wall
    if not ok:
        raise RuntimeError("vtkBTFAtlas failed")
    out = algorithm.GetOutput()
    a = vtkbtf.vtkBTFAtlas
    points, triangles = points_and_triangles(out)
    uvs = numpy_support.vtk_to_numpy(out.GetPointData().GetArray(a.TCOORDS())) * size
    charts = numpy_support.vtk_to_numpy(out.GetCellData().GetArray(a.CHART_ID()))
    row = {"seconds": wall, **measure(points[triangles], uvs[triangles], charts, size, size),
           "lscm_charts": int(field(out, a.LSCM_CHARTS())),
           "arap_charts": int(field(out, a.ARAP_CHARTS())),
           "split_charts": int(field(out, a.SPLIT_CHARTS())),
           "texels_per_unit_length": field(out, a.TEXELS_PER_UNIT_LENGTH()),
           "output_points": out.GetNumberOfPoints(), "triangles": len(triangles)}
    # The filter's own figures (double texture coordinates; the ones measured
    # above read its float TCoords): measure() must give them.
    own = {"filter_seconds": field(out, a.SECONDS()), "charts": field(out, a.CHARTS()),
           "utilization": field(out, a.UTILIZATION()), "stretch_l2": field(out, a.STRETCH_L2()),
           "stretch_linf": field(out, a.STRETCH_LINF()),
           "flipped_triangles": field(out, a.FLIPPED_TRIANGLES())}
    row["field_data"] = own
    row["measure_check_max_relative_difference"] = max(
        abs(row[k] - own[k]) / max(abs(own[k]), 1e-300)
        for k in ("charts", "utilization", "stretch_l2", "stretch_linf"))
    row["measure_check_flipped_equal"] = row["flipped_triangles"] == own["flipped_triangles"]
    return row


def cleaned(surface):
    """What vtkBTFAtlas charts: its input through vtkBTFCleanSurface with the
    default settings, as the filter cleans it."""
    cleaner = vtkbtf.vtkBTFCleanSurface()
    cleaner.SetInputData(surface)
    if not cleaner.GetExecutive().Update():
        raise RuntimeError("vtkBTFCleanSurface failed")
    return points_and_triangles(cleaner.GetOutput())


def run_xatlas(xatlas, points, triangles, size, gutter, texels_per_unit):
    """One xatlas run (mesh added and atlas generated inside the clock) and
    its atlas measured by measure(): each atlas of several side by side."""
    chart_options = xatlas.ChartOptions()
    pack_options = xatlas.PackOptions()
    pack_options.resolution = size
    pack_options.padding = gutter
    pack_options.bilinear = True
    pack_options.texels_per_unit = texels_per_unit
    wall = time.perf_counter()
    result = xatlas.Atlas()
    result.add_mesh(points.astype(np.float32), triangles.astype(np.uint32))
    result.generate(chart_options, pack_options)
    wall = time.perf_counter() - wall
    mapping, faces, uvs = result[0]
    width, height, count = result.width, result.height, result.atlas_count
    chart_of = np.full(len(faces), -1, dtype=np.int64)
    atlas_of = np.zeros(len(faces), dtype=np.int64)
    for c in range(result.get_mesh_chart_count(0)):
        chart = result.get_mesh_chart(0, c)
        chart_of[np.asarray(chart.faces, dtype=np.int64)] = c
        atlas_of[np.asarray(chart.faces, dtype=np.int64)] = chart.atlas_index
    corners = uvs.astype(np.float64)[faces] * [width, height]
    corners[:, :, 0] += (atlas_of * width)[:, None]
    charted = chart_of >= 0
    row = {"seconds": wall,
           **measure(points[mapping][faces][charted], corners[charted], chart_of[charted],
                     width * count, height),
           "faces_without_chart": int((~charted).sum()), "atlas_count": count,
           "atlas_width": width, "atlas_height": height,
           "texels_per_unit_length": float(result.texels_per_unit),
           "xatlas_utilization": float(result.utilization),
           "output_points": len(mapping), "triangles": len(faces)}
    return row


def compare_xatlas(points, triangles, size, gutter):
    """xatlas at its estimated density, then in a size x size atlas (see the
    module's description). None when the package does not import."""
    try:
        import xatlas
    except ImportError:
        return None
    grown = run_xatlas(xatlas, points, triangles, size, gutter, 0.0)
    density = grown["texels_per_unit_length"] * size / max(grown["atlas_width"],
                                                           grown["atlas_height"])
    tries = []
    while True:
        fixed = run_xatlas(xatlas, points, triangles, size, gutter, density)
        tries.append({"texels_per_unit_length": density, "atlas_count": fixed["atlas_count"],
                      "seconds": fixed["seconds"]})
        if fixed["atlas_count"] == 1:
            break
        if len(tries) == 10:
            raise RuntimeError(f"xatlas needs {fixed['atlas_count']} atlases of {size}^2 even at "
                               f"{density:.4g} texels per unit length (10 tries): no fixed-size "
                               "baseline to compare")
        density *= 0.98
    fixed["density_tries"] = tries
    return {"measured": True, "version": getattr(xatlas, "__version__", "unknown"),
            "settings": {"resolution": size, "padding": gutter, "bilinear": True,
                         "chart_options": "defaults"},
            "estimated_density": grown, "fixed_size": fixed}


def against(best, baseline):
    """The best method against xatlas: ratios (ours over xatlas) and the
    goals of issue 10."""
    return {"baseline": "xatlas " + ("in this run, fixed-size atlas" if baseline.get(
                "measured", True) else "figures measured outside the project"),
            "ratios_ours_over_xatlas": {k: best[k] / baseline[k] for k in COMPARED
                                        if baseline.get(k)},
            "goal_met": {"time": best["seconds"] <= baseline["seconds"],
                         "utilization": best["utilization"] >= baseline["utilization"],
                         "stretch_l2": best["stretch_l2"] <= baseline["stretch_l2"]}}


def print_row(name, label, row):
    coverage = f", coverage {100 * row['texel_coverage']:.1f} %" if "texel_coverage" in row else ""
    print(f"{name} ({label}): {row['charts']} charts, utilization "
          f"{100 * row['utilization']:.1f} %{coverage}, L2 {row['stretch_l2']:.4f}, Linf "
          f"{row['stretch_linf']:.3f}, {row['seconds']:.1f} s", flush=True)


def xatlas_side(name, surface, size, gutter):
    """xatlas's entry for one mesh and the figures the best method is
    compared with (None: no xatlas figures for this mesh)."""
    points, triangles = cleaned(surface)
    xatlas = compare_xatlas(points, triangles, size, gutter)
    if xatlas is None and name == "bunny00.off":
        print_row(name, "xatlas, measured outside the project", XATLAS_BUNNY)
        return XATLAS_BUNNY, XATLAS_BUNNY
    if xatlas is None:
        return {"measured": False, "note": "the xatlas package is not installed"}, None
    grown = xatlas["estimated_density"]
    print_row(name, f"xatlas, estimated density, {grown['atlas_width']} x "
              f"{grown['atlas_height']}", grown)
    fixed = xatlas["fixed_size"]
    print_row(name, f"xatlas, {size} x {size}, {fixed['atlas_count']} atlas(es)", fixed)
    return xatlas, fixed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", required=True)
    parser.add_argument("--texture-size", type=int, default=1024)
    parser.add_argument("--gutter", type=int, default=2)
    parser.add_argument("--meshes", nargs="+", default=MESHES, choices=MESHES)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    with tarfile.open(ARCHIVE) as archive:
        for name in args.meshes:
            archive.extract(f"data/meshes/{name}", args.output)
    report = {"texture_size": args.texture_size, "gutter": args.gutter,
              "load_average_before": os.getloadavg(), "meshes": []}
    for name in args.meshes:
        surface = meshes.read_off(os.path.join(args.output, "data", "meshes", name))
        entry = {"mesh": name, "triangles": surface.GetNumberOfCells(), **genus(surface),
                 "methods": {}}
        for label, method in METHODS.items():
            row = atlas(surface, method, args.texture_size, args.gutter)
            entry["methods"][label] = row
            print_row(name, label, row)
            print(f"  (LSCM {row['lscm_charts']}, ARAP {row['arap_charts']} charts; measure() "
                  "against the filter's field data: "
                  f"{row['measure_check_max_relative_difference']:.1e})", flush=True)
        entry["xatlas"], baseline = xatlas_side(name, surface, args.texture_size, args.gutter)
        if baseline is not None:
            entry["against_xatlas"] = against(entry["methods"]["best"], baseline)
            print(f"  best / xatlas: {entry['against_xatlas']['ratios_ours_over_xatlas']}; goals "
                  f"met: {entry['against_xatlas']['goal_met']}", flush=True)
        report["meshes"].append(entry)
    report["load_average_after"] = os.getloadavg()
    path = os.path.join(args.output, "atlas.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

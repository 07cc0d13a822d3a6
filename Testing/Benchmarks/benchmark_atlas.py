"""The atlas benchmark (issue 10, item 1): vtkBTFAtlas on three of
libcgal-demo's meshes of different genus (extracted from
/usr/share/doc/libcgal-dev/data.tar.gz into the output folder):

- bunny00.off (75,408 triangles, genus 0), against xatlas's figures on the
  same mesh, measured outside the project on this kind of machine (issue 10:
  31.1 s, 190 charts, 63 % utilization, L2 stretch 1.015, Linf 8.04), with
  the goal (at most that time, at least that utilization, at most that L2);
- knot2.off (11,520 triangles, genus 1) and eight.off (634 triangles,
  genus 2), which have no xatlas figures.

For each mesh: chart count, utilization, Sander et al.'s L2 and Linf
stretch and time, with the default method (the better of LSCM and ARAP per
chart) and with each method alone (same run, same settings), so that the
gain of keeping the better one is measured. The genus is measured here from
the Euler characteristic (closed meshes). Wall-clock times suffer from other
load on the machine (the load average is recorded). Writes atlas.json into
the output folder.

    scripts/benchmark.sh atlas [--texture-size N] [--gutter G]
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
XATLAS_BUNNY = {"seconds": 31.1, "charts": 190, "utilization": 0.63, "stretch_l2": 1.015,
                "stretch_linf": 8.04,
                "note": "xatlas on bunny00.off, measured outside the project (issue 10)"}
METHODS = {"best": vtkbtf.vtkBTFAtlas.BEST, "lscm": vtkbtf.vtkBTFAtlas.LSCM,
           "arap": vtkbtf.vtkBTFAtlas.ARAP}


def field(surface, name):
    return float(numpy_support.vtk_to_numpy(surface.GetFieldData().GetArray(name))[0])


def genus(surface):
    triangles = numpy_support.vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges, counts = np.unique(np.sort(edges, axis=1), axis=0, return_counts=True)
    used = len(np.unique(triangles))
    euler = used - len(edges) + len(triangles)
    return {"euler_characteristic": int(euler), "border_edges": int((counts == 1).sum()),
            "genus_if_closed_and_connected": (2 - euler) / 2}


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
    return {"seconds": wall, "filter_seconds": field(out, a.SECONDS()),
            "charts": int(field(out, a.CHARTS())), "utilization": field(out, a.UTILIZATION()),
            "stretch_l2": field(out, a.STRETCH_L2()), "stretch_linf": field(out, a.STRETCH_LINF()),
            "lscm_charts": int(field(out, a.LSCM_CHARTS())),
            "arap_charts": int(field(out, a.ARAP_CHARTS())),
            "split_charts": int(field(out, a.SPLIT_CHARTS())),
            "flipped_triangles": int(field(out, a.FLIPPED_TRIANGLES())),
            "texels_per_unit_length": field(out, a.TEXELS_PER_UNIT_LENGTH()),
            "output_points": out.GetNumberOfPoints()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", required=True)
    parser.add_argument("--texture-size", type=int, default=1024)
    parser.add_argument("--gutter", type=int, default=2)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    with tarfile.open(ARCHIVE) as archive:
        for name in MESHES:
            archive.extract(f"data/meshes/{name}", args.output)
    report = {"texture_size": args.texture_size, "gutter": args.gutter,
              "load_average_before": os.getloadavg(), "meshes": []}
    for name in MESHES:
        surface = meshes.read_off(os.path.join(args.output, "data", "meshes", name))
        entry = {"mesh": name, "triangles": surface.GetNumberOfCells(), **genus(surface),
                 "methods": {}}
        for label, method in METHODS.items():
            row = atlas(surface, method, args.texture_size, args.gutter)
            entry["methods"][label] = row
            print(f"{name} ({label}): {row['charts']} charts, utilization "
                  f"{100 * row['utilization']:.1f} %, L2 {row['stretch_l2']:.4f}, Linf "
                  f"{row['stretch_linf']:.3f}, {row['seconds']:.1f} s "
                  f"(LSCM {row['lscm_charts']}, ARAP {row['arap_charts']} charts)", flush=True)
        if name == "bunny00.off":
            best = entry["methods"]["best"]
            entry["xatlas"] = XATLAS_BUNNY
            entry["goal_met"] = {
                "time": best["seconds"] <= XATLAS_BUNNY["seconds"],
                "utilization": best["utilization"] >= XATLAS_BUNNY["utilization"],
                "stretch_l2": best["stretch_l2"] <= XATLAS_BUNNY["stretch_l2"]}
            print(f"xatlas on {name}: {XATLAS_BUNNY['charts']} charts, utilization 63 %, "
                  f"L2 1.015, Linf 8.04, 31.1 s; goals met: {entry['goal_met']}", flush=True)
        report["meshes"].append(entry)
    report["load_average_after"] = os.getloadavg()
    path = os.path.join(args.output, "atlas.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

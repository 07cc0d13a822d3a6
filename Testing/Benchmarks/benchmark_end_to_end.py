"""The end-to-end benchmark (issue 10, item 4 and its accuracy check): a
pattern synthesized on libcgal-demo's bunny00.off (extracted from
/usr/share/doc/libcgal-dev/data.tar.gz into the output folder) and taken
to the GPU mapper through an atlas, as `vtkbtf synthesize` does
(vtkbtf.synthesis), all in the same run:

- the bunny retiled to --vertices (default 30,000; the main job's 250,000
  take about 20 minutes of synthesis on two cores; the Hausdorff bound
  --hausdorff, default 1 % of the diagonal) and oriented, once;
- the --pattern sample (64^2 texels, 8^4 directions, 1 ray per texel)
  factorized to 12 terms, its 32 textons and the surface synthesis at one
  texel per edge, once; the per-vertex shading (vtkBTFVertexShading drawn
  by an ordinary vtkPolyDataMapper with point colours) under the three
  lights of the pictures (400 x 400): the reference;
- for each atlas size of --sizes (default 512, 1024, 2048 texels, gutter
  synthesis.ATLAS_GUTTER): the atlas (vtkBTFAtlas) with the field carried
  to it (vtkBTFTransferOrientation), the splat (vtkBTFSplatGeometryMaps)
  and the mapper's pictures under the same camera and lights: their PSNR
  against the per-vertex pictures over the pixels both cover
  (synthesis.covered_psnr), with each stage's time; at the first size of
  1024 or above, the same with the atlas's tangents turned by 90 degrees
  about the normal (a broken frame) and with the pattern's own geometry
  maps at the atlas's coordinates (G' not splatted), for scale;
- the mapper's frame time on the bunny at N = 12, three lights, 800 x 600
  (the median of --frames frames after two warm-up frames, the camera
  orbiting a degree per frame) against a plain textured vtkPolyDataMapper
  (the same atlas mesh, lights and window size, an RGB texture of the
  atlas's size) in the same run, as a ratio.

Writes end_to_end.json and end_to_end.png (rows: the per-vertex pictures,
then the mapper's at each atlas size; columns: the lights) into the output
folder. Wall-clock times suffer from other load on the machine (the load
average is recorded); frame times on a software OpenGL are the CPU's.

    scripts/benchmark.sh end-to-end [--vertices N] [--sizes S ...] [--quick]

--quick: 10,000 vertices, atlas sizes 256 and 1024, 5 frames.
"""

import argparse
import json
import os
import time

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer, vtkTexture

from vtkbtf import evaluation, progress, rendering, sheets, synthesis

from benchmark_synthesis_common import BUNNY, extract_bunny, figure

TERMS = 12
PICTURE = (400, 400)
FRAME = (800, 600)


def texture_image(maps):
    """An RGB uint8 image of the model's size: each channel's first term
    scaled to [0, 255] (the plain mapper's texture)."""
    width, height = maps.GetWidth(), maps.GetHeight()
    channels = []
    for c in range(maps.GetNumberOfChannels()):
        g = numpy_support.vtk_to_numpy(maps.GetGeometryMaps(c)).reshape(-1, maps.GetNumberOfTerms())[:, 0]
        span = float(g.max() - g.min()) or 1.0
        channels.append(np.round(255.0 * (g - g.min()) / span).astype(np.uint8))
    rgb = np.stack((channels * 3)[:3], axis=1)
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(rgb), deep=True)
    scalars.SetName("Colours")
    image.GetPointData().SetScalars(scalars)
    return image


def plain_frame_times(atlas, maps, camera, lights, frames):
    """Frame times of the atlas mesh with an ordinary texture through a
    plain vtkPolyDataMapper (VTK's lighting, the same lights)."""
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(atlas)
    mapper.ScalarVisibilityOff()
    texture = vtkTexture()
    texture.SetInputData(texture_image(maps))
    texture.InterpolateOn()
    texture.MipmapOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.SetTexture(texture)
    renderer = vtkRenderer()
    renderer.AutomaticLightCreationOff()
    for direction in lights:
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPosition(*direction)
        light.SetFocalPoint(0.0, 0.0, 0.0)
        renderer.AddLight(light)
    renderer.AddActor(actor)
    renderer.SetBackground(*synthesis.BACKGROUND)
    view = renderer.GetActiveCamera()
    view.DeepCopy(camera)
    renderer.ResetCameraClippingRange()
    window = evaluation.new_window()
    window.SetSize(*FRAME)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    try:
        return rendering.frame_times(window, view, frames)
    finally:
        window.Finalize()


def btf_frame_times(atlas, maps, camera, lights, frames):
    scene = rendering.MapperScene(maps, atlas, camera.GetPosition(), camera.GetFocalPoint(),
                                  lights, FRAME, 3.0, view_up=camera.GetViewUp(),
                                  view_angle=camera.GetViewAngle(),
                                  background=synthesis.BACKGROUND)
    try:
        times = scene.frame_times(TERMS, frames)
        capabilities = [line.strip() for line in scene.window.ReportCapabilities().splitlines()
                        if "renderer string" in line or "vendor string" in line]
        return times, capabilities
    finally:
        scene.close()


def turned(atlas):
    """The atlas mesh with its tangents turned by 90 degrees about the
    normal (T -> B, B -> -T)."""
    mesh = vtkPolyData()
    mesh.DeepCopy(atlas)
    t = numpy_support.vtk_to_numpy(mesh.GetPointData().GetArray("Tangents"))
    b = numpy_support.vtk_to_numpy(mesh.GetPointData().GetArray("Bitangents"))
    t[:], b[:] = b.copy(), -t
    return mesh


def psnr_of(maps, atlas, camera, lights, reference):
    pictures, _, _, _ = synthesis.mapper_figures(maps, atlas, camera, lights, TERMS, PICTURE, 3.0, 1)
    values = [synthesis.covered_psnr(r, p, synthesis.BACKGROUND) for r, p in zip(reference, pictures)]
    return pictures, [round(v[0], 2) for v in values], [v[1] for v in values]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", required=True)
    parser.add_argument("--vertices", type=int, default=30000)
    parser.add_argument("--sizes", type=int, nargs="+", default=[512, 1024, 2048])
    parser.add_argument("--pattern", default="hole")
    parser.add_argument("--hausdorff", type=float, default=0.01,
                        help="the retiling's bound, a fraction of the diagonal (the splatting's "
                        "and the orientation transfer's: twice that)")
    parser.add_argument("--frames", type=int, default=15)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    if args.quick:
        args.vertices, args.sizes, args.frames = 10000, [256, 1024], 5
    os.makedirs(args.output, exist_ok=True)
    monitor, timer = progress.Monitor("lines"), synthesis.Timer()
    bunny = synthesis.read_surface(extract_bunny(args.output), monitor)
    mesh, mesh_report = synthesis.prepare_mesh(bunny, "bunny00", args.vertices, None, args.hausdorff,
                                               synthesis.VIEW_UP, monitor, timer)
    _, model = synthesis.pattern_model(args.pattern, 64, 8, 1, 1, TERMS, monitor, timer)
    textons = synthesis.texton_analysis(model, TERMS, 32, 1, monitor, timer, args.pattern)
    surface = synthesis.surface_synthesis(
        mesh, textons, model, TERMS, 1.0 / mesh_report["mean_edge_length"],
        0, 1, monitor, timer, args.pattern)
    result = vtkPolyData()
    result.ShallowCopy(surface)
    camera = synthesis.camera_for(result)
    lights, reference = [], []
    start = time.perf_counter()
    for number, direction in enumerate(synthesis.CAMERA_LIGHTS, 1):
        light, world = synthesis.camera_light(camera, direction)
        shaded = synthesis.shade(result, model, camera, light, TERMS, 3.0, monitor,
                                 f"vertex shading, light {number}")
        reference.append(synthesis.draw(shaded, camera, PICTURE))
        lights.append(world)
    timer.add("vertex_shading", time.perf_counter() - start)

    rows, sizes = [sheets.strip(reference)], []
    broken_done = False
    frame = None
    for size in args.sizes:
        size_timer = synthesis.Timer()
        atlas = synthesis.atlas_of(bunny, "bunny00", size, synthesis.ATLAS_GUTTER, monitor,
                                   size_timer)
        atlas_mesh, atlas_report = synthesis.carry_orientation(atlas, mesh, "bunny00", args.hausdorff,
                                                               monitor, size_timer)
        maps = synthesis.splat(result, atlas_mesh, model, size, args.hausdorff, monitor, size_timer,
                               args.pattern)
        start = time.perf_counter()
        pictures, psnr, covered = psnr_of(maps, atlas_mesh, camera, lights, reference)
        size_timer.add("mapper_pictures", time.perf_counter() - start)
        rows.append(sheets.strip(pictures))
        entry = {"texture_size": size, "atlas": atlas_report,
                 "splat_readback_error": synthesis.field_value(maps, "SplatReadbackError"),
                 "psnr_db": psnr, "covered_pixels": covered, "seconds": size_timer.seconds}
        print(f"atlas {size}: PSNR against the per-vertex shading {psnr} dB; "
              f"seconds {size_timer.seconds}", flush=True)
        if size >= 1024 and not broken_done:
            broken_done = True
            entry["psnr_db_tangents_turned_90"] = psnr_of(maps, turned(atlas_mesh), camera,
                                                          lights, reference)[1]
            entry["psnr_db_not_splatted"] = psnr_of(model, atlas_mesh, camera, lights,
                                                    reference)[1]
            print(f"atlas {size}: tangents turned {entry['psnr_db_tangents_turned_90']} dB, "
                  f"G' not splatted {entry['psnr_db_not_splatted']} dB", flush=True)
            btf, device = btf_frame_times(atlas_mesh, maps, camera, lights, args.frames)
            plain = plain_frame_times(atlas_mesh, maps, camera, lights, args.frames)
            frame = figure(f"vtkBTFPolyDataMapper frame time, bunny00 atlas {size}, N = {TERMS}, "
                           f"3 lights, {FRAME[0]} x {FRAME[1]} (median)",
                           float(np.median(btf)), "ms",
                           "plain textured vtkPolyDataMapper, same mesh, lights and window",
                           float(np.median(plain)),
                           note=f"{args.frames} frames each after 2 warm-up frames")
            frame["milliseconds"] = [round(t, 3) for t in btf]
            frame["device"] = device
            frame["baseline"]["milliseconds"] = [round(t, 3) for t in plain]
            print(f"frame time: BTF {frame['value']:.2f} ms, plain {frame['baseline']['value']:.2f} "
                  f"ms, ratio {frame['ratio']:.2f}", flush=True)
        sizes.append(entry)
        del maps

    report = {
        "benchmark": "end_to_end",
        "mesh": {"file": BUNNY, **mesh_report},
        "pattern": args.pattern, "terms": TERMS, "picture_size": list(PICTURE),
        "seconds": timer.seconds,
        "atlas_sizes": sizes,
        "frame_time": frame,
        "load_average": list(os.getloadavg()),
    }
    path = os.path.join(args.output, "end_to_end.json")
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)
    picture = os.path.join(args.output, "end_to_end.png")
    sheets.write_png(sheets.stack(rows), picture)
    print(path)
    print(picture)


if __name__ == "__main__":
    main()

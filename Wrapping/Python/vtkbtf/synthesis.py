"""BTF synthesis on a mesh (paper section 3.3) for `vtkbtf synthesize` and
the main job: the mesh cleaned (vtkBTFCleanSurface), retiled
(vtkBTFRetile) and given an orientation field (vtkBTFOrientationField); a
built-in pattern's sample ray traced and factorized once (vtkBTFFactorize);
its 3D textons on the geometry maps (vtkBTFTextonAnalysis); the surface
texton map and the per-vertex geometry maps G' (vtkBTFSurfaceSynthesis);
and the result shaded at its vertices under three lights
(vtkBTFVertexShading) into pictures. Then the paper's section 4.4: an atlas
of the original mesh (vtkBTFAtlas) with the orientation field carried to it
as its Tangents (vtkBTFTransferOrientation), G' splatted into 2D geometry
maps over the atlas (vtkBTFSplatGeometryMaps, a model that shares the
pattern's PAFs), and the atlas mesh rendered by the GPU mapper
(vtkBTFPolyDataMapper, rendering.MapperScene) under the same camera and
lights: pictures, a progressive strip, the frame rate, and the PSNR of the
mapper's pictures against the per-vertex ones.

Every stage goes through a progress.Monitor (progress, errors as
StageError) and its wall time is recorded in a `Timer`."""

import colorsys
import math
import os
import time

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor, vtkCamera, vtkLight, vtkLightCollection, vtkPolyDataMapper, vtkRenderer)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factories)

import vtkbtf
from vtkbtf import commands, evaluation, meshes, rendering, sheets
from vtkbtf.progress import StageError

# Light directions of the pictures in the camera's frame (right, up, toward
# the camera): from the upper left, from the lower right, and low from the
# right side (grazing the surfaces that face the camera).
CAMERA_LIGHTS = ((-0.6, 0.5, 1.0), (0.7, -0.6, 0.8), (1.0, 0.15, 0.3))

# The camera of the pictures: looking along -z (camera frame) with this view
# up, from this direction (toward the camera) in the mesh's frame.
VIEW_FROM = (0.0, 0.0, 1.0)
VIEW_UP = (0.0, 1.0, 0.0)

# The atlas's texture size and gutter (texels): the gutter leaves each chart
# two texels of its own values around it after the splatting's hole filling
# (vtkBTFSplatGeometryMaps fills a gutter up to its middle), so that the
# mapper's first two mipmap levels never mix charts.
ATLAS_SIZE = 1024
ATLAS_GUTTER = 4

# The pictures' background (the GPU mapper's pictures have the same).
BACKGROUND = (0.12, 0.12, 0.15)

# Frames timed for the mapper's frame rate (after two warm-up frames).
FRAMES = 15


class Timer:
    """Wall seconds per named stage, in the order the stages ran."""

    def __init__(self):
        self.seconds = {}

    def update(self, monitor, algorithm, name, what, label=None):
        """monitor.update(algorithm) timed as stage `name`."""
        start = time.perf_counter()
        output = monitor.update(algorithm, what, label)
        self.add(name, time.perf_counter() - start)
        return output

    def add(self, name, seconds):
        self.seconds[name] = round(self.seconds.get(name, 0.0) + seconds, 3)


def field_value(data, name):
    """A field data array as a Python number (one value) or list, in its
    own type (int or float); None when the array is missing."""
    array = data.GetFieldData().GetArray(name)
    if array is None:
        return None
    values = numpy_support.vtk_to_numpy(array).ravel().tolist()
    return values[0] if len(values) == 1 else values


def fields(data, names):
    """{name: field_value} of the named field data arrays."""
    return {name: field_value(data, name) for name in names}


def prepare_mesh(mesh, name, vertices, edge_length, max_hausdorff, direction, monitor, timer):
    """Clean, retile and orient a surface: the oriented retiled mesh (with
    Normals, Tangents, Bitangents) and a report of the three stages.
    vertices and edge_length: the retiling target (edge_length, when not
    None, wins); vertices 0 keeps the cleaned mesh's own vertices."""
    clean = vtkbtf.vtkBTFCleanSurface()
    clean.SetInputData(mesh)
    cleaned = timer.update(monitor, clean, "clean", f"cleaning {name}", f"{name}: cleaning")
    report = {"input_vertices": mesh.GetNumberOfPoints(),
              "input_cells": mesh.GetNumberOfCells(),
              "clean": {"vertices": cleaned.GetNumberOfPoints(),
                        "triangles": cleaned.GetNumberOfPolys(),
                        **fields(cleaned, [
                            clean.DROPPED_CELLS(), clean.MERGED_POINTS(), clean.COLLAPSED_TRIANGLES(),
                            clean.DUPLICATE_TRIANGLES(), clean.UNREFERENCED_POINTS(),
                            clean.FLIPPED_TRIANGLES(), clean.SPLIT_VERTICES(),
                            clean.DEGENERATE_TRIANGLES(), clean.COMPONENTS(), clean.BORDER_EDGES()])}}
    surface = cleaned
    if edge_length is not None or vertices:
        retile = vtkbtf.vtkBTFRetile()
        retile.SetInputData(cleaned)
        if edge_length is not None:
            retile.SetTargetEdgeLength(edge_length)
        else:
            retile.SetTargetNumberOfVertices(vertices)
        retile.SetMaximumHausdorffDistance(max_hausdorff)
        target = f"edge length {edge_length:g}" if edge_length is not None else f"{vertices} vertices"
        surface = timer.update(monitor, retile, "retile", f"retiling {name} to {target}",
                               f"{name}: retiling to {target}")
        report["retile"] = {"requested_vertices": None if edge_length is not None else vertices,
                            "requested_edge_length": edge_length,
                            **fields(surface, [
                                retile.VERTEX_COUNT(), retile.PASSES(), retile.TARGET_EDGE_LENGTH(),
                                retile.MEAN_EDGE_LENGTH(), retile.MINIMUM_ANGLE(),
                                retile.EDGE_LENGTH_SPREAD(), retile.HAUSDORFF_DISTANCE()])}
    orient = vtkbtf.vtkBTFOrientationField()
    orient.SetInputData(surface)
    orient.SetDirection(*direction)
    oriented = timer.update(monitor, orient, "orientation_field", f"orientation field of {name}",
                            f"{name}: orientation field")
    report["orientation_field"] = {"direction": list(direction), **fields(oriented, [
        orient.SMOOTHNESS(), orient.DEVIATION(), orient.SINGULARITIES(), orient.INDEX_SUM()])}
    report["vertices"] = oriented.GetNumberOfPoints()
    report["triangles"] = oriented.GetNumberOfPolys()
    report["mean_edge_length"] = mean_edge_length(oriented)
    return oriented, report


def mean_edge_length(surface):
    """The mean length of the triangles' edges (each shared edge counted
    twice, as the triangles see it)."""
    points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    triangles = numpy_support.vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    corners = points[triangles]
    lengths = np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2)
    return float(lengths.mean())


def atlas_of(mesh, name, texture_size, gutter, monitor, timer):
    """The atlas of the original mesh (vtkBTFAtlas, which cleans it as
    vtkBTFCleanSurface does): (the atlas mesh, its report). Made before the
    retiling, so that a texture size too small for the charts is refused
    (with the smallest that works) before the long stages."""
    atlas = vtkbtf.vtkBTFAtlas()
    atlas.SetInputData(mesh)
    atlas.SetTextureSize(texture_size)
    atlas.SetGutter(gutter)
    charted = vtkPolyData()
    charted.ShallowCopy(timer.update(monitor, atlas, "atlas", f"atlas of {name}",
                                     f"{name}: atlas ({texture_size} texels)"))
    return charted, {"texture_size": texture_size, "gutter": gutter, **fields(charted, [
        atlas.CHARTS(), atlas.UTILIZATION(), atlas.STRETCH_L2(), atlas.STRETCH_LINF(),
        atlas.TEXELS_PER_UNIT_LENGTH(), atlas.LSCM_CHARTS(), atlas.ARAP_CHARTS(),
        atlas.SPLIT_CHARTS(), atlas.FLIPPED_TRIANGLES()])}


def carry_orientation(atlas, oriented, name, max_hausdorff, monitor, timer, path=None):
    """atlas_of's (atlas mesh, report) with the oriented retiled mesh's field
    carried to its points as Tangents (vtkBTFTransferOrientation, with its
    Normals and Bitangents): (the atlas mesh, the report with the
    transfer's). The original points stand off the retiled surface by up to
    the retiling's Hausdorff distance: the transfer's bound is the larger of
    its default (1 % of the diagonal) and twice max_hausdorff. path: where
    to write the atlas mesh (.vtp), when given."""
    charted, report = atlas
    transfer = vtkbtf.vtkBTFTransferOrientation()
    transfer.SetInputData(charted)
    transfer.SetSourceData(oriented)
    transfer.SetMaximumDistance(max(transfer.GetMaximumDistance(), 2.0 * max_hausdorff))
    framed = vtkPolyData()
    framed.ShallowCopy(timer.update(monitor, transfer, "orientation_transfer",
                                    f"{name}: carrying the orientation field to the atlas",
                                    f"{name}: orientation transfer"))
    report = {**report, "vertices": framed.GetNumberOfPoints(),
              "triangles": framed.GetNumberOfPolys(),
              **fields(framed, [transfer.MAXIMUM_DISTANCE(), transfer.DEGENERATE()])}
    if path is not None:
        start = time.perf_counter()
        write_vtp(framed, path, monitor)
        timer.add("write_atlas", time.perf_counter() - start)
        report["file"] = os.path.basename(path)
    return framed, report


def splat(surface, atlas, model, size, max_hausdorff, monitor, timer, name):
    """G' of the synthesized surface splatted into 2D geometry maps of size x
    size texels (the atlas's) over the atlas (vtkBTFSplatGeometryMaps): a model
    that shares `model`'s PAFs. The retiled vertices lie within the
    retiling's Hausdorff distance of the original surface: the bound is
    twice max_hausdorff (both are fractions of the diagonal)."""
    splatting = vtkbtf.vtkBTFSplatGeometryMaps()
    splatting.SetInputData(surface)
    splatting.SetAtlasData(atlas)
    splatting.SetModelData(model)
    splatting.SetTextureSize(size, size)
    splatting.SetMaximumDistance(2.0 * max_hausdorff)
    maps = vtkbtf.vtkBTFModel()
    maps.ShallowCopy(timer.update(monitor, splatting, "splat", f"{name}: splatting G' into the atlas",
                                  f"{name}: splatting ({size} texels)"))
    return maps


def covered_psnr(reference, test, background):
    """PSNR (dB) of `test` against `reference` (uint8 pictures of the same
    view) over the pixels that both cover (not the background colour),
    evaluation.psnr: the peak is the reference's brightest covered value.
    (PSNR, the covered pixels)."""
    colour = np.round(255.0 * np.asarray(background)).astype(np.int16)
    covered = (np.any(reference.astype(np.int16) != colour, axis=-1)
               & np.any(test.astype(np.int16) != colour, axis=-1))
    return evaluation.psnr(reference.astype(float), test.astype(float), covered), int(covered.sum())


def mapper_figures(maps, atlas, camera, light_directions, terms, size, exposure, frames):
    """The atlas mesh with the splatted model through vtkBTFPolyDataMapper in
    one window (rendering.MapperScene): a picture per light with `terms`
    terms, the progressive strip (rendering.PROGRESSIVE_TERMS under the
    first light, each panel labelled with the terms it sums) and the frame
    times with all the lights and `terms` terms. Returns (the pictures,
    the strip, the terms of each panel, the frame times in ms)."""
    scene = rendering.MapperScene(maps, atlas, camera.GetPosition(), camera.GetFocalPoint(),
                                  light_directions[:1], size, exposure,
                                  view_up=camera.GetViewUp(), view_angle=camera.GetViewAngle(),
                                  background=BACKGROUND)
    try:
        pictures = []
        for direction in light_directions:
            scene.set_lights([direction])
            pictures.append(scene.frame(terms)[0])
        scene.set_lights(light_directions[:1])
        panels, counts = [], []
        for n in rendering.PROGRESSIVE_TERMS:
            image, rendered = scene.frame(min(n, terms))
            panels.append(rendering.labelled(image, f"N = {rendered}"))
            counts.append(rendered)
        scene.set_lights(light_directions)
        times = scene.frame_times(terms, frames)
    except RuntimeError as error:
        raise StageError(f"rendering with vtkBTFPolyDataMapper: {error}") from None
    finally:
        scene.close()
    return pictures, sheets.strip(panels), counts, times


def pattern_model(pattern, size, grid, rays, seed, terms, monitor, timer):
    """A built-in pattern's sample, ray traced and factorized once into
    `terms` terms per channel (randomized SVD): (the sample, the model)."""
    source = commands.height_field_source(pattern, size, grid, rays, seed)
    sample = timer.update(monitor, source, "sample", f"generating {pattern}",
                          f"{pattern}: ray tracing")
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputData(sample)
    factorize.SetNumberOfTerms(terms)
    model = vtkbtf.vtkBTFModel()
    model.ShallowCopy(timer.update(monitor, factorize, "factorize", f"factorizing {pattern}",
                                   f"{pattern}: factorizing"))
    return sample, model


def texton_analysis(model, terms, textons, seed, monitor, timer, name):
    """The 3D textons of the model's first `terms` geometry maps per channel."""
    analysis = vtkbtf.vtkBTFTextonAnalysis()
    analysis.SetInputData(model)
    analysis.SetNumberOfTerms(terms)
    analysis.SetNumberOfTextons(textons)
    analysis.SetSeed(seed)
    return timer.update(monitor, analysis, "textons", f"{name}: texton analysis",
                        f"{name}: textons")


def surface_synthesis(mesh, textons, model, terms, scale, levels, seed, monitor, timer, name):
    """The surface texton map and G' on the oriented mesh."""
    synthesis = vtkbtf.vtkBTFSurfaceSynthesis()
    synthesis.SetInputData(mesh)
    synthesis.SetInputData(1, textons)
    synthesis.SetInputData(2, model)
    synthesis.SetNumberOfTerms(terms)
    synthesis.SetScale(scale)
    synthesis.SetNumberOfLevels(levels)
    synthesis.SetSeed(seed)
    return timer.update(monitor, synthesis, "synthesis", f"{name}: surface synthesis",
                        f"{name}: synthesis")


def camera_for(surface, view_from=VIEW_FROM, view_up=VIEW_UP, view_angle=30.0):
    """A camera looking at the centre of the surface's bounding box from
    direction view_from, with that view up, at the distance where the
    points' extent across the view fills nine tenths of the frame."""
    points = numpy_support.vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    low, high = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (low + high)
    toward = np.asarray(view_from, dtype=float)
    toward /= np.linalg.norm(toward)
    up = np.asarray(view_up, dtype=float)
    up = up - np.dot(up, toward) * toward
    up /= np.linalg.norm(up)
    right = np.cross(up, toward)
    offsets = points - centre
    extent = max(np.abs(offsets @ right).max(), np.abs(offsets @ up).max())
    depth = np.abs(offsets @ toward).max()
    distance = depth + extent / (0.9 * math.tan(math.radians(view_angle / 2)))
    camera = vtkCamera()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*(centre + distance * toward))
    camera.SetViewUp(*up)
    camera.SetViewAngle(view_angle)
    camera.SetClippingRange(max(1e-6, distance - 2 * depth), distance + 2 * depth)
    return camera


def camera_light(camera, direction):
    """A directional scene light toward `direction` given in the camera's
    frame (right, up, toward the camera)."""
    toward = np.array(camera.GetPosition()) - np.array(camera.GetFocalPoint())
    toward /= np.linalg.norm(toward)
    up = np.array(camera.GetViewUp())
    right = np.cross(up, toward)
    world = direction[0] * right + direction[1] * up + direction[2] * toward
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(False)
    light.SetPosition(*world)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    return light, world / np.linalg.norm(world)


def draw(surface, camera, size, lighting=False, background=BACKGROUND):
    """The surface's point scalars (uint8 RGB) drawn by an ordinary
    vtkPolyDataMapper, lit by VTK (lighting) or as they are: (H, W, 3)
    uint8, row 0 at the bottom."""
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.SetColorModeToDirectScalars()
    mapper.SetScalarModeToUsePointData()
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    if not lighting:
        actor.GetProperty().LightingOff()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetActiveCamera(camera)
    renderer.SetBackground(*background)
    renderer.ResetCameraClippingRange()
    width, height = size
    window = evaluation.new_window()
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window.Render()
    pixels = vtkUnsignedCharArray()
    window.GetPixelData(0, 0, width - 1, height - 1, 0, pixels, 0)
    image = numpy_support.vtk_to_numpy(pixels).reshape(height, width, 3).copy()
    window.Finalize()
    return image


def shade(surface, model, camera, light, terms, exposure, monitor, label):
    """vtkBTFVertexShading of the synthesized surface for the camera and one
    light: the surface with Radiance and Colors (label: of the stage)."""
    lights = vtkLightCollection()
    lights.AddItem(light)
    shading = vtkbtf.vtkBTFVertexShading()
    shading.SetInputData(surface)
    shading.SetBTFData(model)
    shading.SetCamera(camera)
    shading.SetLights(lights)
    shading.SetNumberOfTerms(terms)
    shading.SetExposure(exposure)
    return monitor.update(shading, label, label)


def label_colours(count):
    """A fixed colour per texton (hues spread by the golden ratio), uint8."""
    return np.array([[round(255 * c) for c in colorsys.hsv_to_rgb((0.618034 * i) % 1.0,
                                                                  0.55 + 0.45 * (i % 2),
                                                                  0.95 - 0.3 * (i % 3 == 2))]
                     for i in range(count)], dtype=np.uint8)


def texton_picture(textons, surface, camera, size):
    """The sample's texton map t_in (left, upscaled) beside the surface
    texton map on the mesh (right, lit by VTK for its shape), in the same
    colours."""
    width, height, _ = textons.GetDimensions()
    labels = numpy_support.vtk_to_numpy(
        textons.GetPointData().GetArray(vtkbtf.vtkBTFTextonAnalysis.TEXTON_LABELS()))
    count = textons.GetFieldData().GetArray(
        vtkbtf.vtkBTFTextonAnalysis.TEXTON_DOT_PRODUCTS()).GetNumberOfTuples()
    colours = label_colours(count)
    scale = max(1, size[1] // height)
    sample_map = np.kron(colours[labels.reshape(height, width)],
                         np.ones((scale, scale, 1), dtype=np.uint8))
    mesh = vtkPolyData()
    mesh.ShallowCopy(surface)
    surface_labels = numpy_support.vtk_to_numpy(mesh.GetPointData().GetArray(
        vtkbtf.vtkBTFSurfaceSynthesis.TEXTON_LABELS()))
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(colours[surface_labels]), deep=True)
    scalars.SetName("TextonColours")
    mesh.GetPointData().SetScalars(scalars)
    on_mesh = draw(mesh, camera, size, lighting=True)
    return sheets.strip([sample_map, on_mesh])


def write_vtp(surface, path, monitor):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(surface)
    writer.SetFileName(path)
    writer.SetDataModeToAppended()
    writer.SetCompressorTypeToZLib()
    monitor.write(writer, f"writing {path}", f"writing {os.path.basename(path)}")


def synthesize_pattern(pattern, mesh, mesh_report, options, output, monitor, timer=None,
                       sample_model=None, atlas=None):
    """Synthesize one pattern on the prepared (oriented) mesh and write its
    files into `output`: <pattern>_vertex_lights.png (the per-vertex shading
    under the three lights), <pattern>_textons.png (the texton maps),
    <pattern>_synthesized.vtp. options: size, grid, rays, seed, terms,
    textons, scale (None: one texel per mean edge), levels (None:
    vtkBTFSurfaceSynthesis's own for the sample's size), exposure, image_size,
    view and view_up (the camera: from the mesh toward it, and its up).
    sample_model: an already factorized (sample, model) of the pattern with
    at least options.terms terms. atlas: (the atlas mesh, its report) from
    carry_orientation; with it G' is splatted into the atlas (options.max_hausdorff:
    the retiling's bound) and rendered by the GPU mapper:
    <pattern>_mapper_lights.png (the same camera and lights as the
    per-vertex pictures), <pattern>_mapper_progressive.png (N = 1, 2, 5, 10
    under the first light) and, unless options.write_model is False,
    <pattern>_atlas_model.exr (vtkBTFModelWriter); the report gains the
    splatting's metrics, the mapper's frame times and the PSNR of each
    mapper picture against the per-vertex one. Returns the pattern's report
    (files, metrics, per-stage seconds)."""
    timer = timer or Timer()
    if sample_model is None:
        sample_model = pattern_model(pattern, options.size, options.grid, options.rays,
                                     options.seed, options.terms, monitor, timer)
    _, model = sample_model
    if model.GetNumberOfTerms() < options.terms:
        raise StageError(f"{pattern}: the factorization holds {model.GetNumberOfTerms()} terms, "
                         f"fewer than the {options.terms} asked for (the sample's rank)")
    textons = texton_analysis(model, options.terms, options.textons, options.seed, monitor,
                              timer, pattern)
    scale = options.scale if options.scale is not None else 1.0 / mesh_report["mean_edge_length"]
    levels = options.levels if options.levels is not None else 0
    surface = surface_synthesis(mesh, textons, model, options.terms, scale, levels,
                                options.seed, monitor, timer, pattern)
    result = vtkPolyData()
    result.ShallowCopy(surface)
    camera = camera_for(result, options.view, options.view_up)
    size = tuple(options.image_size)
    pictures, light_directions, worlds = [], [], []
    start = time.perf_counter()
    for number, direction in enumerate(CAMERA_LIGHTS, 1):
        light, world = camera_light(camera, direction)
        shaded = shade(result, model, camera, light, options.terms, options.exposure, monitor,
                       f"{pattern}: vertex shading, light {number}")
        pictures.append(draw(shaded, camera, size))
        light_directions.append([round(float(v), 6) for v in world])
        worlds.append(world)
    timer.add("vertex_shading", time.perf_counter() - start)
    lights_path = os.path.join(output, f"{pattern}_vertex_lights.png")
    sheets.write_png(sheets.strip(pictures), lights_path)
    start = time.perf_counter()
    textons_path = os.path.join(output, f"{pattern}_textons.png")
    sheets.write_png(texton_picture(textons, result, camera, size), textons_path)
    timer.add("texton_picture", time.perf_counter() - start)
    start = time.perf_counter()
    vtp_path = os.path.join(output, f"{pattern}_synthesized.vtp")
    write_vtp(result, vtp_path, monitor)
    timer.add("write", time.perf_counter() - start)
    mapped = {} if atlas is None else mapper_stage(
        pattern, result, model, atlas, camera, worlds, pictures, options, output, monitor, timer)
    analysis = vtkbtf.vtkBTFTextonAnalysis
    synthesis = vtkbtf.vtkBTFSurfaceSynthesis
    return {
        "pattern": pattern,
        "sample": {"texels": [options.size, options.size], "angular_grid": [options.grid] * 4,
                   "rays_per_texel": options.rays, "seed": options.seed},
        "terms": options.terms,
        "levels": field_value(surface, synthesis.LEVELS()),
        "scale_texels_per_unit": scale,
        "texels_per_edge": scale * mesh_report["mean_edge_length"],
        "textons": {"count": options.textons, **fields(textons, [
            analysis.QUANTIZATION_ERROR(), analysis.RELATIVE_QUANTIZATION_ERROR(),
            analysis.KMEANS_ITERATIONS(), analysis.KMEANS_CONVERGED()])},
        "synthesis": fields(result, [
            synthesis.NEIGHBOURHOOD_ERROR_MEAN(), synthesis.NEIGHBOURHOOD_ERROR_P95(),
            synthesis.COHERENCE(), synthesis.LEVEL_SIZES(), synthesis.LEVELS(),
            synthesis.PASSES()]),
        "vertex_lights": os.path.basename(lights_path),
        "vertex_lights_layout": "columns: lights toward " + ", ".join(
            str(d) for d in light_directions) + " (world), camera from "
            + str([round(v, 6) for v in camera.GetPosition()]),
        "textons_picture": os.path.basename(textons_path),
        "textons_layout": "left: the sample's texton map t_in; right: the surface texton map",
        "synthesized_mesh": os.path.basename(vtp_path),
        **mapped,
        "seconds": dict(timer.seconds),
    }


def mapper_stage(pattern, surface, model, atlas, camera, light_directions, vertex_pictures,
                 options, output, monitor, timer):
    """synthesize_pattern's section 4.4 part (see there): the report's
    entries."""
    atlas_mesh, atlas_report = atlas
    maps = splat(surface, atlas_mesh, model, atlas_report["texture_size"], options.max_hausdorff,
                 monitor, timer, pattern)
    size = tuple(options.image_size)
    start = time.perf_counter()
    with monitor.stage(f"{pattern}: GPU mapper"):
        pictures, strip, counts, times = mapper_figures(
            maps, atlas_mesh, camera, light_directions, options.terms, size, options.exposure,
            FRAMES)
    timer.add("mapper_rendering", time.perf_counter() - start)
    lights_path = os.path.join(output, f"{pattern}_mapper_lights.png")
    sheets.write_png(sheets.strip(pictures), lights_path)
    strip_path = os.path.join(output, f"{pattern}_mapper_progressive.png")
    sheets.write_png(strip, strip_path)
    psnr, covered = zip(*(covered_psnr(reference, picture, BACKGROUND)
                          for reference, picture in zip(vertex_pictures, pictures)))
    median = float(np.median(times))
    entry = {
        "splat": {"texture_size": [maps.GetWidth(), maps.GetHeight()], **fields(maps, [
            vtkbtf.vtkBTFSplatGeometryMaps.MAXIMUM_DISTANCE(),
            vtkbtf.vtkBTFSplatGeometryMaps.READBACK_ERROR(),
            vtkbtf.vtkBTFSplatGeometryMaps.SEAM_JUMP(),
            vtkbtf.vtkBTFSplatGeometryMaps.INTERIOR_JUMP(),
            vtkbtf.vtkBTFSplatGeometryMaps.COVERAGE(),
            vtkbtf.vtkBTFSplatGeometryMaps.EMPTY_CHARTS(),
            vtkbtf.vtkBTFSplatGeometryMaps.REFINEMENTS()])},
        "mapper_lights": os.path.basename(lights_path),
        "mapper_lights_layout": "columns: the lights of vertex_lights; vtkBTFPolyDataMapper on "
        "the atlas mesh with the splatted geometry maps, " + f"{options.terms} terms",
        "mapper_progressive": os.path.basename(strip_path),
        "mapper_progressive_terms": counts,
        "mapper_frame": {"milliseconds_median": round(median, 3),
                         "frames_per_second": round(1000.0 / median, 2) if median > 0 else None,
                         "milliseconds": [round(t, 3) for t in times],
                         "terms": options.terms, "lights": len(light_directions),
                         "size": list(size)},
        "mapper_vs_vertex_psnr_db": [round(p, 2) for p in psnr],
        "mapper_vs_vertex_covered_pixels": list(covered),
        "mapper_vs_vertex_note": "PSNR of each mapper picture against the per-vertex picture "
        "of the same light, 8-bit sRGB, over the pixels both cover, the peak the per-vertex "
        "picture's brightest covered value",
    }
    if getattr(options, "write_model", True):
        start = time.perf_counter()
        model_path = os.path.join(output, f"{pattern}_atlas_model.exr")
        writer = vtkbtf.vtkBTFModelWriter()
        writer.SetInputData(maps)
        writer.SetFileName(model_path)
        monitor.write(writer, f"writing {model_path}", f"writing {os.path.basename(model_path)}")
        timer.add("write_model", time.perf_counter() - start)
        entry["atlas_model"] = os.path.basename(model_path)
    return entry


def read_surface(path, monitor):
    """A mesh file (meshes.EXTENSIONS) as a vtkPolyData with polygons."""
    mesh = meshes.read_mesh(path, monitor)
    if mesh.GetNumberOfPolys() + mesh.GetNumberOfStrips() == 0:
        raise StageError(f"{path}: the mesh has no polygons")
    return mesh


def frame_rate(frames_per_second):
    """'12.3 frames per second', or 'an unmeasurably short frame' for None."""
    if frames_per_second is None:
        return "an unmeasurably short frame"
    return f"{frames_per_second:.1f} frames per second"


def mapper_summary(report, atlas):
    """One line on the atlas (carry_orientation's report), the splatting and the
    GPU mapper of a pattern's report."""
    frame = report["mapper_frame"]
    return (f"atlas: {int(atlas['AtlasCharts'])} charts, {100.0 * atlas['AtlasUtilization']:.0f} % of "
            f"{atlas['texture_size']}^2 texels; splat readback error "
            f"{100.0 * report['splat']['SplatReadbackError']:.2f} %; GPU mapper "
            f"{frame_rate(frame['frames_per_second'])} (median of {len(frame['milliseconds'])}, "
            f"N = {frame['terms']}, {frame['lights']} lights, {frame['size'][0]} x "
            f"{frame['size'][1]}); PSNR against the per-vertex shading "
            + ", ".join(f"{p:.1f}" for p in report["mapper_vs_vertex_psnr_db"]) + " dB")


def written_files(report):
    """The files a pattern's report names, in the order they were written
    (the atlas mesh first when the report has one with a file)."""
    names = [report["atlas"]["file"]] if "file" in report.get("atlas", {}) else []
    return names + [report[key] for key in (
        "vertex_lights", "textons_picture", "synthesized_mesh", "mapper_lights",
        "mapper_progressive", "atlas_model") if key in report]

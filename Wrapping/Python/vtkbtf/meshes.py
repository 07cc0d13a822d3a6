"""Meshes to render a BTF on: reading OBJ, PLY, STL and VTP files with VTK's
readers and OFF files (which VTK 9.1 has no reader for) here, texture
coordinates from the file or from one of VTK's texture maps, and the BTF
frames (vtkBTFSurfaceFrames)."""

import os

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersTexture import (
    vtkTextureMapToCylinder, vtkTextureMapToPlane, vtkTextureMapToSphere)
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import vtkbtf
from vtkbtf.progress import StageError

READERS = {".obj": vtkOBJReader, ".ply": vtkPLYReader, ".stl": vtkSTLReader,
           ".vtp": vtkXMLPolyDataReader, ".off": None}
EXTENSIONS = tuple(READERS)

# --tcoords: keep the file's, or make them with a VTK texture map.
TEXTURE_MAPS = {"file": None, "plane": vtkTextureMapToPlane, "sphere": vtkTextureMapToSphere,
                "cylinder": vtkTextureMapToCylinder}


def read_off(path):
    """A vtkPolyData from an OFF file (Geomview's format: OFF, COFF, NOFF,
    STOFF and their combinations; per-vertex colours are ignored, normals
    and texture coordinates kept). Raises ValueError naming the line."""
    with open(path) as stream:
        rows = []
        for number, line in enumerate(stream, 1):
            text = line.split("#", 1)[0].split()
            if text:
                rows.append((number, text))
    if not rows or not rows[0][1][0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file (no OFF header)")
    number, header = rows[0]
    keyword = header[0][:-3]
    flags = {"ST": False, "C": False, "N": False}
    for flag in ("ST", "C", "N"):
        if keyword.startswith(flag):
            flags[flag] = True
            keyword = keyword[len(flag):]
    if keyword:
        raise ValueError(f"{path}: line {number}: unsupported OFF variant {header[0]}")
    counts, body = header[1:], rows[1:]
    if not counts:
        if not body:
            raise ValueError(f"{path}: no vertex and face counts")
        number, counts = body[0]
        body = body[1:]
    try:
        n_points, n_faces = int(counts[0]), int(counts[1])
    except (ValueError, IndexError):
        raise ValueError(f"{path}: line {number}: bad counts {' '.join(counts)!r}") from None
    if n_points < 0 or n_faces < 0 or len(body) < n_points + n_faces:
        raise ValueError(f"{path}: {n_points} vertices and {n_faces} faces announced, "
                         f"{len(body)} lines found")
    width = 3 + (3 if flags["N"] else 0)
    points = np.empty((n_points, 3))
    normals = np.empty((n_points, 3)) if flags["N"] else None
    tcoords = np.empty((n_points, 2)) if flags["ST"] else None
    for i, (number, values) in enumerate(body[:n_points]):
        try:
            numbers = [float(v) for v in values]
        except ValueError:
            raise ValueError(f"{path}: line {number}: not a vertex") from None
        if len(numbers) < width + (2 if flags["ST"] else 0):
            raise ValueError(f"{path}: line {number}: too few values for a vertex")
        points[i] = numbers[:3]
        if normals is not None:
            normals[i] = numbers[3:6]
        if tcoords is not None:
            tcoords[i] = numbers[-2:]
    offsets, connectivity = [0], []
    for number, values in body[n_points:n_points + n_faces]:
        try:
            corners = int(values[0])
            indices = [int(v) for v in values[1:1 + corners]]
        except ValueError:
            raise ValueError(f"{path}: line {number}: not a face") from None
        if corners < 3 or len(indices) != corners or min(indices) < 0 or max(indices) >= n_points:
            raise ValueError(f"{path}: line {number}: bad face")
        connectivity += indices
        offsets.append(len(connectivity))
    if not np.isfinite(points).all():
        raise ValueError(f"{path}: a vertex is not finite")
    polydata = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_support.numpy_to_vtk(points, deep=True))
    polydata.SetPoints(vtk_points)
    cells = vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtkIdTypeArray(np.array(offsets, dtype=np.int64), deep=True),
                  numpy_support.numpy_to_vtkIdTypeArray(np.array(connectivity, dtype=np.int64),
                                                         deep=True))
    polydata.SetPolys(cells)
    if normals is not None:
        array = numpy_support.numpy_to_vtk(normals, deep=True)
        array.SetName("Normals")
        polydata.GetPointData().SetNormals(array)
    if tcoords is not None:
        array = numpy_support.numpy_to_vtk(tcoords, deep=True)
        array.SetName("TCoords")
        polydata.GetPointData().SetTCoords(array)
    return polydata


def read_mesh(path, monitor):
    """The surface of a mesh file (by its extension, one of EXTENSIONS)."""
    extension = os.path.splitext(path)[1].lower()
    if extension == ".off":
        try:
            return read_off(path)
        except (OSError, UnicodeDecodeError, ValueError) as error:
            raise StageError(f"reading {path}: {error}") from None
    reader = READERS[extension]()
    reader.SetFileName(path)
    return monitor.read(reader, path)


def surface(path, tcoords, monitor):
    """A mesh file made ready for the BTF mapper: texture coordinates (the
    file's, or a texture map's), normals, tangents and bitangents. With the
    file's texture coordinates, a mesh that has point Normals and Tangents
    keeps them (the frame the BTF is laid out in, as on the atlas mesh of
    `vtkbtf synthesize`, whose tangents are the synthesis's field); other
    meshes get their frames from vtkBTFSurfaceFrames."""
    mesh = read_mesh(path, monitor)
    if mesh.GetNumberOfPolys() + mesh.GetNumberOfStrips() == 0:
        raise StageError(f"{path}: the mesh has no polygons")
    if TEXTURE_MAPS[tcoords] is None:
        points = mesh.GetPointData()
        if points.GetTCoords() is None:
            raise StageError(f"{path}: the mesh has no texture coordinates; make some with "
                             "--tcoords plane, sphere or cylinder")
        if points.GetNormals() is not None and points.GetTangents() is not None:
            return mesh
        textured = mesh
    else:
        texture_map = TEXTURE_MAPS[tcoords]()
        texture_map.SetInputData(mesh)  # the map fits itself to the mesh's points
        textured = monitor.update(texture_map, f"texture coordinates of {path}")
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputData(textured)
    return monitor.update(frames, f"surface frames of {path}", "surface frames")

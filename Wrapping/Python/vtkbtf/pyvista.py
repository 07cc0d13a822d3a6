"""A BTF on a PyVista plotter in one call (optional: vtkbtf never needs
pyvista, and nothing imports this module but its user).

    import pyvista, vtkbtf.pyvista
    plotter = pyvista.Plotter()
    vtkbtf.pyvista.add_btf(plotter, pyvista.ParametricTorus(), "weave.model.exr", terms=8)
    plotter.show()

PyVista must use the VTK vtkbtf was built against. With Debian 12's VTK
9.1, pyvista 0.44 works (checked with 0.44.2) when installed without its
`vtk` requirement, in a virtual environment that sees Debian's packages:

    python3 -m venv --system-site-packages ENV
    ENV/bin/pip install --no-deps "pyvista==0.44.*"
    ENV/bin/pip install -c <(echo numpy==$(python3 -c 'import numpy; print(numpy.__version__)')) \\
        matplotlib pillow pooch scooby typing-extensions

(the constraint keeps Debian's numpy, which Debian's VTK was built with).
"""

import os

import pyvista

import vtkbtf
from vtkbtf import commands
from vtkbtf.progress import Monitor, StageError


def read_model(path):
    """A vtkBTFModel from a model file; ValueError with the reader's message."""
    try:
        return commands.read_model(os.fspath(path), Monitor("off"))
    except StageError as error:
        raise ValueError(str(error)) from None


def add_btf(plotter, mesh, model, terms=None, exposure=3.0, tiling=(1.0, 1.0), **kwargs):
    """Add `mesh` (a pyvista or VTK surface with texture coordinates) drawn
    with the BTF `model` (a vtkBTFModel or a model file's path) through
    vtkBTFPolyDataMapper to `plotter`, under the plotter's lights. `terms`:
    the terms summed per channel (all by default); the mapper is the actor's
    (actor.GetMapper()), so it can be changed between frames. Other keyword
    arguments go to plotter.add_actor (name, reset_camera, ...). Returns the
    actor."""
    if not isinstance(model, vtkbtf.vtkBTFModel):
        model = read_model(model)
    if vtkbtf.grid_resolution(model) is None:
        raise ValueError("the model has irregular directions (no angular grid): the GPU "
                         "mapper needs a model factorized on a grid")
    surface = pyvista.wrap(mesh)
    if not isinstance(surface, pyvista.PolyData):
        surface = surface.extract_surface()
    if surface.GetPointData().GetTCoords() is None:
        raise ValueError("the mesh has no texture coordinates (pyvista: mesh.texture_map_to_plane() "
                         "or texture_map_to_sphere() make some)")
    frames = vtkbtf.vtkBTFSurfaceFrames()
    frames.SetInputData(surface)
    try:
        prepared = Monitor("off").update(frames, "surface frames")
    except StageError as error:
        raise ValueError(str(error)) from None
    mapper = vtkbtf.vtkBTFPolyDataMapper()
    mapper.SetInputData(prepared)
    mapper.SetModelData(model)
    mapper.SetNumberOfTerms(model.GetNumberOfTerms() if terms is None else terms)
    mapper.SetExposure(exposure)
    mapper.SetTilingFactor(*tiling)
    actor = pyvista.Actor(mapper=mapper)
    # pyvista's default flat shading would drop the point normals the BTF
    # frames need.
    actor.GetProperty().SetInterpolationToGouraud()
    plotter.add_actor(actor, **kwargs)
    return actor

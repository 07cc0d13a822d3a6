"""vtkbtf.pyvista: a BTF actor on a pyvista.Plotter in one call, rendering
what vtkbtf.rendering.render_frame renders for the same camera and light.
Skipped where pyvista is not importable (it is never a dependency; see
vtkbtf/pyvista.py for the version that works with Debian's VTK)."""

import os

import numpy as np
import pytest

pyvista = pytest.importorskip("pyvista")

import vtkbtf  # noqa: E402
import vtkbtf.pyvista  # noqa: E402
from vtkbtf import commands, rendering  # noqa: E402

if not os.environ.get("DISPLAY"):
    pytest.skip("pyvista's plotter needs an X display (xvfb-run)", allow_module_level=True)


def small_model():
    source = commands.height_field_source("weave", 16, 4, 1, 1)
    factorize = vtkbtf.vtkBTFFactorize()
    factorize.SetInputConnection(source.GetOutputPort())
    factorize.SetNumberOfTerms(4)
    factorize.Update()
    model = vtkbtf.vtkBTFModel()
    model.DeepCopy(factorize.GetOutput())
    return model


def test_add_btf_renders_the_mapper_frame(tmp_path):
    model = small_model()
    make, eye, focal = rendering.SURFACES["torus"]
    light = (-0.6, 0.5, 1.0)
    size = (96, 80)
    expected, _ = rendering.render_frame(model, make(), eye, focal, [light], 3, size, 3.0)

    plotter = pyvista.Plotter(off_screen=True, window_size=size, lighting="none")
    plotter.ren_win.SetMultiSamples(0)  # as render_frame's window
    plotter.set_background((0.12, 0.12, 0.15))
    plotter.add_light(pyvista.Light(position=light, focal_point=(0.0, 0.0, 0.0),
                                    light_type="scene light", intensity=1.0))
    actor = vtkbtf.pyvista.add_btf(plotter, make(), model, terms=3)
    plotter.camera.position = eye
    plotter.camera.focal_point = focal
    plotter.camera.up = (0.0, 0.0, 1.0)
    plotter.camera.view_angle = 30.0
    plotter.renderer.ResetCameraClippingRange()
    image = plotter.screenshot(return_img=True)[::-1]  # row 0 at the bottom, as VTK's
    mapper = actor.GetMapper()
    assert mapper.GetLastError() == ""
    assert mapper.GetNumberOfUploadedTerms() == 4
    plotter.close()
    assert image.shape == expected.shape
    # The same frame, pixel for pixel, and the torus covers much of it.
    assert np.array_equal(image, expected)
    background = np.all(expected == np.round(np.array([0.12, 0.12, 0.15]) * 255), axis=2)
    assert (~background).mean() > 0.2


def test_add_btf_reads_model_files_and_refuses_meshes_without_tcoords(tmp_path):
    model = small_model()
    path = tmp_path / "model.exr"
    writer = vtkbtf.vtkBTFModelWriter()
    writer.SetInputData(model)
    writer.SetFileName(str(path))
    assert writer.Write()
    plotter = pyvista.Plotter(off_screen=True, window_size=(32, 32))
    actor = vtkbtf.pyvista.add_btf(plotter, rendering.torus(), str(path))
    assert actor.GetMapper().GetNumberOfTerms() == 4
    with pytest.raises(ValueError, match="no texture coordinates"):
        vtkbtf.pyvista.add_btf(plotter, pyvista.Sphere(), model)
    with pytest.raises(ValueError, match="Cannot read"):
        vtkbtf.pyvista.add_btf(plotter, rendering.torus(), str(tmp_path / "missing.exr"))
    plotter.close()

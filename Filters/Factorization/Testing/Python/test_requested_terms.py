"""Terms requests through a pipeline (vtkBTFModelAlgorithm.REQUESTED_TERMS):
a consumer asking for N terms costs one factorization (and one
quantization) and nothing upstream of them; a request holds for one update,
so a plain Update() afterwards gives the producer's own NumberOfTerms; the
model writer asks for nothing (every term) and a model reader is not re-read
for a request. Executions are counted with EndEvent observers; the sample is
ray-traced (32 x 32 texels on a 4^4 grid)."""

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkCamera, vtkLight, vtkLightCollection

import vtkbtf
from btftesting import small_factorization

REQUESTED = vtkbtf.vtkBTFModelAlgorithm.REQUESTED_TERMS()


def count_executions(**stages):
    """{name: executions so far} of each algorithm, kept up to date."""
    counts = dict.fromkeys(stages, 0)
    for name, algorithm in stages.items():
        algorithm.AddObserver("EndEvent", lambda obj, event, name=name: counts.update({name: counts[name] + 1}))
    return counts


def taken(counts):
    """The counts, then reset to zero."""
    result = dict(counts)
    counts.update(dict.fromkeys(counts, 0))
    return result


def make_pipeline(terms=12):
    factorize = small_factorization("Hole", terms, exact=False)
    source = factorize.GetInputAlgorithm()
    quantize = vtkbtf.vtkBTFQuantize()
    quantize.SetInputConnection(factorize.GetOutputPort())
    return source, factorize, quantize


def make_renderer(model_port):
    """A software renderer of the model on a plane (normals +z, tangents +x)."""
    plane = vtkPlaneSource()
    plane.Update()
    surface = vtkPolyData()
    surface.DeepCopy(plane.GetOutput())
    n = surface.GetNumberOfPoints()
    surface.GetPointData().SetNormals(numpy_support.numpy_to_vtk(np.tile([0.0, 0.0, 1.0], (n, 1)), deep=True))
    surface.GetPointData().SetTangents(numpy_support.numpy_to_vtk(np.tile([1.0, 0.0, 0.0], (n, 1)), deep=True))
    camera = vtkCamera()
    camera.SetPosition(0.3, -0.5, 3.0)
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(0.2, 0.4, 1.0)
    lights = vtkLightCollection()
    lights.AddItem(light)
    renderer = vtkbtf.vtkBTFSoftwareRenderer()
    renderer.SetInputData(surface)
    renderer.SetBTFConnection(model_port)
    renderer.SetCamera(camera)
    renderer.SetLights(lights)
    return renderer


def test_renderer_requests_cost_one_factorization_and_nothing_upstream():
    source, factorize, quantize = make_pipeline()
    renderer = make_renderer(quantize.GetOutputPort())
    counts = count_executions(source=source, factorize=factorize, quantize=quantize)
    renderer.SetNumberOfTerms(5)
    renderer.Update()
    assert taken(counts) == {"source": 1, "factorize": 1, "quantize": 1}
    for terms in (12, 5):
        renderer.SetNumberOfTerms(terms)
        renderer.Update()
        assert taken(counts) == {"source": 0, "factorize": 1, "quantize": 1}, terms
        assert factorize.GetComputedTerms() == terms
        assert quantize.GetOutput().GetNumberOfTerms() == terms
        assert not source.GetOutputInformation(0).Has(REQUESTED)
    # Another render with the same request executes nothing upstream.
    renderer.Modified()
    renderer.Update()
    assert taken(counts) == {"source": 0, "factorize": 0, "quantize": 0}

    # The request ended with the renderer's update: a plain Update() gives
    # the factorization's own 12 terms, once, and the quantization follows.
    assert not factorize.GetOutputInformation(0).Has(REQUESTED)
    factorize.Update()
    assert taken(counts) == {"source": 0, "factorize": 1, "quantize": 0}
    assert factorize.GetOutput().GetNumberOfTerms() == 12
    quantize.Update()
    assert taken(counts) == {"source": 0, "factorize": 0, "quantize": 1}
    assert quantize.GetOutput().GetNumberOfTerms() == 12

    # Asking for more terms than NumberOfTerms is asking for them all: the
    # model made without a request answers it.
    renderer.SetNumberOfTerms(40)
    renderer.Update()
    assert taken(counts) == {"source": 0, "factorize": 0, "quantize": 0}


def test_a_request_holds_for_one_update():
    source, factorize, _ = make_pipeline()
    counts = count_executions(source=source, factorize=factorize)
    factorize.GetOutputInformation(0).Set(REQUESTED, 3)
    factorize.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 3
    assert not factorize.GetOutputInformation(0).Has(REQUESTED)
    factorize.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 12
    factorize.Update()
    assert taken(counts) == {"source": 1, "factorize": 2}
    # Also when the request is already answered (no data pass).
    factorize.GetOutputInformation(0).Set(REQUESTED, 12)
    factorize.Update()
    assert not factorize.GetOutputInformation(0).Has(REQUESTED)
    assert taken(counts) == {"source": 0, "factorize": 0}


def test_writer_asks_for_every_term_and_reader_is_not_reread(tmp_path):
    source, factorize, _ = make_pipeline(terms=6)
    renderer = make_renderer(factorize.GetOutputPort())
    writer = vtkbtf.vtkBTFModelWriter()
    writer.SetInputConnection(factorize.GetOutputPort())
    path = str(tmp_path / "model.exr")
    writer.SetFileName(path)
    counts = count_executions(source=source, factorize=factorize)
    factorize.Update()
    assert writer.Write() == 1
    assert taken(counts) == {"source": 1, "factorize": 1}
    renderer.SetNumberOfTerms(3)
    renderer.Update()
    assert factorize.GetOutput().GetNumberOfTerms() == 3
    assert writer.Write() == 1
    assert taken(counts) == {"source": 0, "factorize": 2}

    reader = vtkbtf.vtkBTFModelReader()
    reader.SetFileName(path)
    reader.Update()
    assert reader.GetOutput().GetNumberOfTerms() == 6
    renderer.SetBTFConnection(reader.GetOutputPort())
    reads = count_executions(reader=reader)
    for terms in (5, 2, 5):
        renderer.SetNumberOfTerms(terms)
        renderer.Update()
    assert reads == {"reader": 0}

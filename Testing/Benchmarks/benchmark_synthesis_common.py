"""What the synthesis benchmarks share: figures against same-run
baselines, field values, and libcgal-demo's bunny."""

import os
import tarfile

import numpy as np
from vtkmodules.util import numpy_support

ARCHIVE = "/usr/share/doc/libcgal-dev/data.tar.gz"
BUNNY = "data/meshes/bunny00.off"


def figure(name, value, unit, baseline_name, baseline, note=""):
    """A figure against the baseline measured in the same run."""
    ratio = value / baseline if baseline and np.isfinite(value / baseline) else None
    return {"name": name, "value": value, "unit": unit,
            "baseline": {"name": baseline_name, "value": baseline, "unit": unit},
            "ratio": ratio, "note": note}


def field(data, name):
    """The first value of a field data array as a float (None if absent)."""
    array = data.GetFieldData().GetArray(name)
    return None if array is None else float(numpy_support.vtk_to_numpy(array).ravel()[0])


def extract_bunny(output):
    """bunny00.off extracted from libcgal-demo's archive under output/cgal;
    its path."""
    with tarfile.open(ARCHIVE) as archive:
        archive.extract(BUNNY, os.path.join(output, "cgal"))
    return os.path.join(output, "cgal", BUNNY)

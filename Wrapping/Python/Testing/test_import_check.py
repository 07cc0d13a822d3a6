"""Importing vtkbtf with another VTK first on the path (as a pip-installed
`vtk` would be) fails with an ImportError that names the VTK found, instead
of crashing when the compiled modules load. The other VTK is simulated by a
fake `vtkmodules` package in a temporary folder."""

import os
import subprocess
import sys

import vtkmodules
from vtkmodules.vtkCommonCore import vtkVersion

import vtkbtf

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(vtkbtf.__file__)))
# bin/vtkbtf of the build tree (ctest says where; lib/python3/dist-packages
# is three levels below the build tree otherwise).
SCRIPT = os.environ.get("VTKBTF_SCRIPT") or os.path.join(PACKAGE_DIR, "..", "..", "..", "bin", "vtkbtf")


def fake_vtk(folder, version):
    package = folder / "vtkmodules"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "vtkCommonCore.py").write_text(
        "class vtkVersion:\n"
        "    @staticmethod\n"
        f"    def GetVTKVersion():\n        return {version!r}\n")
    return package


def import_with(folder, code="import vtkbtf"):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(folder), PACKAGE_DIR]))
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          timeout=60)


def test_the_build_vtk_is_the_one_loaded():
    assert vtkbtf.VTK_VERSION == vtkVersion.GetVTKVersion()
    assert os.path.realpath(vtkbtf.VTK_MODULES_DIRECTORY) == os.path.realpath(
        os.path.dirname(vtkmodules.__file__))


def test_another_vtk_version_is_refused(tmp_path):
    package = fake_vtk(tmp_path, "9.3.1")
    result = import_with(tmp_path)
    assert result.returncode == 1  # an exception, not a signal
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: vtkbtf was built against VTK " + vtkbtf.VTK_VERSION)
    assert "VTK 9.3.1 from " + str(package) in last
    assert "PYTHONNOUSERSITE=1" in last and "/usr/bin/python3" in last


def test_the_same_version_elsewhere_is_refused(tmp_path):
    package = fake_vtk(tmp_path, vtkbtf.VTK_VERSION)
    result = import_with(tmp_path)
    assert result.returncode == 1
    assert f"VTK {vtkbtf.VTK_VERSION} from {package}" in result.stderr


def test_the_check_runs_before_the_compiled_modules(tmp_path):
    fake_vtk(tmp_path, "9.3.1")
    # None of vtkbtf's compiled modules (nor VTK's real ones) was loaded.
    result = import_with(tmp_path, "import sys\ntry:\n    import vtkbtf\nexcept ImportError:\n"
                         "    print(sorted(m for m in sys.modules if m.startswith(('vtkbtf.vtkBTF',"
                         " 'vtkmodules.vtkCommon'))))")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "['vtkmodules.vtkCommonCore']"


def test_the_command_says_it_in_one_line(tmp_path):
    fake_vtk(tmp_path, "9.3.1")
    env = dict(os.environ, PYTHONPATH=str(tmp_path))
    result = subprocess.run([SCRIPT, "--version"], capture_output=True, text=True, env=env,
                            timeout=60)
    assert result.returncode == 1
    assert result.stderr.startswith("vtkbtf: error: vtkbtf was built against VTK")
    assert "VTK 9.3.1" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1

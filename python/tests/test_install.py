"""`cmake --install` puts the package where the interpreter finds it."""

import os
import subprocess
import sys
import sysconfig

import pytest


def test_the_default_prefix_is_on_the_interpreters_path():
    relative = os.environ.get("MCS_PYTHON_INSTALL_DIR")
    if not relative:
        pytest.fail("MCS_PYTHON_INSTALL_DIR not set (run the tests through ctest)")
    # CMake's default prefix is /usr/local; Debian's interpreter reads /usr/local/lib/python3.X/dist-packages
    assert os.path.normpath(os.path.join(sysconfig.get_path("data"), relative)) == sysconfig.get_path("platlib")
    assert sysconfig.get_path("platlib") in sys.path or sysconfig.get_path("data") != "/usr/local"


def test_an_installed_package_works(tmp_path):
    build, relative = os.environ.get("MCS_BUILD_DIR"), os.environ.get("MCS_PYTHON_INSTALL_DIR")
    subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path), "--component", "python"], check=True,
                   capture_output=True)
    site = tmp_path / relative
    script = ("import numpy, mesh_contraction_skeletonization as mcs, make_meshes; v, f = make_meshes.ellipsoid(); "
              "s = mcs.skeletonize(numpy.array(v), numpy.array(f)); print(mcs.__file__, len(s.radii))")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(site), os.path.join(os.path.dirname(__file__), "..", "..",
                                                                                  "tools", "tests")]))
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert done.returncode == 0, done.stderr
    where, nodes = done.stdout.split()
    assert where.startswith(str(site)) and int(nodes) > 2

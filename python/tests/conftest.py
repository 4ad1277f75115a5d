"""Fixtures of the Python module's tests: the tool to compare with, CGAL's meshes, generated ones.

Run by ctest (python_tests) with PYTHONPATH on the build tree's package, MCS_SKELETONIZE the tool
and MCS_MESH_DIR CGAL's meshes.
"""

import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "tests"))
import make_meshes  # noqa: E402  (the tool tests' generated shapes)


@pytest.fixture(scope="session")
def tool():
    path = os.environ.get("MCS_SKELETONIZE")
    if not path or not os.path.exists(path):
        pytest.fail("MCS_SKELETONIZE does not name the skeletonize tool (run the tests through ctest)")
    return path


@pytest.fixture(scope="session")
def elephant():
    path = os.path.join(os.environ.get("MCS_MESH_DIR", ""), "elephant.off")
    if not os.path.exists(path):
        pytest.fail("CGAL's elephant.off not found: MCS_MESH_DIR=%r" % os.environ.get("MCS_MESH_DIR"))
    return path


@pytest.fixture
def ellipsoid_mesh():
    """A closed ellipsoid, long along x (its skeleton is a path), as arrays."""
    import numpy
    v, f = make_meshes.ellipsoid()
    return numpy.array(v, dtype=float), numpy.array(f, dtype=numpy.int64)


def write_off(path, vertices, faces):
    make_meshes.off(str(path), [tuple(map(float, v)) for v in vertices], [tuple(map(int, f)) for f in faces])
    return str(path)

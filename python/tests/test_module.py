"""skeletonize() from Python: arrays in and out, options, the same skeleton and documents as the
command-line tool, errors, point clouds, the writers."""

import json
import os
import subprocess
import threading

import numpy
import pytest

import mesh_contraction_skeletonization as mcs
from conftest import write_off

# keys whose values are wall-clock times, which no two runs share
TIMES = {"seconds", "total_seconds", "structure_seconds"}


def without_times(document):
    if isinstance(document, dict):
        return {k: without_times(v) for k, v in document.items() if k not in TIMES}
    if isinstance(document, list):
        return [without_times(v) for v in document]
    return document


def cli_json(tool, path, tmp_path, *options):
    out = tmp_path / "cli.json"
    subprocess.run([tool, path, "--quiet", "--json", str(out), *options], check=True)
    return json.loads(out.read_text())


def test_arrays_in_and_out(elephant):
    vertices, faces = mcs.read_mesh(elephant)
    assert vertices.dtype == numpy.float64 and vertices.shape[1] == 3
    assert faces.dtype == numpy.int64 and faces.shape[1] == 3
    with open(elephant) as f:
        header = [l.split() for l in f if l.strip() and not l.startswith("#")][1]
    assert vertices.shape[0] == int(header[0]) and faces.shape[0] == int(header[1])

    s = mcs.skeletonize(vertices, faces)
    k = len(s.radii)
    assert k > 10 and s.node_count == k
    assert s.positions.shape == (k, 3) and s.positions.dtype == numpy.float64
    assert s.edges.shape[1] == 2 and s.edges.min() >= 0 and s.edges.max() < k
    assert (s.radii > 0).all()
    # every input vertex in exactly one node, and every node stands for some vertex
    assert s.node_of_vertex.shape == (len(vertices),)
    assert s.node_of_vertex.min() >= 0 and s.node_of_vertex.max() < k
    assert len(numpy.unique(s.node_of_vertex)) == k
    # the skeleton lies inside the shape's box, a tree of branches with the mesh's genus as cycles
    assert (s.positions >= vertices.min(axis=0)).all() and (s.positions <= vertices.max(axis=0)).all()
    assert s.cycles == s.tunnels == len(s.edges) - k + 1
    assert 0 <= s.root < k
    assert set(numpy.concatenate([b["nodes"] for b in s.branches])) == set(range(k))
    # the bone skeleton: a tree of joints with parents before children, every vertex on a bone
    parents = s.joint_parents
    assert parents[s.root_joint] == -1 and all(0 <= parents[j] < j for j in range(1, len(parents)))
    assert s.bone_of_vertex.min() >= 0 and s.bone_of_vertex.max() < len(parents)
    assert s.contracted_vertices.shape == vertices.shape


def test_the_same_document_as_the_tool(tool, elephant, tmp_path):
    cli = cli_json(tool, elephant, tmp_path)
    from_file = json.loads(mcs.skeletonize(elephant).to_json())
    assert without_times(from_file) == without_times(cli)
    # from arrays: the same skeleton; the document names no file
    vertices, faces = mcs.read_mesh(elephant)
    from_arrays = json.loads(mcs.skeletonize(vertices, faces).to_json())
    assert from_arrays["input"]["path"] == ""
    from_arrays["input"]["path"] = cli["input"]["path"]
    assert without_times(from_arrays) == without_times(cli)


def test_options_reach_the_pipeline_as_the_tools_do(tool, elephant, tmp_path):
    cli = cli_json(tool, elephant, tmp_path, "--node-spacing", "4", "--prune-branches", "5", "--bone-angle", "40",
                   "--wrap", "never")
    s = mcs.skeletonize(elephant, node_spacing=4, prune_branches=5, bone_angle=40, wrap="never")
    assert without_times(json.loads(s.to_json())) == without_times(cli)
    assert len(s.branches) <= 5
    # the defaults are the C++ defaults, by the JSON's names
    defaults = json.loads(mcs.skeletonize(elephant).to_json())["parameters"]
    for name, value in defaults["skeletonization"].items():
        assert mcs.OPTIONS[name] == value, name
    for name, value in defaults["input"].items():
        assert mcs.OPTIONS[name] == value, name


def test_bad_options():
    v, f = numpy.eye(3), numpy.array([[0, 1, 2]])
    with pytest.raises(TypeError, match="node_spacin"):
        mcs.skeletonize(v, f, node_spacin=2)
    for keywords, message in [({"contraction_strength": -1}, "contraction_strength"),
                              ({"node_spacing": float("nan")}, "node_spacing"),
                              ({"max_iterations": True}, "max_iterations"),
                              ({"prune": 1}, "prune"),
                              ({"wrap": "sometimes"}, "wrap"),
                              ({"prune_level": 1.5}, "prune_level"),
                              ({"bone_angle": 180}, "bone_angle")]:
        with pytest.raises(mcs.Error, match=message) as error:
            mcs.skeletonize(v, f, **keywords)
        assert error.value.kind == "invalid_parameter"


def test_a_root_that_is_no_node(ellipsoid_mesh):
    with pytest.raises(mcs.Error, match="is not a node") as error:
        mcs.skeletonize(*ellipsoid_mesh, root=100000)
    assert error.value.kind == "invalid_parameter"
    s = mcs.skeletonize(*ellipsoid_mesh, root=0)
    assert s.root == 0


def test_bad_input(ellipsoid_mesh, tmp_path):
    v, f = ellipsoid_mesh
    nan = v.copy()
    nan[5, 1] = numpy.nan
    with pytest.raises(mcs.Error) as error:
        mcs.skeletonize(nan, f)
    assert error.value.kind == "non_finite_point"
    with pytest.raises(mcs.Error, match="face 3 refers to vertex"):
        bad = f.copy()
        bad[3, 1] = len(v)
        mcs.skeletonize(v, bad)
    with pytest.raises(mcs.Error, match="refers to vertex -1"):
        bad = f.copy()
        bad[0, 0] = -1
        mcs.skeletonize(v, bad)
    with pytest.raises(ValueError, match="shape"):
        mcs.skeletonize(v[:, :2], f)
    with pytest.raises(ValueError, match="integer"):
        mcs.skeletonize(v, f.astype(float))
    with pytest.raises(mcs.Error) as error:
        mcs.skeletonize(v, f[10:], wrap="never")
    assert error.value.kind == "open_mesh"
    with pytest.raises(mcs.Error):
        mcs.skeletonize(numpy.zeros((0, 3)))
    with pytest.raises(mcs.Error, match="cannot open"):
        mcs.read_mesh(str(tmp_path / "missing.off"))
    garbage = tmp_path / "garbage.off"
    garbage.write_bytes(bytes(range(256)))
    with pytest.raises(mcs.Error):
        mcs.skeletonize(str(garbage))
    with pytest.raises(TypeError, match="faces must be None"):
        mcs.skeletonize(str(garbage), f)


def test_an_open_mesh_is_closed_and_every_vertex_mapped(ellipsoid_mesh):
    v, f = ellipsoid_mesh
    s = mcs.skeletonize(v, f[10:])
    assert json.loads(s.to_json())["input"]["route"] == "holes_filled"
    assert s.node_of_vertex.min() >= 0 and len(s.node_of_vertex) == len(v)


def test_a_point_cloud(ellipsoid_mesh):
    cloud, _ = (numpy.array(x, dtype=float) for x in __import__("make_meshes").ellipsoid(rings=24, segments=48))
    for faces in (None, numpy.zeros((0, 3), dtype=int)):
        s = mcs.skeletonize(cloud, faces)
        document = json.loads(s.to_json())
        assert document["input"]["route"] == "wrapped" and document["input"]["faces"] == 0
        assert len(s.node_of_vertex) == len(cloud) and s.node_of_vertex.min() >= 0
        # an ellipsoid 6 long: one path along x, no cycle
        assert s.cycles == 0 and len(s.edges) == len(s.radii) - 1
        assert numpy.ptp(s.positions[:, 0]) > 3 and numpy.abs(s.positions[:, 1:]).max() < 0.3


def test_the_writers_write_what_the_tool_writes(tool, elephant, tmp_path):
    outputs = {"obj": ".obj", "polylines": ".txt", "correspondence": ".csv", "contracted": ".off",
               "closed-mesh": ".closed.off", "swc": ".swc", "bvh": ".bvh", "svg": ".svg", "gltf": ".glb"}
    command = [tool, elephant, "--quiet", "--prune"]
    for name, ext in outputs.items():
        command += ["--" + name, str(tmp_path / ("cli" + ext))]
    subprocess.run(command, check=True)
    s = mcs.skeletonize(elephant, prune=True)
    for name, ext in outputs.items():
        getattr(s, "write_" + name.replace("-", "_"))(str(tmp_path / ("py" + ext)))
        assert (tmp_path / ("py" + ext)).read_bytes() == (tmp_path / ("cli" + ext)).read_bytes(), name
    s.write_json(str(tmp_path / "py.json"))
    assert json.loads((tmp_path / "py.json").read_text())["pruning"]["applied"] is True


def test_nothing_a_user_gave_is_overwritten(ellipsoid_mesh, tmp_path):
    path = write_off(tmp_path / "e.off", *ellipsoid_mesh)
    before = open(path, "rb").read()
    s = mcs.skeletonize(path)
    with pytest.raises(mcs.Error, match="refusing to overwrite"):
        s.write_obj(path)
    assert open(path, "rb").read() == before
    with pytest.raises(OSError):
        s.write_obj(str(tmp_path / "no_such_folder" / "s.obj"))


def test_threads_run_at_once_and_agree(ellipsoid_mesh):
    # the GIL is released while the pipeline runs: threads are safe and give the sequential result
    expected = mcs.skeletonize(*ellipsoid_mesh).positions
    results = [None] * 3

    def work(i):
        results[i] = mcs.skeletonize(*ellipsoid_mesh).positions

    threads = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert numpy.array_equal(r, expected)


def test_a_signal_interrupts_the_run(tmp_path):
    # Ctrl-C in a notebook: the handler's exception ends the call between the pipeline's steps,
    # long before the run would have finished
    import signal
    import time
    path = os.path.join(os.environ["MCS_MESH_DIR"], "armadillo.off")
    vertices, faces = mcs.read_mesh(path)
    start = time.monotonic()
    mcs.skeletonize(vertices, faces)
    whole = time.monotonic() - start

    class Interrupted(Exception):
        pass

    def handler(signum, frame):
        raise Interrupted()

    previous = signal.signal(signal.SIGALRM, handler)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.02)
        start = time.monotonic()
        with pytest.raises(Interrupted):
            mcs.skeletonize(vertices, faces)
        assert time.monotonic() - start < 0.5 * whole
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    # and the module works on afterwards
    assert len(mcs.skeletonize(vertices, faces).radii) > 10


def test_the_examples_run(elephant, tmp_path):
    here = os.path.join(os.path.dirname(__file__), "..", "examples")
    for example in sorted(os.listdir(here)):
        if example.endswith(".py"):
            done = subprocess.run(["/usr/bin/python3", os.path.join(here, example), elephant, str(tmp_path)],
                                  capture_output=True, text=True, env=dict(os.environ))
            assert done.returncode == 0, example + ": " + done.stderr

"""batch(): many files on a local Dask cluster of 2 workers, with a corrupt file and an input that
crashes the process it runs in."""

import csv
import json
import os
import stat

import numpy
import pytest

import mesh_contraction_skeletonization as mcs
from conftest import make_meshes, write_off


def folder_of_meshes(root):
    """Three ellipsoids (one in a subfolder), a corrupt file, one that crashes the process it runs
    in and one that kills the Dask worker itself."""
    os.makedirs(root / "sub")
    v, f = make_meshes.ellipsoid()
    write_off(root / "a.off", v, f)
    write_off(root / "sub" / "b.off", [(2 * x, y, z) for x, y, z in v], f)
    write_off(root / "crash_me.off", v, f)
    write_off(root / "kill_worker.off", v, f)
    make_meshes.obj(str(root / "c.obj"), v, f)
    (root / "corrupt.off").write_text("OFF\n4 4 0\n0 0 0\n1 0\n")
    (root / "notes.txt").write_text("not an input\n")


def crashing_python(folder):
    """An interpreter that dies by SIGSEGV on inputs named crash_*, as a bug in native code would,
    and that kills its parent, the Dask worker, on inputs named kill_worker* (as the memory killer
    might)."""
    path = folder / "python_that_crashes"
    path.write_text('#!/bin/sh\ncase "$*" in *crash_*) kill -SEGV $$ ;; *kill_worker*) kill -KILL $PPID $$ ;; esac\n'
                    'exec /usr/bin/python3 "$@"\n')
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


def summary(out):
    with open(out / "summary.csv", newline="") as f:
        return {os.path.basename(r["file"]): r for r in csv.DictReader(f)}


@pytest.fixture(scope="module")
def cluster():
    from dask.distributed import Client, LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c, \
            Client(c) as client:
        yield client


def test_batch_on_dask_records_failures_and_does_the_rest(cluster, tmp_path):
    inputs, out = tmp_path / "in", tmp_path / "out"
    folder_of_meshes(inputs)
    python = crashing_python(tmp_path)
    rows = mcs.batch(str(inputs), str(out), client=cluster, formats=("json", "swc"), python=python, retries=1,
                     progress=False, prune=True)
    status = {os.path.basename(r["file"]): r["status"] for r in rows}
    assert status == {"a.off": "ok", "b.off": "ok", "c.obj": "ok", "corrupt.off": "error", "crash_me.off": "crashed",
                      "kill_worker.off": "crashed"}
    table = summary(out)
    assert {k: r["status"] for k, r in table.items()} == status
    assert "signal 11" in table["crash_me.off"]["error"]
    assert "corrupt.off" in table["corrupt.off"]["error"]
    assert "KilledWorker" in table["kill_worker.off"]["error"] or "worker" in table["kill_worker.off"]["error"]
    # the outputs, the subfolder kept, the options applied
    for name in ("a", "sub/b", "c"):
        document = json.loads((out / (name + ".json")).read_text())
        assert document["pruning"]["applied"] is True
        assert int(table[os.path.basename(document["input"]["path"])]["nodes"]) == len(document["skeleton"]["nodes"])
        assert (out / (name + ".swc")).read_text().count("\n") > 5
    assert not (out / "corrupt.json").exists() and not (out / "crash_me.json").exists()

    # a rerun runs only what failed, and keeps the rows of what was done
    done_before = {n: os.stat(out / (n + ".json")).st_mtime_ns for n in ("a", "sub/b", "c")}
    rows = mcs.batch(str(inputs), str(out), client=cluster, formats=("json", "swc"), python="/usr/bin/python3",
                     progress=False, prune=True)
    assert {n: os.stat(out / (n + ".json")).st_mtime_ns for n in done_before} == done_before
    again = summary(out)
    assert again["a.off"] == table["a.off"] and again["crash_me.off"]["status"] == "ok"
    assert again["corrupt.off"]["status"] == "error" and again["kill_worker.off"]["status"] == "ok"
    assert len(rows) == 6


def test_batch_without_shared_storage_sends_inputs_and_outputs(cluster, tmp_path):
    v, f = make_meshes.ellipsoid()
    paths = [write_off(tmp_path / ("m%d.off" % i), v, f) for i in range(2)]
    rows = mcs.batch(paths, str(tmp_path / "out"), client=cluster, formats=("obj",), shared_storage=False,
                     progress=False)
    assert [r["status"] for r in rows] == ["ok", "ok"]
    expected = mcs.skeletonize(paths[0])
    expected.write_obj(str(tmp_path / "expected.obj"))
    # the OBJ's header names the input, which the task saw under another name
    body = lambda p: [l for l in open(p) if not l.startswith("#")]
    assert body(tmp_path / "out" / "m0.obj") == body(tmp_path / "expected.obj")


def test_outputs_inside_the_input_folder_are_no_inputs(cluster, tmp_path):
    v, f = make_meshes.ellipsoid()
    write_off(tmp_path / "a.off", v, f)
    for _ in range(2):  # the second run must not take out/a.contracted.off for an input
        rows = mcs.batch(str(tmp_path), str(tmp_path / "out"), client=cluster, formats=("contracted",),
                         progress=False)
        assert [os.path.basename(r["file"]) for r in rows] == ["a.off"] and rows[0]["status"] == "ok"


def test_a_hanging_input_is_killed_after_the_timeout(cluster, tmp_path):
    v, f = make_meshes.ellipsoid()
    fine = write_off(tmp_path / "fine.off", v, f)
    os.mkfifo(tmp_path / "hang.off")  # no writer: reading it blocks forever
    rows = mcs.batch([fine, str(tmp_path / "hang.off")], str(tmp_path / "out"), client=cluster, timeout=3,
                     progress=False)
    assert [r["status"] for r in rows] == ["ok", "timeout"]
    assert "timed out after 3 s" in rows[1]["error"]


def test_batch_usage_errors(tmp_path):
    v, f = make_meshes.ellipsoid()
    a = write_off(tmp_path / "a.off", v, f)
    os.makedirs(tmp_path / "x")
    b = write_off(tmp_path / "x" / "a.off", v, f)
    with pytest.raises(ValueError, match="both be written"):
        mcs.batch([a, b], str(tmp_path / "out"))
    with pytest.raises(ValueError, match="formats"):
        mcs.batch([a], str(tmp_path / "out"), formats=("png",))
    with pytest.raises(TypeError, match="node_spacin"):
        mcs.batch([a], str(tmp_path / "out"), node_spacin=3)
    os.makedirs(tmp_path / "empty")
    with pytest.raises(ValueError, match="no input"):
        mcs.batch(str(tmp_path / "empty"), str(tmp_path / "out"))

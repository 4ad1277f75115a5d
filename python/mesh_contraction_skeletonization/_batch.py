"""Many meshes on many machines: one Dask task per mesh, each run in a process of its own.

    import mesh_contraction_skeletonization as mcs
    rows = mcs.batch("meshes/", "skeletons/", formats=("json", "swc"), prune=True)
    rows = mcs.batch(paths, "skeletons/", client="tcp://scheduler:8786")

A task starts `python3 -m mesh_contraction_skeletonization` on its mesh (__main__.py), so that a
crash (a signal, the memory killer) loses that mesh, not the Dask worker and the meshes queued on
it. A crashed task is retried (`retries`), then recorded; an input the pipeline cannot process is
recorded at once. The summary is the tool's --batch summary: OUT/summary.csv with the columns
file, status (ok, error, crashed, timeout), seconds, nodes, error, rewritten atomically after every
mesh. A rerun skips every input whose outputs all exist (each is written atomically, so an
existing one is complete) and keeps its row if it said ok.
"""

import csv
import io
import json
import os
import subprocess
import sys
import tempfile
import time
import uuid

#: The output formats and the extension each adds to the output name (as the tool's --batch).
FORMATS = {
    "json": ".json", "obj": ".obj", "polylines": ".polylines.txt", "correspondence": ".csv",
    "contracted": ".contracted.off", "svg": ".svg", "closed_mesh": ".closed.off", "swc": ".swc",
    "bvh": ".bvh", "gltf": ".glb",
}
#: The input files a folder is searched for.
EXTENSIONS = (".off", ".obj", ".ply", ".stl", ".xyz")
SUMMARY_COLUMNS = ("file", "status", "seconds", "nodes", "error")


class WorkerCrash(RuntimeError):
    """The process of one mesh died by a signal (raised in the task, so that Dask retries it)."""


def inputs_and_names(paths, out_dir=None):
    """[(input path, output name)]: a folder's files (recursively, names relative to it without
    the extension, leaving out `out_dir` if it lies inside), a list file's lines (names: the stems),
    or an iterable of paths (the stems). Two inputs with one output name are an error."""
    if isinstance(paths, (str, os.PathLike)):
        paths = os.fspath(paths)
        if os.path.isdir(paths):
            found = []
            skip = os.path.abspath(out_dir) if out_dir else None
            for folder, subfolders, files in os.walk(paths):
                subfolders[:] = [d for d in subfolders if os.path.abspath(os.path.join(folder, d)) != skip]
                for f in files:
                    full = os.path.join(folder, f)
                    if os.path.splitext(f)[1].lower() in EXTENSIONS and os.path.isfile(full):
                        found.append((full, os.path.splitext(os.path.relpath(full, paths))[0]))
            pairs = sorted(found)
        else:
            with open(paths) as listing:
                lines = [l.strip() for l in listing]
            here = os.path.dirname(os.path.abspath(paths))
            pairs = [(os.path.join(here, l), os.path.splitext(os.path.basename(l))[0])
                     for l in lines if l and not l.startswith("#")]
    else:
        pairs = [(os.fspath(p), os.path.splitext(os.path.basename(os.fspath(p)))[0]) for p in paths]
    if not pairs:
        raise ValueError("no input: %r holds no mesh or point cloud file" % (paths,))
    first = {}
    for path, name in pairs:
        if name in first:
            raise ValueError("%s and %s would both be written as %s" % (first[name], path, name))
        first[name] = path
    return pairs


def run_one(path, base, formats, options, timeout=None, python=None, data=None):
    """One mesh in a process of its own: the summary row. `data`: the input file's bytes, when the
    workers do not see the client's files (then the outputs come back in row['outputs'])."""
    python = python or sys.executable
    with tempfile.TemporaryDirectory(prefix="mcs-task-") as scratch:
        source, target = path, base
        if data is not None:
            source = os.path.join(scratch, "input" + os.path.splitext(path)[1])
            with open(source, "wb") as f:
                f.write(data)
            target = os.path.join(scratch, "output")
        command = [python, "-m", "mesh_contraction_skeletonization", source, target, ",".join(formats),
                   json.dumps(options)]
        start = time.monotonic()
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return dict(file=path, status="timeout", seconds="%.2f" % (time.monotonic() - start), nodes="",
                        error="timed out after %g s" % timeout)
        seconds = "%.2f" % (time.monotonic() - start)
        if done.returncode < 0:
            raise WorkerCrash("%s: the process was killed by signal %d" % (path, -done.returncode))
        if done.returncode != 0:
            lines = [l for l in done.stderr.splitlines() if l.strip()]
            return dict(file=path, status="error", seconds=seconds, nodes="",
                        error=lines[-1] if lines else "exit status %d" % done.returncode)
        row = dict(file=path, status="ok", seconds=seconds, nodes=json.loads(done.stdout.splitlines()[-1])["nodes"],
                   error="")
        if data is not None:
            row["outputs"] = {}
            for f in formats:
                with open(target + FORMATS[f], "rb") as out:
                    row["outputs"][f] = out.read()
        return row


def _write_atomically(path, data):
    temporary = os.path.join(os.path.dirname(path) or ".", ".%s.tmp-%d" % (os.path.basename(path), os.getpid()))
    with open(temporary, "wb") as f:
        f.write(data)
    os.replace(temporary, path)


def _write_summary(path, rows):
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=SUMMARY_COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    _write_atomically(path, text.getvalue().encode())


def _previous_rows(path):
    try:
        with open(path, newline="") as f:
            return {row["file"]: row for row in csv.DictReader(f)}
    except (OSError, KeyError, csv.Error):
        return {}


def batch(paths, out_dir, client=None, formats=("json",), retries=1, timeout=None, python=None,
          shared_storage=True, progress=True, **options):
    """Skeletonizes every input of `paths` into `out_dir`, one Dask task per mesh.

    paths: a folder (its mesh and point-cloud files, recursively; outputs keep the subfolders), a
        text file listing one path per line, or an iterable of paths.
    client: a dask.distributed Client, a scheduler address ("tcp://host:8786"), or None for a local
        cluster of one single-threaded worker process per core, started and closed here.
    formats: the outputs per mesh (FORMATS). retries: how often a crashed task is run again.
    timeout: seconds after which one mesh's process is killed (recorded as a timeout), or None.
    python: the interpreter that runs each mesh (default: the worker's own).
    shared_storage: whether the workers see the inputs and out_dir at the same paths as this
        process (a shared file system); if False, each task gets its input's bytes and sends the
        outputs back, and this process writes them.
    options: skeletonize()'s keywords, for every mesh.
    Returns the summary rows (dicts with the columns of summary.csv), in input order.
    """
    from . import OPTIONS
    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise TypeError("batch() got unexpected keyword argument(s) %s" % ", ".join(map(repr, unknown)))
    formats = tuple(f.replace("-", "_") for f in formats)  # the tool's names (closed-mesh) too
    if not formats or any(f not in FORMATS for f in formats):
        raise ValueError("formats must be some of %s, got %r" % (", ".join(FORMATS), formats))
    out_dir = os.path.abspath(os.fspath(out_dir))
    pairs = inputs_and_names(paths, out_dir)
    os.makedirs(out_dir, exist_ok=True)
    summary = os.path.join(out_dir, "summary.csv")
    previous = _previous_rows(summary)

    rows, todo = {}, []
    for path, name in pairs:
        base = os.path.join(out_dir, name)
        if all(os.path.exists(base + FORMATS[f]) for f in formats):
            # a row of a failure whose outputs appeared since (written by hand, or by a process that
            # outlived its task) no longer says what is there
            row = previous.get(path)
            rows[path] = row if row and row["status"] == "ok" else dict(file=path, status="ok", seconds="", nodes="",
                                                                        error="")
        else:
            os.makedirs(os.path.dirname(base), exist_ok=True)
            todo.append((path, base))

    from dask.distributed import Client, LocalCluster, as_completed
    own_cluster = None
    if client is None:
        own_cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        client = Client(own_cluster)
    elif isinstance(client, str):
        client = Client(client)
    try:
        futures = {}
        for path, base in todo:
            data = None
            if not shared_storage:
                with open(path, "rb") as f:
                    data = f.read()
            future = client.submit(run_one, path, base, formats, options, timeout, python, data,
                                   key="mcs-%s-%s" % (os.path.basename(path), uuid.uuid4().hex), retries=retries,
                                   pure=False)
            futures[future] = (path, base)
        done = failed = 0
        for future in as_completed(futures):
            path, base = futures[future]
            if future.status == "error":
                row = dict(file=path, status="crashed", seconds="", nodes="", error=str(future.exception()))
            else:
                row = future.result()
                for f, data in row.pop("outputs", {}).items():
                    _write_atomically(base + FORMATS[f], data)
            rows[path] = row
            done += 1
            failed += row["status"] != "ok"
            _write_summary(summary, [rows[p] for p, _ in pairs if p in rows])
            if progress:
                sys.stderr.write("mesh_contraction_skeletonization: batch %d of %d done, %d failed\n"
                                 % (done, len(todo), failed))
    finally:
        if own_cluster is not None:
            client.close()
            own_cluster.close()
    ordered = [rows[p] for p, _ in pairs]
    _write_summary(summary, ordered)
    return ordered

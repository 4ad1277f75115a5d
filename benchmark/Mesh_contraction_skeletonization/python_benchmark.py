#!/usr/bin/python3
# Python benchmark (issue 44, "a Python module, and batches on Dask"): what the Python module costs
# on top of the C++ pipeline, and how fast batches of meshes go.
#
# 1. Overhead of a call, on CGAL's armadillo (26,002 vertices) and elephant (2,775):
#    C++     the command-line tool, `skeletonize MESH --json OUT --quiet`: its JSON's total_seconds (the
#            pipeline in its process, from before reading the file to the JSON) and the wall time of
#            its process (with exec and dynamic loading)
#    Python  in this process, after one warm-up call: the wall time of mcs.read_mesh(MESH) +
#            mcs.skeletonize(vertices, faces) + every array property (positions, radii, edges,
#            node_of_vertex, bone_of_vertex) + to_json(); and the pipeline alone (to_json()'s
#            total_seconds)
#    5 runs each, C++ and Python alternated (the machine may be shared), medians. Overhead = (Python
#    wall - C++ total_seconds) / C++ total_seconds; the target (below 5%) is judged on it, the same
#    work on both sides. Beside it the same against the tool's process wall time.
# 2. Batch throughput on a corpus of 100 meshes (made here under --work, never into git): copies of 6
#    of CGAL's small closed meshes, each rotated by a random rotation and scaled by a random factor in
#    [0.1, 10] (seeded: the same files every time), written as OFF with 17 digits. Timed, in 3 rounds
#    (each kind once per round, medians; a fresh output folder each time, so nothing is skipped):
#    the tool's batch mode (`skeletonize --batch CORPUS --out-dir OUT -j N --quiet`, N = 1, 2; skipped
#    with a note when the tool has no --batch), mcs.batch(CORPUS, OUT, client=...) on a
#    dask.distributed LocalCluster of 1 and 2 single-threaded worker processes (its start not timed),
#    the process of an mcs.batch() task (`python3 -m mesh_contraction_skeletonization`) for each mesh
#    one after another without Dask, and as the reference the 100 meshes one after another in this
#    process (mcs.skeletonize(path) and write_json(), the outputs of a batch). Reported: meshes/s,
#    the speed-up of 2 workers over 1 (target of the issue: near-linear on 2 cores), and the cost of
#    a process per mesh ((1 worker - in this process) / 100).
#
# usage: python_benchmark.py [--build build] [--work BUILD/python_benchmark] [--runs 5] [--rounds 3]
#                            [--reuse] [--report-only] [--output RESULTS.md]
#   --build        the build folder: its bin/skeletonize, data/meshes and python/ (the module)
#   --reuse        use the corpus of an earlier run (WORK/corpus) if it is complete
#   --report-only  run nothing: the section from the last run's results (WORK/results.json)
# Prints the Markdown section on stdout; with --output FILE, also writes it into FILE between the
# markers <!-- python begin --> and <!-- python end --> (replacing what is there, or appended at the
# end). The code measured is named by the commit of the source tree the build folder was configured
# from (and its folders with uncommitted changes); MCS_BENCHMARK_CODE_LABEL names it instead.
import argparse
import collections
import csv
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import textwrap
import time
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from benchmark_common import code_label, load_average, machine, print_section, random_rotation, read_off, table, utc, write_off  # noqa: E402
TITLE = "## Python module: the overhead of a call, and batch throughput"
BEGIN = "<!-- python begin -->"
END = "<!-- python end -->"

CALL_MESHES = ["armadillo", "elephant"]
CORPUS_MESHES = ["elephant", "cow", "dino", "homer", "bull", "camel"]   # 2,775 to 9,770 vertices
CORPUS_SIZE = 100
TARGET = 5.0   # %, the overhead of a call


def source_of(build):
    """The source tree that the build folder was configured from (the code measured), or this one."""
    try:
        for line in open(os.path.join(build, "CMakeCache.txt")):
            if line.startswith("CMAKE_HOME_DIRECTORY:"):
                return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return ROOT


# === 1. The overhead of a call.
def run_cpp(tool, mesh, out):
    """One run of the tool: (total_seconds of its JSON, wall seconds, CPU seconds of its process)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([tool, mesh, "--json", out, "--quiet"], check=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    return dict(total=json.load(open(out))["total_seconds"], wall=wall, cpu=cpu)


def run_python(mcs, mesh):
    """One Python call: wall seconds of the whole and of its parts, CPU seconds of this process over
    the whole, and the pipeline's own total_seconds."""
    cpu, t0 = time.process_time(), time.perf_counter()
    vertices, faces = mcs.read_mesh(mesh)
    t1 = time.perf_counter()
    result = mcs.skeletonize(vertices, faces)
    t2 = time.perf_counter()
    arrays = (result.positions, result.radii, result.edges, result.node_of_vertex, result.bone_of_vertex)
    document = result.to_json()
    t3 = time.perf_counter()
    cpu = time.process_time() - cpu
    assert all(len(a) for a in arrays)
    return dict(wall=t3 - t0, read=t1 - t0, skeletonize=t2 - t1, fetch=t3 - t2, cpu=cpu,
                pipeline=json.loads(document)["total_seconds"])


def measure_calls(mcs, tool, data, work, runs):
    out = []
    for name in CALL_MESHES:
        mesh = os.path.join(data, "meshes", name + ".off")
        json_out = os.path.join(work, name + ".json")
        run_cpp(tool, mesh, json_out)   # warm-up: the file in the page cache, the module's first call
        run_python(mcs, mesh)
        cpp, py = [], []
        for k in range(runs):
            cpp.append(run_cpp(tool, mesh, json_out))
            py.append(run_python(mcs, mesh))
            print("   %s run %d: C++ %.3f s (process %.3f s), Python %.3f s"
                  % (name, k + 1, cpp[-1]["total"], cpp[-1]["wall"], py[-1]["wall"]), file=sys.stderr)
        out.append(dict(mesh=name, vertices=json.load(open(json_out))["input"]["vertices"], cpp=cpp, python=py))
    return out


# === 2. Batch throughput.
def make_corpus(data, folder, reuse):
    """The 100 meshes (rebuilt unless --reuse finds them all); returns the manifest."""
    manifest_path = os.path.join(folder, "manifest.json")
    if reuse and os.path.exists(manifest_path):
        manifest = json.load(open(manifest_path))
        if all(os.path.exists(os.path.join(folder, m["file"])) for m in manifest):
            return manifest
    if os.path.exists(folder):
        shutil.rmtree(folder)
    os.makedirs(folder)
    base = {name: read_off(os.path.join(data, "meshes", name + ".off")) for name in CORPUS_MESHES}
    manifest = []
    for i in range(CORPUS_SIZE):
        name = CORPUS_MESHES[i % len(CORPUS_MESHES)]
        rng = np.random.default_rng([44, i])
        R, scale = random_rotation(rng), 10 ** rng.uniform(-1, 1)
        V, F = base[name]
        entry = dict(file="%03d_%s.off" % (i, name), mesh=name, vertices=len(V), scale=scale)
        write_off(os.path.join(folder, entry["file"]), scale * V @ R.T, F)
        manifest.append(entry)
    json.dump(manifest, open(manifest_path, "w"), indent=1)
    return manifest


def tally(rows):
    """(meshes done, ["FILE: STATUS: ERROR"] of the others) of summary rows."""
    failed = ["%s: %s: %s" % (os.path.basename(r["file"]), r["status"], r["error"]) for r in rows if r["status"] != "ok"]
    return len(rows) - len(failed), failed


def batch_tool(tool, corpus, out, jobs):
    start = time.perf_counter()
    done = subprocess.run([tool, "--batch", corpus, "--out-dir", out, "-j", str(jobs), "--quiet"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.perf_counter() - start
    summary = os.path.join(out, "summary.csv")
    if not os.path.exists(summary):   # exit status 3 (an input failed) still writes it; 1 and 2 may not
        return (0, ["%s: exit status %d: %s" % (os.path.basename(tool), done.returncode,
                                                (done.stderr.strip().splitlines() or [""])[-1])]), seconds
    with open(summary, newline="") as f:
        return tally(list(csv.DictReader(f))), seconds


def batch_dask(mcs, corpus, out, workers, start_seconds):
    from dask.distributed import Client, LocalCluster
    start = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        client.wait_for_workers(workers)
        start_seconds.append(time.perf_counter() - start)
        start = time.perf_counter()
        rows = mcs.batch(corpus, out, client=client, progress=False)
        return tally(rows), time.perf_counter() - start


def sequential(mcs, corpus, out, processes):
    """The meshes one after another, in this process or (processes) each in the process that a task
    of mcs.batch() starts (`python3 -m mesh_contraction_skeletonization`), without Dask."""
    from mesh_contraction_skeletonization._batch import run_one
    start = time.perf_counter()
    os.makedirs(out)
    rows = []
    for f in sorted(os.listdir(corpus)):
        if not f.endswith(".off"):
            continue
        path, base = os.path.join(corpus, f), os.path.join(out, f[:-4])
        if processes:
            rows.append(run_one(path, base, ("json",), {}))
            continue
        try:
            mcs.skeletonize(path).write_json(base + ".json")
            rows.append(dict(file=f, status="ok"))
        except mcs.Error as e:
            rows.append(dict(file=f, status="error", error=str(e)))
    return tally(rows), time.perf_counter() - start


def busy_seconds():
    """CPU seconds that the machine has been busy (all its cores, all processes; /proc/stat)."""
    ticks = [int(x) for x in open("/proc/stat").readline().split()[1:9]]
    return (sum(ticks) - ticks[3] - ticks[4]) / os.sysconf("SC_CLK_TCK")   # less idle and iowait


def own_seconds():
    """CPU seconds of this process and of its children that have ended."""
    me, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


def measure_batches(mcs, tool, corpus, work, rounds, notes):
    """{"times": {kind: [{seconds, ok, failed, others}] per round}, "cluster_start": {kind: [seconds]}}; kinds:
    "sequential", "processes", "tool N", "dask N" (N = 1, 2), each once per round."""
    kinds = ["sequential", "processes"]
    if "--batch" in subprocess.run([tool, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   text=True).stdout:
        kinds += ["tool 1", "tool 2"]
    else:
        notes.append("`bin/skeletonize` of the build folder has no `--batch` yet: the rows of the tool's "
                     "batch mode are not measured")
    try:
        import dask.distributed  # noqa: F401
        kinds += ["dask 1", "dask 2"]
    except ImportError:
        notes.append("dask.distributed is not installed (Debian: python3-distributed): the rows of "
                     "mcs.batch() are not measured")
    times = {k: [] for k in kinds}
    cluster_start = {k: [] for k in kinds if k.startswith("dask")}
    out = os.path.join(work, "out")
    for r in range(rounds):
        for kind in kinds:
            if os.path.exists(out):
                shutil.rmtree(out)
            busy, own, start = busy_seconds(), own_seconds(), time.perf_counter()
            if kind in ("sequential", "processes"):
                (ok, failed), seconds = sequential(mcs, corpus, out, kind == "processes")
            elif kind.startswith("tool"):
                (ok, failed), seconds = batch_tool(tool, corpus, out, int(kind[-1]))
            else:
                (ok, failed), seconds = batch_dask(mcs, corpus, out, int(kind[-1]), cluster_start[kind])
            others = (busy_seconds() - busy - own_seconds() + own) / (time.perf_counter() - start)
            times[kind].append(dict(seconds=seconds, ok=ok, failed=failed, others=others))
            print("   round %d, %s: %.1f s, %d ok%s" % (r + 1, kind, seconds, ok, "".join("\n     " + f for f in failed)),
                  file=sys.stderr)
    return dict(times=times, cluster_start=cluster_start)


# === Report.
def paragraph(text):
    """text wrapped at 100 columns, no line starting as a Markdown list item would ("- ", "+ ", "1. ")."""
    lines = []
    for line in textwrap.wrap(" ".join(text.split()), 100, break_long_words=False, break_on_hyphens=False):
        if lines and re.match(r"([-+*]|\d+[.)])\s", line):
            lines[-1] += " " + line
        else:
            lines.append(line)
    return "\n".join(lines)


def report(state):
    med = lambda runs, key: statistics.median(r[key] for r in runs)
    percent = lambda a, b: "%+.1f%%" % (100 * (a - b) / b)
    corpus = state["corpus"]
    vertices = [m["vertices"] for m in corpus]
    out = [TITLE, "", paragraph("""`python_benchmark.py` (run by `run_benchmarks.sh`; `--python-only` for this
section alone) measures what the Python module `mesh_contraction_skeletonization` (`mcs`, built for
Debian's Python in the build folder) adds to the C++ pipeline of the command-line tool, and the
throughput of batches of meshes."""), "", "- Machine: " + machine(), "", "Measured " + state["stamp"] + ".", ""]
    for note in state["notes"]:
        out += [paragraph("Note: " + note + "."), ""]

    out += ["### The overhead of a call", "", paragraph("""Definitions (seconds: the median of %d runs each,
after one warm-up run of each, the C++ and the Python runs alternated; the tool's pipeline runs in
a fresh process each time, the Python call in a process that has run it before): **C++ pipeline**: the
command-line tool's own `total_seconds` (`skeletonize MESH --json OUT --quiet`: the pipeline in its
process, from before reading the file to the JSON). **C++ process**: the wall time of that process
(with exec and dynamic loading). **Python call**: the wall time, in one Python process, of
`mcs.read_mesh(MESH)`, `mcs.skeletonize(vertices, faces)`, every array property (`positions`,
`radii`, `edges`, `node_of_vertex`, `bone_of_vertex`) and `to_json()`; **read / skeletonize / arrays
and JSON**: its three parts. **Python pipeline**: the `total_seconds` of that `to_json()` (the
pipeline alone, the mesh in memory). **CPU (s)**: user and system time of the tool's process, and
of the Python process during the call. **overhead**: (Python call - C++ pipeline) / C++ pipeline,
on which the target (below %g%%) is judged: the same work on both sides. **vs process**: (Python
call - C++ process) / C++ process. **CPU overhead**: (Python CPU - C++ CPU) / C++ CPU, less
sensitive to other load on the machine (the tool's CPU time includes its exec and loading).
**outside the pipeline**: (Python call - Python pipeline) / Python pipeline, what the module adds
to the pipeline it runs (reading, the arrays, the JSON, the binding), whatever the state of the
process."""
                                                               % (state["runs"], TARGET)), ""]
    rows = []
    for m in state["calls"]:
        cpp, py = m["cpp"], m["python"]
        total, wall, call = med(cpp, "total"), med(cpp, "wall"), med(py, "wall")
        rows.append([m["mesh"], str(m["vertices"]), "%.3f" % total, "%.3f" % wall, "%.3f" % call,
                     "%.3f / %.3f / %.3f" % (med(py, "read"), med(py, "skeletonize"), med(py, "fetch")),
                     "%.3f" % med(py, "pipeline"), "%.2f / %.2f" % (med(cpp, "cpu"), med(py, "cpu")),
                     percent(call, total) + ("" if 100 * (call - total) / total < TARGET else " (misses)"),
                     percent(call, wall), percent(med(py, "cpu"), med(cpp, "cpu")),
                     percent(call, med(py, "pipeline"))])
    out += table(["mesh", "vertices", "C++ pipeline (s)", "C++ process (s)", "Python call (s)",
                  "read / skeletonize / arrays and JSON (s)", "Python pipeline (s)", "CPU C++ / Python (s)",
                  "overhead", "vs process", "CPU overhead", "outside the pipeline"], rows) + [""]

    counts = collections.Counter(c["mesh"] for c in corpus)
    size = {c["mesh"]: c["vertices"] for c in corpus}
    n = len(corpus)
    out += ["### Batch throughput over %d meshes" % n, "", paragraph("""Definitions: the corpus: %s, each
rotated by a random rotation and scaled by a random factor in [0.1, 10] (seeded), written as OFF
with 17 digits; %d to %d vertices a mesh, %d in all. Each kind of run once per round, %d rounds,
a fresh output folder each time, the JSON of every mesh written; **seconds**: the median over the
rounds of the wall time of the whole batch. **tool -j N**: the command-line tool's batch mode
(`skeletonize --batch CORPUS --out-dir OUT -j N --quiet`, a process of the tool per mesh).
**mcs.batch, N workers**: `mcs.batch(CORPUS, OUT, client=client)` on a `dask.distributed`
`LocalCluster(n_workers=N, threads_per_worker=1, processes=True)` started beforehand (its start is
not in the seconds: **cluster start (s)**), a Python process per mesh (`python3 -m
mesh_contraction_skeletonization`). **in-process, one after another**: `mcs.skeletonize(path)`
and `write_json()` on each mesh in the benchmark's own process. **a process per mesh, one after
another**: what a task of `mcs.batch` runs (`python3 -m mesh_contraction_skeletonization MESH OUT
json`, from `subprocess`), for each mesh from the benchmark's process, without Dask. **ok**: the meshes skeletonized
(the fewest over the rounds; the failures are listed under the table). **meshes/s**: the meshes
over the seconds. **speed-up**: the seconds with one worker over those with two (2 is linear on
this machine's 2 cores). **per-mesh overhead (ms)**: (seconds with one worker or one
process at a time - seconds in-process) / %d, what a process per mesh costs (with Dask's scheduling
in the rows of `mcs.batch`). **others (cores)**: the median over the rounds of the CPU time that
the machine's other processes used during the run (the busy time of /proc/stat minus that of the
benchmark's process and its children), over the run's wall time: 0 on an idle machine, 1 when one
of the 2 cores was busy with other work.""" % (
        ", ".join("%s (%d vertices, %d copies)" % (m, size[m], counts[m]) for m in counts),
        min(vertices), max(vertices), sum(vertices), state["rounds"], n)), ""]
    times, start = state["batch"]["times"], state["batch"]["cluster_start"]
    names = {"sequential": "in-process, one after another", "processes": "a process per mesh, one after another",
             "tool 1": "tool -j 1", "tool 2": "tool -j 2", "dask 1": "mcs.batch, 1 worker",
             "dask 2": "mcs.batch, 2 workers"}
    reference = med(times["sequential"], "seconds")
    rows, failures = [], []
    for kind in names:
        if kind not in times:
            rows.append([names[kind], "not measured"] + ["-"] * 6)
            continue
        seconds = med(times[kind], "seconds")
        speedup = "%.2f" % (med(times[kind[:-1] + "1"], "seconds") / seconds) if kind.endswith("2") else "-"
        overhead = "%.0f" % (1000 * (seconds - reference) / n) if kind in ("processes", "tool 1", "dask 1") else "-"
        rows.append([names[kind], "%.1f" % seconds, str(min(r["ok"] for r in times[kind])), "%.1f" % (n / seconds),
                     speedup, overhead, "%.1f" % statistics.median(start[kind]) if kind in start else "-",
                     "%.2f" % max(0.0, med(times[kind], "others"))])
        failures += ["- %s, round %d: %s" % (names[kind], k + 1, f)
                     for k, r in enumerate(times[kind]) for f in r["failed"]]
    out += table(["run", "seconds", "ok", "meshes/s", "speed-up", "per-mesh overhead (ms)", "cluster start (s)",
                  "others (cores)"], rows) + [""]
    if failures:
        out += ["Failures:", ""] + failures + [""]
    return "\n".join(out)


def main():
    p = argparse.ArgumentParser(description="Issue 44's benchmark of the Python module: the overhead of a call "
                                "and batch throughput; prints a Markdown section of RESULTS.md.")
    p.add_argument("--build", default=os.path.join(ROOT, "build"),
                   help="the build folder (its bin/skeletonize, data/meshes, python/)")
    p.add_argument("--work", help="the cache folder (default: BUILD/python_benchmark)")
    p.add_argument("--runs", type=int, default=5, help="runs per mesh and side for the overhead")
    p.add_argument("--rounds", type=int, default=3, help="rounds of the batch runs")
    p.add_argument("--reuse", action="store_true", help="reuse the corpus of an earlier run")
    p.add_argument("--output", help="also write the section into this file, between its markers")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: the section from the last run's results (WORK/results.json)")
    options = p.parse_args()
    build = os.path.abspath(options.build)
    work = os.path.abspath(options.work or os.path.join(build, "python_benchmark"))
    os.makedirs(work, exist_ok=True)
    saved = os.path.join(work, "results.json")
    if options.report_only:
        print_section(report(json.load(open(saved))), options.output, BEGIN, END)
        return
    tool, data = os.path.join(build, "bin", "skeletonize"), os.path.join(build, "data")
    # the module of the build folder, here and in every process of a batch (Dask's workers, their tasks)
    python_dir = os.path.join(build, "python")
    sys.path.insert(0, python_dir)
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [python_dir, os.environ.get("PYTHONPATH")]))
    import mesh_contraction_skeletonization as mcs
    warnings.simplefilter("ignore", RuntimeWarning)   # the pipeline's warnings: not what is measured
    built = {path: os.path.getmtime(path) for path in (tool, mcs._mesh_contraction_skeletonization.__file__)}
    stamp = "%s on %s (the tool built %s, the module %s), load average before the run: %s" % (
        utc(time.time()), code_label(source_of(build), ("include", "tools", "python")),
        *[utc(t) for t in built.values()], load_average())
    print("== overhead of a call", file=sys.stderr)
    calls = measure_calls(mcs, tool, data, work, options.runs)
    print("== batch throughput", file=sys.stderr)
    corpus_dir = os.path.join(work, "corpus")
    corpus = make_corpus(data, corpus_dir, options.reuse)
    notes = []
    batch = measure_batches(mcs, tool, corpus_dir, work, options.rounds, notes)
    stamp += "; after the run: " + load_average()
    for path, t in built.items():
        if os.path.getmtime(path) != t:
            print("warning: %s was rebuilt during the run: rerun" % path, file=sys.stderr)
            notes.append("`%s` was rebuilt during the run (%s)" % (os.path.basename(path), utc(os.path.getmtime(path))))
    state = dict(stamp=stamp, runs=options.runs, rounds=options.rounds, calls=calls, corpus=corpus, batch=batch,
                 notes=notes)
    json.dump(state, open(saved, "w"), indent=1)
    print_section(report(state), options.output, BEGIN, END)


if __name__ == "__main__":
    main()

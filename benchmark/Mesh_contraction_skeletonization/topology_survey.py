#!/usr/bin/env python3
# Topology survey (issue 3): runs the command-line tool on every closed, 2-manifold, triangulated OFF
# mesh of a folder (CGAL's data set) and compares the skeleton's independent cycles with the genus
# of each mesh component, computed here from the file (Euler characteristic), independently of the
# tool. Prints a Markdown table of the meshes whose cycles differ from the genus and a summary line.
# With --noise S, the tool runs on a copy of each mesh with Gaussian noise of S mean edge lengths
# (standard deviation) along the vertex normals, seeded by --seed N (default 1) and the file's name:
# noise leaves the genus as it is, and a noisy scan must keep its tunnels. The table then also gives
# the node counts and times, clean and noisy.
# With --proxy-third, every mesh of at least 300 vertices is contracted on a proxy of a third of its
# vertices (`--proxy-vertices`, whose smallest value is 100; the tool uses a proxy above twice that
# size): the fast path for large meshes (issue 5) must keep the genus too, and the data set's meshes
# with many tunnels (cheese.off: 133) are all below the default threshold of 40000 vertices.
#
# usage: topology_survey.py TOOL MESH_DIR [--timeout SECONDS] [--noise S [--seed N]] [--proxy-third]
import collections
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time


def read_off(path):
    """(number of vertices, faces, vertex coordinates) of an ASCII OFF file, or None if it is not one
    we can read."""
    tokens = []
    with open(path, errors="replace") as f:
        for line in f:
            tokens += line.split("#")[0].split()
    if not tokens or tokens[0] != "OFF":
        return None
    nv, nf = int(tokens[1]), int(tokens[2])
    points = [tuple(float(x) for x in tokens[4 + 3 * v:7 + 3 * v]) for v in range(nv)]
    i = 4 + 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[i])
        faces.append(tuple(int(x) for x in tokens[i + 1:i + 1 + k]))
        i += 1 + k
    return nv, faces, points


def write_noisy_copy(points, faces, amplitude, rng, path):
    """Writes the mesh with each vertex moved along its normal (sum of its faces' area vectors) by a
    Gaussian of standard deviation `amplitude` x the mean edge length."""
    normals = [[0., 0., 0.] for _ in points]
    total, count = 0., 0
    for face in faces:
        a, b, c = (points[v] for v in face)
        u = [b[k] - a[k] for k in range(3)]
        w = [c[k] - a[k] for k in range(3)]
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        for v in face:
            for k in range(3):
                normals[v][k] += n[k]
        for x, y in ((a, b), (b, c), (c, a)):
            total += math.dist(x, y)
            count += 1
    edge = total / count
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p, n in zip(points, normals):
            length = math.sqrt(sum(x * x for x in n)) or 1.
            g = rng.gauss(0., amplitude * edge)
            out.write("%.17g %.17g %.17g\n" % tuple(p[k] + g * n[k] / length for k in range(3)))
        for face in faces:
            out.write("3 %d %d %d\n" % face)


def find(parent, x):
    while parent[x] != x:
        parent[x] = parent[parent[x]]
        x = parent[x]
    return x


def genus_per_component(nv, faces):
    """Sorted genera of the components, or None unless the mesh is a closed 2-manifold of triangles
    (every edge on exactly two faces; pinched vertices are not checked: the tool splits them)."""
    if any(len(f) != 3 or len(set(f)) != 3 for f in faces):
        return None
    edge_faces = collections.Counter()
    for a, b, c in faces:
        for u, v in ((a, b), (b, c), (c, a)):
            edge_faces[(min(u, v), max(u, v))] += 1
    if not edge_faces or any(n != 2 for n in edge_faces.values()):
        return None
    parent = list(range(nv))
    for a, b in edge_faces:
        parent[find(parent, a)] = find(parent, b)
    counts = collections.defaultdict(lambda: [0, 0, 0])  # V, E, F per component
    for v in {v for f in faces for v in f}:
        counts[find(parent, v)][0] += 1
    for a, _ in edge_faces:
        counts[find(parent, a)][1] += 1
    for f in faces:
        counts[find(parent, f[0])][2] += 1
    return sorted((2 - (v - e + f)) // 2 for v, e, f in counts.values())


def cycles_per_component(skeleton):
    n = len(skeleton["nodes"])
    parent = list(range(n))
    for a, b in skeleton["edges"]:
        parent[find(parent, a)] = find(parent, b)
    counts = collections.defaultdict(lambda: [0, 0])
    for v in range(n):
        counts[find(parent, v)][0] += 1
    for a, _ in skeleton["edges"]:
        counts[find(parent, a)][1] += 1
    return sorted(e - v + 1 for v, e in counts.values())


def short(values):
    return str(values) if len(values) <= 4 else "%d components, sum %d" % (len(values), sum(values))


def run_tool(tool, path, out, timeout, extra=()):
    """(completed process, seconds), or None on timeout."""
    start = time.monotonic()
    try:
        run = subprocess.run([tool, path, "--json", out, "--quiet"] + list(extra), capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    return run, time.monotonic() - start


def main(argv):
    tool, mesh_dir = argv[0], argv[1]
    timeout = int(argv[argv.index("--timeout") + 1]) if "--timeout" in argv else 300
    noise = float(argv[argv.index("--noise") + 1]) if "--noise" in argv else 0.
    seed = int(argv[argv.index("--seed") + 1]) if "--seed" in argv else 1
    proxy_third = "--proxy-third" in argv
    smallest_for_proxy = 300  # a third of it is the tool's smallest proxy size
    too_small = []
    rows, surveyed, matching, skipped, matching_with_tunnels = [], 0, 0, [], []
    timings = []  # (name, vertices, clean nodes, clean s, noisy nodes, noisy s) with --noise
    with tempfile.TemporaryDirectory() as work:
        for name in sorted(os.listdir(mesh_dir)):
            if not name.endswith(".off"):
                continue
            try:
                mesh = read_off(os.path.join(mesh_dir, name))
            except (ValueError, IndexError):
                mesh = None
            genus = genus_per_component(*mesh[:2]) if mesh else None
            if genus is None:
                skipped.append(name)
                continue
            path = os.path.join(mesh_dir, name)
            out = os.path.join(work, "s.json")
            extra = []
            if proxy_third:
                if mesh[0] < smallest_for_proxy:
                    too_small.append(name)
                    continue
                extra = ["--proxy-vertices", str(mesh[0] // 3)]
            clean = None
            if noise > 0.:
                clean = run_tool(tool, path, out, timeout)
                clean_nodes = len(json.load(open(out))["skeleton"]["nodes"]) if clean and clean[0].returncode == 0 else None
                path = os.path.join(work, name)
                write_noisy_copy(mesh[2], mesh[1], noise, random.Random("%d %s" % (seed, name)), path)
            result = run_tool(tool, path, out, timeout, extra)
            if result is None:
                rows.append((name, mesh[0], short(genus), "timeout", ""))
                continue
            run, seconds = result
            surveyed += 1
            if run.returncode != 0:
                reason = run.stderr.decode(errors="replace").strip().splitlines()[-1:]
                rows.append((name, mesh[0], short(genus), "exit %d" % run.returncode, " ".join(reason)))
                continue
            doc = json.load(open(out))
            if clean is not None:
                timings.append((name, mesh[0], clean_nodes, clean[1], len(doc["skeleton"]["nodes"]), seconds))
            cycles = cycles_per_component(doc["skeleton"])
            warned = "not homotopic" in run.stderr.decode(errors="replace")
            if cycles == genus:
                matching += 1
                if sum(genus) > 0:
                    matching_with_tunnels.append("%s (%s)" % (name, short(genus)))
                if warned or not doc["topology"]["homotopic"]:
                    rows.append((name, mesh[0], short(genus), short(cycles), "warning although the cycles match"))
            else:
                rows.append((name, mesh[0], short(genus), short(cycles),
                             "warned" if warned and not doc["topology"]["homotopic"] else "NOT WARNED"))
    print("| mesh | vertices | genus | skeleton cycles | tool |")
    print("|---|---:|---|---|---|")
    for r in rows:
        print("| %s | %d | %s | %s | %s |" % r)
    print()
    what = "closed 2-manifold triangle meshes"
    if noise > 0.:
        what += " with noise of %g mean edge lengths along the normals (seed %d)" % (noise, seed)
    if proxy_third:
        what += " contracted on a proxy of a third of their vertices"
    print("%d of %d %s: skeleton cycles = genus on every component; "
          "%d of them have tunnels: %s. %d other OFF files skipped (open, non-manifold, polygonal or "
          "unreadable here)." % (matching, surveyed, what, len(matching_with_tunnels), ", ".join(matching_with_tunnels),
                                 len(skipped)))
    if too_small:
        print("%d of the closed 2-manifold triangle meshes have fewer than %d vertices and were left out "
              "(too small for a proxy)." % (len(too_small), smallest_for_proxy))
    if timings:
        # the largest slow-downs and node-count growths under noise, wall-clock seconds of the tool
        def ratio(a, b):
            return b / a if a else 0.
        timings.sort(key=lambda t: -ratio(t[3], t[5]))
        print()
        print("Clean against noisy, the 8 largest slow-downs (wall-clock seconds of the tool, nodes):")
        print()
        print("| mesh | vertices | clean nodes | clean (s) | noisy nodes | noisy (s) |")
        print("|---|---:|---:|---:|---:|---:|")
        fmt = lambda x, f: "-" if x is None else f % x
        for t in timings[:8]:
            print("| %s | %d | %s | %s | %d | %.2f |" % (t[0], t[1], fmt(t[2], "%d"), fmt(t[3], "%.2f"), t[4], t[5]))
        clean_total = sum(t[3] for t in timings if t[3] is not None)
        print()
        print("All %d: %.1f s clean, %.1f s noisy; nodes %d clean, %d noisy." %
              (len(timings), clean_total, sum(t[5] for t in timings),
               sum(t[2] for t in timings if t[2] is not None), sum(t[4] for t in timings)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

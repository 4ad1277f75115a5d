#!/usr/bin/env python3
# Topology survey (issue 3): runs the command-line tool on every closed, 2-manifold, triangulated OFF
# mesh of a folder (CGAL's data set) and compares the skeleton's independent cycles with the genus
# of each mesh component, computed here from the file (Euler characteristic), independently of the
# tool. Prints a Markdown table of the meshes whose cycles differ from the genus and a summary line.
#
# usage: topology_survey.py TOOL MESH_DIR [--timeout SECONDS]
import collections
import json
import os
import subprocess
import sys
import tempfile


def read_off(path):
    """(number of vertices, faces) of an ASCII OFF file, or None if it is not one we can read."""
    tokens = []
    with open(path, errors="replace") as f:
        for line in f:
            tokens += line.split("#")[0].split()
    if not tokens or tokens[0] != "OFF":
        return None
    nv, nf = int(tokens[1]), int(tokens[2])
    i = 4 + 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[i])
        faces.append(tuple(int(x) for x in tokens[i + 1:i + 1 + k]))
        i += 1 + k
    return nv, faces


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


def main(argv):
    tool, mesh_dir = argv[0], argv[1]
    timeout = int(argv[argv.index("--timeout") + 1]) if "--timeout" in argv else 300
    rows, surveyed, matching, skipped, matching_with_tunnels = [], 0, 0, [], []
    with tempfile.TemporaryDirectory() as work:
        for name in sorted(os.listdir(mesh_dir)):
            if not name.endswith(".off"):
                continue
            try:
                mesh = read_off(os.path.join(mesh_dir, name))
            except (ValueError, IndexError):
                mesh = None
            genus = genus_per_component(*mesh) if mesh else None
            if genus is None:
                skipped.append(name)
                continue
            out = os.path.join(work, "s.json")
            try:
                run = subprocess.run([tool, os.path.join(mesh_dir, name), "--json", out, "--quiet"],
                                     capture_output=True, timeout=timeout)
            except subprocess.TimeoutExpired:
                rows.append((name, mesh[0], short(genus), "timeout", ""))
                continue
            surveyed += 1
            if run.returncode != 0:
                reason = run.stderr.decode(errors="replace").strip().splitlines()[-1:]
                rows.append((name, mesh[0], short(genus), "exit %d" % run.returncode, " ".join(reason)))
                continue
            doc = json.load(open(out))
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
    print("%d of %d closed 2-manifold triangle meshes: skeleton cycles = genus on every component; "
          "%d of them have tunnels: %s. %d other OFF files skipped (open, non-manifold, polygonal or "
          "unreadable here)." % (matching, surveyed, len(matching_with_tunnels), ", ".join(matching_with_tunnels),
                                 len(skipped)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/python3
# Structure benchmark (issue 47, "Stable under perturbation, as a user sees it"): does the pruned
# skeleton depend on the small decisions that a perturbation of the mesh changes (whether a small bump
# becomes a branch)? And which pruning level should be the default?
#
# For each of CGAL's 16 quality meshes M and each perturbed copy M' (made here, deterministic seeds,
# written under --work, never into git):
#   rot6      M rotated about the origin by a random rotation (a normalised quaternion of 4 standard
#             normal numbers) and written with 6 significant digits (`%.6g`, what a user who rotates a
#             mesh and saves it gets)
#   noise1-3  Gaussian noise of standard deviation 0.5 mean edge lengths (over the unique edges)
#             along the vertex normals (area-weighted face normals), 3 copies with their own seeds,
#             written with 17 digits
# the command-line tool runs unpruned (`skeletonize FILE --quiet --json OUT`), with its default
# pruning (`--prune`) and at each level of --levels (`--prune-level F`). The criterion, at a level:
#   M -> M'   every sample of the pruned skeleton of M lies within 2% of the bounding-box diagonal
#             of the unpruned skeleton of M' (one-sided Hausdorff distance), and
#   M' -> M   every sample of the pruned skeleton of M' lies within 2% of the unpruned skeleton of M,
# for the worst of the 4 copies. A branch that survives the pruning on one side must exist on the
# other, where nothing was pruned; a branch that exists on one side only (a bump that one
# perturbation turns into a branch) passes once the pruning removes it. Beside it: the full symmetric
# Hausdorff distance unpruned against unpruned, ours and CGAL's Mean_curvature_flow_skeletonization
# (mcs_quality_evaluation --no-robustness --skeleton-dir, with its defaults; it has no hierarchy, so
# unpruned on both sides; it needs one connected component, a mesh where it fails is marked).
#
# Distances: ../shared/eval/skelcompare.py beside the repository (or --compare), as it is (loaded as a
# module and its main() run on each pair in this process, which saves starting Python 2000 times):
# both skeletons sampled every 0.2% of the diagonal, its `ours_to_gt_max` and `gt_to_ours_max` (in %
# of the diagonal of the mesh it is given). It is always given M's file, so every distance is in % of
# M's diagonal. The skeletons of the rotated copy (ours from the JSON, MCF's from its OBJ) are
# rotated back by the inverse rotation before the comparison: a rotation keeps distances, so this is
# the comparison in the rotated frame, up to the 6-digit rounding of the copy (relative 5e-6).
#
# Time: on the 16 clean meshes, the tool's `total_seconds` with and without `--prune` (the run with
# the smallest total of --repeat runs each), and of the --prune run the pipeline's stage seconds
# (contraction, surgery, refinement) and the JSON's `structure_seconds` (branches, pruning, root,
# bone skeleton, which the tool computes with or without --prune), and their ratio (target of issue
# 47: under 5%).
#
# usage: structure_benchmark.py [--tool build/bin/skeletonize] [--quality build/bin/mcs_quality_evaluation]
#                               [--data build/data] [--work build/structure_benchmark]
#                               [--levels 0,0.002,...] [--meshes "elephant hand ..."] [--no-mcf]
#                               [--repeat 3] [--compare skelcompare.py] [--reuse] [--output RESULTS.md]
#                               [--report-only]
# Prints the Markdown section on stdout; with --output FILE, also writes it into FILE between the
# markers <!-- structure begin --> and <!-- structure end --> (replacing what is there, or appended at
# the end). MCS_BENCHMARK_CODE_LABEL names the code measured when the tree is no git checkout.
import argparse
import contextlib
import importlib.util
import io
import json
import os
import re
import subprocess
import sys
import time
import zlib

import numpy as np
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# the report helpers that every benchmark script shares (beside this file)
sys.path.insert(0, HERE)
from benchmark_common import code_label, load_average, machine, print_section, random_rotation, read_off, table, utc, write_off  # noqa: E402
TITLE = "## Structure: the pruned skeleton under perturbation, and the default pruning level"
BEGIN = "<!-- structure begin -->"
END = "<!-- structure end -->"

MESHES = ["elephant", "armadillo", "camel", "man", "dino", "elk", "hand", "bull", "cow", "homer", "knot",
          "eight", "bones", "fandisk", "triceratops", "femur"]
LEVELS = [0.0, 0.00005, 0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
VARIANTS = ["rot6", "noise1", "noise2", "noise3"]
TOLERANCE = 2.0        # % of the diagonal
NOISE = 0.5            # mean edge lengths


# === Meshes.
def mean_edge_length(V, F):
    E = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E = np.unique(E, axis=0)
    return float(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean())


def vertex_normals(V, F):
    """Area-weighted vertex normals (the sum of the incident faces' cross products, normalised)."""
    N = np.zeros_like(V)
    C = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    for k in range(3):
        np.add.at(N, F[:, k], C)
    length = np.linalg.norm(N, axis=1)
    length[length == 0] = 1
    return N / length[:, None]


def seed_of(name, k):
    """The seed of copy k of mesh name: the same on every machine and run."""
    return [47, zlib.crc32(name.encode()), k]


def make_copies(name, path, work):
    """The perturbed copies of mesh name: {variant: (path, rotation or None)}, written if missing
    (deterministic: the same files every time)."""
    folder = os.path.join(work, "meshes")
    os.makedirs(folder, exist_ok=True)
    V, F = None, None
    copies = {}
    R = random_rotation(np.random.default_rng(seed_of(name, 0)))
    for k, variant in enumerate(VARIANTS):
        out = os.path.join(folder, "%s_%s.off" % (name, variant))
        copies[variant] = (out, R if variant == "rot6" else None)
        if os.path.exists(out):
            continue
        if V is None:
            V, F = read_off(path)
        if variant == "rot6":
            write_off(out, V @ R.T, F, "%.6g")
        else:
            rng = np.random.default_rng(seed_of(name, k))
            sigma = NOISE * mean_edge_length(V, F)
            write_off(out, V + rng.normal(0., sigma, len(V))[:, None] * vertex_normals(V, F), F, "%.17g")
    return copies


# === Skeletons.
def branch_count(nodes, edges):
    """Number of branches as the library counts them (skeleton_branches()): maximal chains between
    nodes of degree other than 2, cycles of degree-2 nodes, isolated nodes."""
    ids = {n.get("id", i): i for i, n in enumerate(nodes)}
    n = len(nodes)
    adj = [[] for _ in range(n)]
    for e, (a, b) in enumerate(edges):
        a, b = ids[a], ids[b]
        if a != b:
            adj[a].append((b, e))
            adj[b].append((a, e))
    used = [False] * len(edges)
    count = 0
    for k in range(n):
        if len(adj[k]) == 0:
            count += 1
        if len(adj[k]) in (0, 2):
            continue
        for nb, e in adj[k]:
            if used[e]:
                continue
            count += 1
            used[e], prev, cur = True, e, nb
            while len(adj[cur]) == 2 and cur != k:
                nxt = [x for x in adj[cur] if x[1] != prev][0]
                used[nxt[1]] = True
                prev, cur = nxt[1], nxt[0]
    for k in range(n):
        for nb, e in adj[k]:
            if used[e]:
                continue
            count += 1   # a cycle of degree-2 nodes
            used[e], prev, cur = True, e, nb
            while cur != k:
                nxt = [x for x in adj[cur] if x[1] != prev][0]
                used[nxt[1]] = True
                prev, cur = nxt[1], nxt[0]
    return count


def run_tool(tool, mesh, out, extra=(), reuse=False):
    """The tool's JSON document, or None (with the reason on stderr). reuse: an output newer than the
    tool and the mesh is read instead of running again (--reuse)."""
    if reuse and os.path.exists(out) and os.path.getmtime(out) > max(os.path.getmtime(tool), os.path.getmtime(mesh)):
        try:
            return json.load(open(out))
        except ValueError:
            pass
    if os.path.exists(out):
        os.remove(out)
    p = subprocess.run(["nice", tool, mesh, "--quiet", "--json", out] + list(extra), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    if p.returncode != 0 or not os.path.exists(out):
        print("tool failed on %s %s (exit %d): %s" % (mesh, " ".join(extra), p.returncode, p.stderr.strip()[-300:]),
              file=sys.stderr)
        return None
    return json.load(open(out))


def rotated_back(nodes, edges, R, path):
    """The skeleton with every position p replaced by R^-1 p, as a skeleton JSON at path."""
    P = np.array([n["position"] for n in nodes]) @ R if nodes else np.zeros((0, 3))
    doc = {"skeleton": {"nodes": [{"id": n.get("id", i), "position": list(map(float, P[i]))}
                                  for i, n in enumerate(nodes)], "edges": [list(e) for e in edges]}}
    json.dump(doc, open(path, "w"))
    return path


def read_obj_skeleton(path):
    """Nodes and edges of an OBJ polyline file ('v x y z', 'l a b ...', 1-based)."""
    P, E = [], []
    for line in open(path):
        t = line.split("#")[0].split()
        if not t:
            continue
        if t[0] == "v":
            P.append([float(x) for x in t[1:4]])
        elif t[0] == "l":
            idx = [int(x) - 1 for x in t[1:]]
            E += [(idx[i], idx[i + 1]) for i in range(len(idx) - 1)]
    return [{"id": i, "position": p} for i, p in enumerate(P)], E


def run_mcf(quality, files, folder):
    """CGAL's MCF skeleton of each file (mcs_quality_evaluation --no-robustness --skeleton-dir) as
    {file: (nodes, edges) or the reason it is missing}."""
    os.makedirs(folder, exist_ok=True)
    for f in files:
        stem = os.path.splitext(os.path.basename(f))[0]
        old = os.path.join(folder, stem + "_mcf.obj")
        if os.path.exists(old):
            os.remove(old)
    p = subprocess.run(["nice", quality, "--no-robustness", "--skeleton-dir", folder] + files,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    why = {}
    for line in p.stdout.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 5 and cells[3] == "MCF" and not re.match(r"^[0-9.]+$", cells[4]):
            why[cells[0]] = cells[4]
    result = {}
    for f in files:
        stem = os.path.splitext(os.path.basename(f))[0]
        obj = os.path.join(folder, stem + "_mcf.obj")
        if os.path.exists(obj):
            result[f] = read_obj_skeleton(obj)
        else:
            result[f] = why.get(stem, "no skeleton (exit %d)" % p.returncode)
    return result


# === Distances (skelcompare.py as it is).
class Compare:
    def __init__(self, path):
        spec = importlib.util.spec_from_file_location("skelcompare", path)
        self.module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(self.module)

    def __call__(self, mesh, ours, reference):
        """skelcompare.py MESH OURS REFERENCE: its JSON (ours_to_gt_max: OURS -> REFERENCE)."""
        argv, sys.argv = sys.argv, ["skelcompare.py", mesh, ours, reference]
        out = io.StringIO()
        try:
            with contextlib.redirect_stdout(out):
                self.module.main()
        finally:
            sys.argv = argv
        return json.loads(out.getvalue())


def skeleton_file(doc, R, path):
    """A JSON file holding doc's skeleton in M's frame (rotated back where R is given)."""
    s = doc["skeleton"]
    if R is not None:
        return rotated_back(s["nodes"], s["edges"], R, path)
    json.dump({"skeleton": {"nodes": [{"id": n["id"], "position": n["position"]} for n in s["nodes"]],
                            "edges": s["edges"]}}, open(path, "w"))
    return path


def samples_along(P, chain, h):
    """Points every h along the polyline through the nodes `chain` (nodes included), as skelcompare.py
    samples an edge."""
    out = [P[chain[0]][None, :]]
    for a, b in zip(chain, chain[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(P[b] - P[a]) / h)))
        t = np.linspace(0, 1, n + 1)[1:, None]
        out.append(P[a] + t * (P[b] - P[a]))
    return np.vstack(out)


def missing_branches(doc_a, frame_a, frame_b, diagonal):
    """The branches of skeleton A (its JSON's skeleton.branches; positions in M's frame from frame_a)
    of which less than half lies within TOLERANCE % of the diagonal of skeleton B (frame_b): the
    branches that one side has and the other lacks, whatever the distance of a single sample."""
    def positions(path):
        s = json.load(open(path))["skeleton"]
        return np.array([n["position"] for n in s["nodes"]], dtype=float), s["edges"]
    Pa, _ = positions(frame_a)
    Pb, Eb = positions(frame_b)
    h = 0.002 * diagonal
    tree = cKDTree(np.vstack([samples_along(Pb, [a, b], h) for a, b in Eb] or [Pb]))
    missing = 0
    for branch in doc_a["skeleton"]["branches"]:
        d = tree.query(samples_along(Pa, branch["nodes"], h))[0] / diagonal * 100
        missing += int(np.mean(d <= TOLERANCE) < 0.5)
    return missing


def level_tag(level):
    return "level%g" % level


def branches_of(doc):
    s = doc["skeleton"]
    if "branches" in s:
        return len(s["branches"])
    return branch_count(s["nodes"], s["edges"])


def longest_removed(unpruned, pruned, mesh):
    """The longest branch of the unpruned skeleton whose terminal is no node of the pruned one (the
    pruning keeps the nodes it does not remove where they were): (length in % of M's diagonal, share
    of M's input vertices in %), or None."""
    kept = {tuple(n["position"]) for n in pruned["skeleton"]["nodes"]}
    nodes = unpruned["skeleton"]["nodes"]
    degree = [0] * len(nodes)
    for a, b in unpruned["skeleton"]["edges"]:
        degree[a] += 1
        degree[b] += 1
    V = read_off(mesh)[0]
    diag = float(np.linalg.norm(V.max(0) - V.min(0)))
    best = None
    for br in unpruned["skeleton"].get("branches", []):
        ends = [br["nodes"][0], br["nodes"][-1]]
        if br.get("is_cycle") or not any(degree[e] == 1 and tuple(nodes[e]["position"]) not in kept for e in ends):
            continue
        own = br["nodes"] if all(degree[e] < 3 for e in ends) else [k for k in br["nodes"] if degree[k] < 3]
        share = 100. * sum(len(nodes[k]["vertices"]) for k in own) / len(V)
        item = (100. * br["length"] / diag, share)
        best = item if best is None or item > best else best
    return best


def stage_seconds(doc):
    return sum(float(doc.get(k, {}).get("seconds", 0.)) for k in ("contraction", "surgery", "refinement"))


def measure_mesh(name, path, options, compare, work):
    """Every number of one mesh: per level the worst one-sided distances, the branch counts, the
    unpruned and MCF Hausdorff distances."""
    copies = make_copies(name, path, work)
    # skelcompare.py reads the mesh only for its diagonal, and reads no COFF (the dino): it is given a
    # plain OFF copy of M, the same coordinates to the last bit
    plain = os.path.join(work, "meshes", name + "_M.off")
    if not os.path.exists(plain):
        write_off(plain, *read_off(path), "%.17g")
    out = os.path.join(work, "out")
    os.makedirs(out, exist_ok=True)
    runs = {}   # (variant, tag) -> file in M's frame
    docs = {}
    sources = [("M", path, None)] + [(v, copies[v][0], copies[v][1]) for v in VARIANTS]
    tags = [("unpruned", [])] + [(level_tag(l), ["--prune-level", repr(l)]) for l in options.levels if l > 0] + \
           [("default", ["--prune"])]
    r = {"name": name, "levels": {}, "failed": []}
    for variant, mesh, R in sources:
        for tag, extra in tags:
            raw = os.path.join(out, "%s_%s_%s.json" % (name, variant, tag))
            doc = run_tool(options.tool, mesh, raw, extra, options.reuse)
            if doc is None:
                r["failed"].append("%s %s" % (variant, tag))
                continue
            docs[variant, tag] = doc
            runs[variant, tag] = skeleton_file(doc, R, os.path.join(out, "%s_%s_%s.frame.json" % (name, variant, tag)))
    if ("M", "unpruned") not in runs:
        return r
    V, _ = read_off(path)
    diagonal = float(np.linalg.norm(V.max(0) - V.min(0)))
    for tag in ["unpruned"] + [level_tag(l) for l in options.levels if l > 0] + ["default"]:
        a, b, worst_a, worst_b = [], [], None, None
        missing_a, missing_b = [], []
        for v in VARIANTS:
            if (v, "unpruned") not in runs or ("M", tag) not in runs or (v, tag) not in runs:
                continue
            # pruned M -> unpruned M'
            d1 = compare(plain, runs["M", tag], runs[v, "unpruned"])["ours_to_gt_max"]
            # pruned M' -> unpruned M
            d2 = compare(plain, runs[v, tag], runs["M", "unpruned"])["ours_to_gt_max"]
            a.append((d1, v))
            b.append((d2, v))
            # whole branches: pruned M's branches that unpruned M' lacks, and the other way round
            missing_a.append(missing_branches(docs["M", tag], runs["M", tag], runs[v, "unpruned"], diagonal))
            missing_b.append(missing_branches(docs[v, tag], runs[v, tag], runs["M", "unpruned"], diagonal))
        if ("M", tag) not in docs:
            continue
        entry = {"branches": branches_of(docs["M", tag]),
                 "rot6": max((d for d, v in a + b if v == "rot6"), default=None),
                 "longest_removed": longest_removed(docs["M", "unpruned"], docs["M", tag], path),
                 "branches_copies": [branches_of(docs[v, tag]) for v in VARIANTS if (v, tag) in docs],
                 "nodes": len(docs["M", tag]["skeleton"]["nodes"]),
                 "joints": len((docs["M", tag].get("bone_skeleton") or {}).get("joints", [])),
                 "missing": [max(missing_a, default=0), max(missing_b, default=0)],
                 "m_to_copy": max(a) if a else None, "copy_to_m": max(b) if b else None,
                 "copies": len(a)}
        # the JSON's "pruning": applied, volume_fraction (the level in effect), removed_branches
        pruning = docs["M", tag].get("pruning") or {}
        applied = bool(pruning.get("applied"))
        entry["level"] = float(pruning["volume_fraction"]) if applied and "volume_fraction" in pruning else 0.0
        entry["removed"] = int(pruning.get("removed_branches", 0)) if applied else 0
        entry["removed_copies"] = [int((docs[v, tag].get("pruning") or {}).get("removed_branches", 0))
                                   if (docs[v, tag].get("pruning") or {}).get("applied") else 0
                                   for v in VARIANTS if (v, tag) in docs]
        r["levels"][tag] = entry
    u = r["levels"].get("unpruned")
    # the full Hausdorff distance, unpruned against unpruned, is the larger of the two at "unpruned"
    if u and u["m_to_copy"]:
        r["hausdorff"] = max(u["m_to_copy"], u["copy_to_m"])
    # diagonal and mesh size
    V, _ = read_off(path)
    r["vertices"] = len(V)
    # MCF, unpruned on both sides
    if not options.no_mcf:
        files = [path] + [copies[v][0] for v in VARIANTS]
        mcf = run_mcf(options.quality, files, os.path.join(out, "mcf_" + name))
        base = mcf[path]
        if isinstance(base, str):
            r["mcf"] = "fails on M (%s)" % base
        else:
            mfile = os.path.join(out, "%s_M_mcf.json" % name)
            rotated_back(base[0], base[1], np.eye(3), mfile)
            worst, missing = None, []
            for v in VARIANTS:
                s = mcf[copies[v][0]]
                if isinstance(s, str):
                    missing.append("%s: %s" % (v, s))
                    continue
                vfile = rotated_back(s[0], s[1], copies[v][1] if copies[v][1] is not None else np.eye(3),
                                     os.path.join(out, "%s_%s_mcf.json" % (name, v)))
                c = compare(plain, vfile, mfile)
                d = max(c["ours_to_gt_max"], c["gt_to_ours_max"])
                worst = d if worst is None else max(worst, d)
            r["mcf"] = worst
            r["mcf_missing"] = missing
    return r


def measure_time(name, path, options, work):
    """Best of --repeat runs of the tool on M without and with --prune: (total_seconds, the stages'
    seconds, structure_seconds) of the run with the smallest total."""
    out = os.path.join(work, "out", "%s_time.json" % name)
    best = {}
    for _ in range(options.repeat):
        for tag, extra in (("unpruned", []), ("prune", ["--prune"])):
            doc = run_tool(options.tool, path, out, extra)
            if doc is None:
                continue
            total, stages = float(doc["total_seconds"]), stage_seconds(doc)
            if tag not in best or total < best[tag][0]:
                best[tag] = (total, stages, float(doc.get("structure_seconds", 0.)))
    return best


# === Report.
def dist_cell(d):
    """A worst distance (value, variant) as '1.23 (noise2)'."""
    if d is None:
        return "-"
    return "%.2f (%s)" % (d[0], d[1])


def passes(entry):
    return (entry is not None and entry["m_to_copy"] is not None and entry["copies"] == len(VARIANTS)
            and entry["m_to_copy"][0] <= TOLERANCE and entry["copy_to_m"][0] <= TOLERANCE)


def report(state, options):
    results, levels = state["results"], state["levels"]
    out = [TITLE, ""]
    out.append("""`structure_benchmark.py` (run by `run_benchmarks.sh`; `--structure-only` for this section
alone) checks issue 47's stability criterion on CGAL's %d quality meshes: for a mesh M and a
perturbed copy M', every sample of the **pruned** skeleton of M lies within %g%% of M's bounding-box
diagonal of the **unpruned** skeleton of M', and every sample of the pruned skeleton of M' within
%g%% of the unpruned skeleton of M (one-sided Hausdorff distances), for the worst of 4 copies: `rot6`,
M rotated about the origin by a random rotation and written with 6 significant digits, and
`noise1`-`noise3`, Gaussian noise of %g mean edge lengths along the vertex normals (area-weighted),
each with its own seed (deterministic; the copies are made under the build folder). A branch that
the pruning keeps on one side must exist on the other side, where nothing is pruned; a bump that one
perturbation turns into a branch and another does not passes once the pruning removes it.
Skeletons: the command-line tool unpruned (`skeletonize FILE --quiet --json OUT`), with
`--prune-level F` for each level of the scan and with `--prune` (its default level). Distances:
`../shared/eval/skelcompare.py` as it is (samples every 0.2%% of the diagonal, its `*_max` fields),
always in %% of M's diagonal; the rotated copy's skeletons are rotated back first (a rotation keeps
distances: the same as comparing in the rotated frame, up to the copy's 6-digit rounding).""" % (
        len(results), TOLERANCE, TOLERANCE, NOISE))
    out.append("")
    out.append("- Machine: " + machine())
    out.append("")
    out.append("Measured " + state["stamp"] + ".")
    out.append("")
    default_levels = sorted({str(r["levels"]["default"].get("level")) for r in results
                             if "default" in r["levels"]})
    out.append("### Per mesh, at the tool's default level (`--prune`, volume fraction %s)" % ", ".join(default_levels))
    out.append("")
    out.append("""Columns:
- **vertices**: of M. **branches unpruned / default**: branches of M's skeleton (maximal chains
  between junctions and terminals, `skeleton.branches` in the JSON) without pruning and with
  `--prune`; in parentheses the range over the 4 copies where it differs. **removed**: the branches
  the default pruning removed from M's skeleton (the JSON's `pruning.removed_branches`).
  **joints**: of M's bone skeleton (`bone_skeleton.joints`, made of the skeleton pruned at the
  default level, down-sampled at 20 degrees).
  **branches missing**: the worst over the copies of the number of branches of the pruned skeleton
  of M of which less than half lies within the tolerance of the unpruned skeleton of M', and the same
  from M' to M: a branch that one side has and the other lacks.
- **pruned M -> M'** and **pruned M' -> M** (%% of the diagonal): the worst over the 4 copies of the
  one-sided Hausdorff distance from the pruned skeleton of one to the unpruned skeleton of the
  other, with the copy that gives it.
- **pass**: both at most %g%% (the criterion).
- **full Hausdorff, unpruned**: the worst over the copies of the symmetric Hausdorff distance between
  the unpruned skeletons of M and M' (the larger one-sided distance), and the copy.
- **MCF full Hausdorff**: the same for CGAL's `Mean_curvature_flow_skeletonization`
  (`mcs_quality_evaluation --no-robustness --skeleton-dir`, its defaults; no hierarchy, so unpruned
  on both sides). MCF gives different skeletons from one run to the next on the same input, so this
  column varies between runs; "-" where it failed (reason below the table).""" % TOLERANCE)
    out.append("")
    rows, notes = [], []
    for r in results:
        L = r["levels"]
        u, d = L.get("unpruned"), L.get("default")
        if not u or not d:
            rows.append([r["name"], str(r.get("vertices", "-"))] + ["-"] * 10)
            notes.append("- %s: the tool failed on %s" % (r["name"], ", ".join(r["failed"])))
            continue

        def count(e):
            c = str(e["branches"])
            lo, hi = min(e["branches_copies"] + [e["branches"]]), max(e["branches_copies"] + [e["branches"]])
            return c + ("" if lo == hi else " (%d-%d)" % (lo, hi))
        mcf = r.get("mcf")
        if isinstance(mcf, str):
            notes.append("- %s: MCF %s" % (r["name"], mcf))
        elif r.get("mcf_missing"):
            notes.append("- %s: MCF failed on %s (its column is the worst of the other copies)" %
                         (r["name"], "; ".join(r["mcf_missing"])))
        rows.append([r["name"], str(r["vertices"]), count(u), count(d), str(d["removed"]), str(d.get("joints", "-")),
                     dist_cell(d["m_to_copy"]),
                     dist_cell(d["copy_to_m"]),
                     "%d / %d" % tuple(d["missing"]) if "missing" in d else "-", "yes" if passes(d) else "**no**",
                     dist_cell(max(u["m_to_copy"], u["copy_to_m"])) if u["m_to_copy"] else "-",
                     "%.2f" % mcf if isinstance(mcf, float) else "-"])
        if r["failed"]:
            notes.append("- %s: the tool failed on %s" % (r["name"], ", ".join(r["failed"])))
    out += table(["mesh", "vertices", "branches unpruned", "branches default", "removed", "joints", "pruned M -> M' (%)",
                  "pruned M' -> M (%)", "branches missing", "pass", "full Hausdorff, unpruned (%)", "MCF full Hausdorff (%)"], rows)
    n_pass = sum(1 for r in results if passes(r["levels"].get("default")))
    out.append("")
    out.append("%d of %d meshes pass at the default level." % (n_pass, len(results)))
    if notes:
        out.append("")
        out += notes
    out.append("")

    # --- scan
    out.append("### Scan of pruning levels")
    out.append("")
    out.append("""Per level (`--prune-level F`, a fraction of the skeleton's total volume, the sum of r^3 over its
nodes: terminal branches are removed, smallest volume first, while the smallest is below F times the
total; level 0 is the unpruned skeleton): **meshes passing** the criterion (of %d) and those that
fail; **passing, rotation only**: the meshes that meet the criterion on the rotated copy `rot6` (the
noisy copies left out); **branches**: of the %d skeletons of M together; **removed**: the branches the pruning removed
from them (the JSON's `pruning.removed_branches`; a removal can join the two chains left at its
junction into one, so the branch count can fall by more); **most removed**: the mesh that lost most
branches, and how many; **longest removed branch**: of the branches of the unpruned skeletons
that the level removes (those whose terminal is gone), the longest, as %% of the diagonal, with the
share of the mesh's vertices its nodes stand for, and the mesh (what a person would call a limb is long
against its thickness: a finger, a tail); **worst M -> M'** and **worst M' -> M**: the largest of the per-mesh worst
distances (%% of the diagonal); **branches missing**: summed over the meshes, the worst over the copies of
the number of branches of one pruned skeleton of which less than half lies within %g%% of the other,
unpruned skeleton (both directions added): branches that one side has and the other lacks, rather
than one sample that moved; **meshes with none missing**: the meshes where that number is 0.""" % (
        len(results), len(results), TOLERANCE))
    out.append("")
    rows = []
    for level in levels:
        tag = "unpruned" if level == 0 else level_tag(level)
        entries = [(r["name"], r["levels"].get(tag)) for r in results]
        ok = [n for n, e in entries if passes(e)]
        bad = [n for n, e in entries if not passes(e)]
        branches = sum(e["branches"] for n, e in entries if e)
        removed = [(e["removed"], n) for n, e in entries if e]
        top = max(removed) if removed else (0, "-")
        rot = sum(1 for n, e in entries if e and e.get("rot6") is not None and e["rot6"] <= TOLERANCE)
        gone = [(e["longest_removed"], n) for n, e in entries if e and e.get("longest_removed")]
        top_gone = max(gone) if gone else None
        w1 = max((e["m_to_copy"][0] for n, e in entries if e and e["m_to_copy"]), default=None)
        w2 = max((e["copy_to_m"][0] for n, e in entries if e and e["copy_to_m"]), default=None)
        missing = [sum(e["missing"]) for n, e in entries if e and "missing" in e]
        rows.append(["%g" % level, str(len(ok)), str(rot), ", ".join(bad) or "none", str(branches),
                     str(sum(x for x, _ in removed)), "%s (%d)" % (top[1], top[0]) if top[0] else "-",
                     "%.1f%%, %.1f%% of the vertices (%s)" % (top_gone[0][0], top_gone[0][1], top_gone[1]) if top_gone else "-",
                     "%.2f" % w1 if w1 is not None else "-", "%.2f" % w2 if w2 is not None else "-",
                     str(sum(missing)) if missing else "-", str(missing.count(0)) if missing else "-"])
    out += table(["level", "meshes passing", "passing, rotation only", "failing", "branches", "removed", "most removed",
                  "longest removed branch",
                  "worst M -> M' (%)", "worst M' -> M (%)", "branches missing", "meshes with none missing"], rows)
    out.append("")

    # --- per mesh branch counts over the levels
    out.append("""Per mesh and level: the branches of M's skeleton, and in parentheses the larger of the two worst
one-sided distances (%% of the diagonal); \\* where the mesh fails the criterion (above %g%%).""" % TOLERANCE)
    out.append("")
    rows = []
    for r in results:
        cells = [r["name"]]
        for level in levels:
            e = r["levels"].get("unpruned" if level == 0 else level_tag(level))
            if not e or e["m_to_copy"] is None:
                cells.append("-")
                continue
            worst = max(e["m_to_copy"][0], e["copy_to_m"][0])
            cells.append("%d (%.1f)%s" % (e["branches"], worst, "" if passes(e) else "\\*"))
        rows.append(cells)
    out += table(["mesh"] + ["%g" % l for l in levels], rows)
    out.append("")

    # --- time
    t = state.get("time", {})
    if t:
        out.append("### Time of the structure steps")
        out.append("")
        out.append("""The tool on the clean meshes, the best of %d runs each (smallest `total_seconds`) without and
with `--prune`: **total** and **total, --prune**: the JSON's `total_seconds`; **pipeline**: the sum of
its contraction, surgery and refinement seconds (of the `--prune` run); **structure**: its
`structure_seconds` (branches, pruning, root, bone skeleton: computed with or without `--prune`), and
**structure / pipeline**. The last row sums the meshes.""" % state.get("repeat", 1))
        out.append("")
        rows = []
        sums = [0.] * 4
        for r in results:
            b = t.get(r["name"], {})
            if "unpruned" not in b or "prune" not in b:
                rows.append([r["name"]] + ["-"] * 5)
                continue
            values = [b["unpruned"][0], b["prune"][0], b["prune"][1], b["prune"][2]]
            sums = [x + y for x, y in zip(sums, values)]
            rows.append([r["name"]] + ["%.3f" % x for x in values] +
                        ["%.2f%%" % (100 * values[3] / values[2]) if values[2] > 0 else "-"])
        rows.append(["all"] + ["%.3f" % x for x in sums] +
                    ["%.2f%%" % (100 * sums[3] / sums[2]) if sums[2] > 0 else "-"])
        out += table(["mesh", "total (s)", "total, --prune (s)", "pipeline (s)", "structure (s)",
                      "structure / pipeline"], rows)
        out.append("")
    return "\n".join(out)


def main():
    p = argparse.ArgumentParser(description="Issue 47's stability criterion for the pruned skeleton and the "
                                "scan of pruning levels; prints a Markdown section of RESULTS.md.")
    p.add_argument("--tool", default=os.path.join(ROOT, "build", "bin", "skeletonize"))
    p.add_argument("--quality", default=os.path.join(ROOT, "build", "bin", "mcs_quality_evaluation"))
    p.add_argument("--data", default=os.path.join(ROOT, "build", "data"))
    p.add_argument("--work", default=os.path.join(ROOT, "build", "structure_benchmark"))
    p.add_argument("--compare", default=os.path.join(ROOT, "..", "shared", "eval", "skelcompare.py"))
    p.add_argument("--levels", default=",".join("%g" % l for l in LEVELS),
                   help="comma-separated volume fractions to scan (0: unpruned)")
    p.add_argument("--meshes", default=" ".join(MESHES), help="quality meshes (names in the data set)")
    p.add_argument("--no-mcf", action="store_true", help="do not run CGAL's MCF")
    p.add_argument("--repeat", type=int, default=3, help="runs per mesh and mode for the time table (0: none)")
    p.add_argument("--reuse", action="store_true",
                   help="read the tool's outputs of an earlier run where newer than the tool and the mesh")
    p.add_argument("--output", help="also write the section into this file, between its markers")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: the section from the last run's results (WORK/results.json)")
    options = p.parse_args()
    options.levels = sorted({float(x) for x in options.levels.split(",")} | {0.0})
    if any(not (0 <= l < 1) for l in options.levels):
        p.error("--levels: every level must be in [0, 1)")
    work = os.path.abspath(options.work)
    os.makedirs(work, exist_ok=True)
    saved = os.path.join(work, "results.json")
    if options.report_only:
        print_section(report(json.load(open(saved)), options), options.output, BEGIN, END)
        return
    compare = Compare(options.compare)
    load = load_average()
    built = os.path.getmtime(options.tool) if os.path.exists(options.tool) else None
    stamp = "%s on %s (the tool built %s), load average before the run: %s" % (
        utc(time.time()), code_label(ROOT), utc(built) if built else "?", load)
    results, times = [], {}
    for name in options.meshes.split():
        path = name if name.endswith(".off") else os.path.join(options.data, "meshes", name + ".off")
        name = os.path.splitext(os.path.basename(path))[0]
        print("== %s" % name, file=sys.stderr)
        start = time.time()
        try:
            results.append(measure_mesh(name, path, options, compare, work))
        except Exception as e:   # a result to report, the run goes on
            print("   failed: %r" % e, file=sys.stderr)
            results.append({"name": name, "levels": {}, "failed": ["the benchmark (%s)" % e]})
        if options.repeat > 0:
            times[name] = measure_time(name, path, options, work)
        print("   %.0f s" % (time.time() - start), file=sys.stderr)
    if built and os.path.getmtime(options.tool) != built:
        print("warning: %s was rebuilt during the run: rerun" % options.tool, file=sys.stderr)
        stamp += "; the tool was rebuilt during the run (%s)" % utc(os.path.getmtime(options.tool))
    stamp += "; load average after the run: " + load_average()
    state = {"stamp": stamp, "levels": options.levels, "results": results, "time": times, "repeat": options.repeat}
    json.dump(state, open(saved, "w"), indent=1)
    print_section(report(state, options), options.output, BEGIN, END)


if __name__ == "__main__":
    main()

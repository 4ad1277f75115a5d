#!/usr/bin/python3
# Input routes benchmark (issue 45, "Skeletons of the meshes people actually have"): the command-line
# tool on the inputs people have rather than on clean closed meshes. A corpus is generated from CGAL's
# closed meshes (deterministic seeds, written under --work, never into git):
#   holes         the faces whose centroid lies within 3 random balls (radius 4% of the diagonal)
#                 removed, with the vertices they leave unused
#   overlap       two copies of the mesh, the second translated by 2/3 of the bounding box along its
#                 longest side (so that the two overlap by a third), or by 1/2 where the surfaces do
#                 not cross at 2/3 (the elephant): two closed shells that cross
#   crack         a slit: in a ball (15% of the diagonal) around a vertex near a random plane through
#                 the centroid, the vertices shared by faces on both sides of the plane are duplicated
#                 and the faces on the negative side use the duplicates (same coordinates)
#   crack_open    the same slit with the duplicates moved 0.3% of the diagonal off the plane, so
#                 that no merging of coincident vertices can close it
#   flipped       10% of the faces (random) with their orientation reversed
#   duplicates    5% of the faces (random) written twice
#   self_intersecting  the vertices within 12% of the diagonal of the vertex farthest from the
#                 centroid (a limb's end) moved by 20% of the diagonal towards the centroid, or by
#                 30, 40, 50% until the surface crosses itself (checked here: edges through triangles)
#   soup          every triangle with its own 3 vertices, the triangles in a random order
#   cloud         20,000 points sampled uniformly on the surface (area-weighted), as .xyz
#   noisy_cloud   the same with Gaussian noise of 0.2% of the diagonal on every coordinate plus 1%
#                 (200) outliers uniform in the bounding box, the points in a random order
# plus files of CGAL's data set that are open, multi-shell or point sets, as they are. With --large:
# the armadillo at Loop level 2 (416k vertices, the scaling series' mesh; subdivided here with CGAL's
# Loop weights) clean and with holes punched, and 1,000,000 points sampled on it.
#
# The tool runs on every input with its default route (`--quiet --json`) under `/usr/bin/time` and a
# timeout. Recorded: the route, the wrap, the times and peak memory, the skeleton's nodes, connected
# components and cycles, whether every input vertex or point is in exactly one node's `vertices`,
# and, for the inputs derived from a closed mesh, the distance to the skeleton of the clean mesh
# (../shared/eval/skelcompare.py beside the repository, or --compare) and whether the cycle count is the same. CGAL's MCF
# (mcs_quality_evaluation --no-robustness, which reads with CGAL's read_polygon_mesh) is timed on
# every mesh input it accepts (closed after that reader, one component).
#
# The alpha trade-off (always run): on CGAL's 16 quality meshes (ALPHA_MESHES), clean, the tool with its
# default route (the direct one, `as_given`) and with `--wrap always --wrap-alpha A` for each A of ALPHAS,
# timed; per mesh and alpha the wrap's vertices and seconds, the wall time, skelcompare's b2b of the
# wrapped skeleton to the direct one and both cycle counts, and a summary per alpha.
#
# usage: input_routes_benchmark.py [--tool build/bin/skeletonize] [--quality build/bin/mcs_quality_evaluation]
#                                  [--data build/data] [--work DIR] [--large] [--timeout S]
#                                  [--compare skelcompare.py] [--output RESULTS.md]
# Prints the Markdown section on stdout; with --output FILE, also writes it into FILE between the
# markers <!-- input routes begin --> and <!-- input routes end --> (replacing what is there, or
# appended at the end). MCS_BENCHMARK_CODE_LABEL names the code measured when the tree is no git
# checkout (as in run_benchmarks.sh).
import argparse
import functools
import json
import os
import re
import signal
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
import benchmark_common  # noqa: E402
from benchmark_common import code_label, load_average, machine, print_section, table, utc, write_off  # noqa: E402
TITLE = "## Input routes: open, multi-shell, soups and point clouds"
BEGIN = "<!-- input routes begin -->"
END = "<!-- input routes end -->"

BASE_MESHES = ["elephant", "armadillo", "man", "hand", "bull", "eight", "knot", "homer"]
DERIVED = ["holes", "overlap", "crack", "crack_open", "flipped", "duplicates", "self_intersecting",
           "soup", "cloud", "noisy_cloud"]
# The alpha trade-off: the clean quality meshes wrapped (--wrap always) at these alphas (fractions of
# the diagonal; 0.01 is the tool's default) against their direct route.
ALPHA_MESHES = ["elephant", "armadillo", "camel", "man", "dino", "elk", "hand", "bull", "cow", "homer", "knot",
                "eight", "bones", "fandisk", "triceratops", "femur"]
ALPHAS = [0.02, 0.01, 0.005]
# CGAL's data set as it is: open meshes, several shells, soups, point sets (path under --data).
DATA_SET_FILES = [
    "meshes/elephant-with-holes.off", "meshes/mesh_with_border.off", "meshes/blobby_3cc.off",
    "meshes/cube-ouvert.off", "meshes/holes.off", "meshes/mech-holes-shark.off", "meshes/head.off",
    "meshes/nefertiti.off", "meshes/hedra_open.off", "meshes/triangular_hole.off",
    "meshes/blobby-shuffled.off", "meshes/tetra_intersected_by_triangle.off", "meshes/b9.ply",
    "meshes/pig.stl", "meshes/sphere.stl",
    "points_3/kitten.xyz", "points_3/kitten.off", "points_3/sphere_20k.xyz", "points_3/sphere_1k.xyz",
    "points_3/oni.ply", "points_3/blobby.xyz", "points_3/hippo1.ply", "points_3/half.xyz",
    "points_3/oneK.xyz", "points_3/b9_training.ply", "points_3/spheres.ply", "points_3/cube.pwn",
]


# === Mesh input and output.
# cached: the report reads the same corpus files several times
read_off = functools.lru_cache(maxsize=4)(benchmark_common.read_off)


def write_xyz(path, P):
    with open(path, "w") as f:
        np.savetxt(f, P, fmt="%.17g")


def diagonal(P):
    return float(np.linalg.norm(P.max(0) - P.min(0)))


def compact(V, F):
    """Drops the vertices no face uses."""
    used = np.unique(F)
    remap = np.full(len(V), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return V[used], remap[F]


def shells(V, F):
    """Connected components of the faces across their edges, the vertices of equal coordinates
    taken as one (so that a soup or an unopened crack counts as the surface it describes, and two
    parts that touch at a vertex count as two)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    _, vid = np.unique(V, axis=0, return_inverse=True)
    G = vid.reshape(-1)[F]
    key = np.sort(np.concatenate([G[:, [0, 1]], G[:, [1, 2]], G[:, [2, 0]]]), axis=1)
    _, edge = np.unique(key, axis=0, return_inverse=True)
    edge = edge.reshape(-1)
    face = np.tile(np.arange(len(F)), 3)
    order = np.argsort(edge, kind="stable")
    e, f = edge[order], face[order]
    same = e[1:] == e[:-1]
    rows, cols = f[:-1][same], f[1:][same]
    count, _ = connected_components(coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(F), len(F))),
                                    directed=False)
    return count


# === Self-intersections.

def segment_triangle(P0, P1, A, B, C):
    """Whether each segment P0P1 crosses its triangle ABC at an interior point of both (rows paired;
    touching, a shared edge or a shared vertex is no crossing)."""
    d = P1 - P0
    e1, e2 = B - A, C - A
    h = np.cross(d, e2)
    a = np.einsum('ij,ij->i', e1, h)
    scale = np.linalg.norm(d, axis=1) * np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)
    ok = np.abs(a) > 1e-12 * scale
    f = 1.0 / np.where(ok, a, 1.0)
    s = P0 - A
    u = f * np.einsum('ij,ij->i', s, h)
    q = np.cross(s, e1)
    v = f * np.einsum('ij,ij->i', d, q)
    t = f * np.einsum('ij,ij->i', e2, q)
    tol = 1e-9
    return ok & (u > tol) & (v > tol) & (u + v < 1 - tol) & (t > tol) & (t < 1 - tol)

def crossing_edges(V, F, return_hits=False):
    """Number of edges of the mesh that cross one of its triangles (a self-intersection or two shells
    that cross), from bounding-sphere pairs: short edges and small triangles through k-d trees, the few
    long ones separately, so that a stretched triangle does not make every pair a candidate."""
    E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    C = V[F].mean(1)
    rt = np.linalg.norm(V[F] - C[:, None], axis=2).max(1)
    M = 0.5 * (V[E[:, 0]] + V[E[:, 1]])
    re = 0.5 * np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    T = 3.0 * max(np.median(rt), np.median(re))
    ts, tl = np.flatnonzero(rt <= T), np.flatnonzero(rt > T)
    es, el = np.flatnonzero(re <= T), np.flatnonzero(re > T)
    Tt = rt[ts].max() if len(ts) else 0.0
    Te = re[es].max() if len(es) else 0.0
    hits = []
    def test(ei, ti):
        share = (F[ti] == E[ei, 0:1]).any(1) | (F[ti] == E[ei, 1:2]).any(1)
        ei, ti = ei[~share], ti[~share]
        h = segment_triangle(V[E[ei, 0]], V[E[ei, 1]], V[F[ti, 0]], V[F[ti, 1]], V[F[ti, 2]])
        hits.append(np.column_stack([ei[h], ti[h]]))
    def query(items, centres, radius, queries, qcentres, qradius, chunk):
        # pairs (query, item) whose bounding spheres may overlap
        if not len(items) or not len(queries):
            return
        tree = cKDTree(centres[items])
        for k in range(0, len(queries), chunk):
            q = queries[k:k + chunk]
            lists = tree.query_ball_point(qcentres[q], qradius[q] + radius)
            qi = np.repeat(q, [len(l) for l in lists])
            if len(qi):
                yield qi, items[np.concatenate([np.asarray(l, dtype=np.int64) for l in lists])]
    for ei, ti in query(ts, C, Tt, es, M, re, 4000):
        test(ei, ti)
    for ei, ti in query(ts, C, Tt, el, M, re, 16):
        test(ei, ti)
    for ti, ei in query(es, M, Te, tl, C, rt, 16):
        test(ei, ti)
    for k in range(0, len(el), 64):          # long edges against large triangles, all pairs
        e = el[k:k + 64]
        ei, ti = np.repeat(e, len(tl)), np.tile(tl, len(e))
        near = np.linalg.norm(M[ei] - C[ti], axis=1) <= re[ei] + rt[ti]
        test(ei[near], ti[near])
    H = np.vstack(hits) if hits else np.zeros((0, 2), np.int64)
    n = len(np.unique(H[:, 0]))
    return (n, E, H) if return_hits else n


# === Loop subdivision (CGAL's Loop_mask_3 weights) of a closed triangle mesh.
def loop_subdivide(V, F):
    nv = len(V)
    he = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])          # half-edge i of face f
    opp = np.concatenate([F[:, 2], F[:, 0], F[:, 1]])                        # the vertex facing it
    key = np.sort(he, axis=1)
    edges, inverse = np.unique(key, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    # edge points: 3/8 (p1 + p2) + 1/8 (f1 + f2)
    E = 3.0 / 8.0 * (V[edges[:, 0]] + V[edges[:, 1]])
    np.add.at(E, inverse, V[opp] / 8.0)
    # vertex points: (1 - Cn) p + Cn / n * sum of the neighbours
    R = np.zeros_like(V)
    n = np.zeros(nv)
    np.add.at(R, edges[:, 0], V[edges[:, 1]])
    np.add.at(R, edges[:, 1], V[edges[:, 0]])
    np.add.at(n, edges[:, 0], 1)
    np.add.at(n, edges[:, 1], 1)
    cn = 5.0 / 8.0 - (3.0 + 2.0 * np.cos(2.0 * np.pi / n)) ** 2 / 64.0
    Vn = (1.0 - cn)[:, None] * V + (cn / n)[:, None] * R
    m = len(F)
    e01, e12, e20 = (inverse[0:m] + nv, inverse[m:2 * m] + nv, inverse[2 * m:3 * m] + nv)
    a, b, c = F[:, 0], F[:, 1], F[:, 2]
    Fn = np.concatenate([np.column_stack([a, e01, e20]), np.column_stack([b, e12, e01]),
                         np.column_stack([c, e20, e12]), np.column_stack([e01, e12, e20])])
    return np.vstack([Vn, E]), Fn


# === The corpus.
def rng_for(name):
    return np.random.default_rng(zlib.crc32(name.encode()))


def punch_holes(V, F, rng, balls=3, radius=0.04):
    d = diagonal(V)
    centres = V[rng.choice(len(V), balls, replace=False)]
    C = V[F].mean(1)
    inside = np.zeros(len(F), dtype=bool)
    for c in centres:
        inside |= np.linalg.norm(C - c, axis=1) < radius * d
    return compact(V, F[~inside])


def overlap(V, F):
    """Two copies, the second translated along the longest side of the box by 2/3 of it (overlap by a
    third), or by 1/2 where the two surfaces do not cross at 2/3."""
    extent = V.max(0) - V.min(0)
    axis = int(np.argmax(extent))
    for fraction, label in ((2.0 / 3.0, "a third"), (0.5, "a half")):
        shift = np.zeros(3)
        shift[axis] = fraction * extent[axis]
        V2, F2 = np.vstack([V, V + shift]), np.vstack([F, F + len(V)])
        crossings = crossing_edges(V2, F2)
        if crossings:
            break
    return V2, F2, shift, "overlap by %s; %d crossing edges" % (label, crossings)


def crack(V, F, rng, gap=0.0, radius=0.15):
    d = diagonal(V)
    normal = rng.normal(size=3)
    normal /= np.linalg.norm(normal)
    centroid = V.mean(0)
    # the slit's centre: a random vertex among those nearest the plane
    near = np.argsort(np.abs((V - centroid) @ normal))[:50]
    centre = V[rng.choice(near)]
    side = (V[F].mean(1) - centroid) @ normal < 0          # faces on the negative side
    in_ball = np.linalg.norm(V - centre, axis=1) < radius * d
    pos_use = np.zeros(len(V), dtype=bool)
    neg_use = np.zeros(len(V), dtype=bool)
    pos_use[F[~side].ravel()] = True
    neg_use[F[side].ravel()] = True
    cut = np.flatnonzero(in_ball & pos_use & neg_use)
    dup = np.full(len(V), -1, dtype=np.int64)
    dup[cut] = len(V) + np.arange(len(cut))
    Fn = F.copy()
    neg = Fn[side]
    moved = dup[neg] >= 0
    neg[moved] = dup[neg][moved]
    Fn[side] = neg
    Vd = V[cut] - gap * d * normal
    return np.vstack([V, Vd]), Fn, len(cut)


def flip(V, F, rng, fraction=0.10):
    Fn = F.copy()
    chosen = rng.choice(len(F), int(round(fraction * len(F))), replace=False)
    Fn[chosen] = Fn[chosen][:, ::-1]
    return V, Fn


def duplicate(V, F, rng, fraction=0.05):
    chosen = rng.choice(len(F), int(round(fraction * len(F))), replace=False)
    return V, np.vstack([F, F[chosen]])


def self_intersect(V, F, radius=0.12):
    """The vertices within radius (of the diagonal) of the vertex farthest from the centroid (a limb's
    end) moved towards the centroid by 20% of the diagonal, or 30%, 40%, 50% until the surface
    crosses itself (a limb's end pushed straight into its own limb can fold inside it like a sock)."""
    d = diagonal(V)
    centroid = V.mean(0)
    tip = V[np.argmax(np.linalg.norm(V - centroid, axis=1))]
    direction = (centroid - tip) / np.linalg.norm(centroid - tip)
    part = np.linalg.norm(V - tip, axis=1) < radius * d
    for shift in (0.2, 0.3, 0.4, 0.5):
        Vn = V.copy()
        Vn[part] += shift * d * direction
        crossings = crossing_edges(Vn, F)
        if crossings:
            break
    return Vn, F, "%d vertices moved by %d%%; %d crossing edges" % (int(part.sum()), round(100 * shift), crossings)


def soup(V, F, rng):
    Fs = F[rng.permutation(len(F))]
    return V[Fs.ravel()], np.arange(3 * len(F)).reshape(-1, 3)


def sample_surface(V, F, n, rng):
    A, B, C = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(B - A, C - A), axis=1)
    f = rng.choice(len(F), n, p=area / area.sum())
    r1, r2 = np.sqrt(rng.random(n))[:, None], rng.random(n)[:, None]
    return (1 - r1) * A[f] + r1 * (1 - r2) * B[f] + r1 * r2 * C[f]


def noisy_cloud(P, V, rng, sigma=0.002, outliers=0.01):
    d = diagonal(V)
    Q = P + rng.normal(scale=sigma * d, size=P.shape)
    lo, hi = V.min(0), V.max(0)
    O = lo + rng.random((int(round(outliers * len(P))), 3)) * (hi - lo)
    R = np.vstack([Q, O])
    return R[rng.permutation(len(R))]


class Case:
    def __init__(self, name, path, kind, base=None, note=""):
        self.name, self.path, self.kind, self.base, self.note = name, path, kind, base, note
        self.file = name.replace("/", "_")   # for the run's output files
        self.compare_mesh = None   # what skelcompare reads for the diagonal
        self.large = False


def build_corpus(data, work, large):
    os.makedirs(os.path.join(work, "corpus"), exist_ok=True)
    corpus = os.path.join(work, "corpus")
    cases = []
    for m in BASE_MESHES:
        src = os.path.join(data, "meshes", m + ".off")
        V, F = read_off(src)
        xyz = os.path.join(corpus, m + "_vertices.xyz")   # the clean mesh's diagonal for skelcompare
        write_xyz(xyz, V)
        crossings = crossing_edges(V, F)
        clean = Case(m, src, "mesh", m, "clean, closed" + ("; %d crossing edges" % crossings if crossings else ""))
        clean.compare_mesh = xyz
        cases.append(clean)
        for d in DERIVED:
            rng = rng_for(m + "/" + d)
            name = m + "_" + d
            path = os.path.join(corpus, name + (".xyz" if d.endswith("cloud") else ".off"))
            note = ""
            if d == "holes":
                Vd, Fd = punch_holes(V, F, rng)
                note = "%d faces removed" % (len(F) - len(Fd))
            elif d == "overlap":
                Vd, Fd, shift, note = overlap(V, F)
            elif d == "crack":
                Vd, Fd, k = crack(V, F, rng)
                note = "a slit: %d vertices duplicated" % k
            elif d == "crack_open":
                Vd, Fd, k = crack(V, F, rng_for(m + "/crack"), gap=0.003)
                note = "the slit, its %d duplicates moved 0.3%%" % k
            elif d == "flipped":
                Vd, Fd = flip(V, F, rng)
                note = "10% of the faces reversed"
            elif d == "duplicates":
                Vd, Fd = duplicate(V, F, rng)
                note = "5% of the faces twice"
            elif d == "self_intersecting":
                Vd, Fd, note = self_intersect(V, F)
            elif d == "soup":
                Vd, Fd = soup(V, F, rng)
                note = "every triangle its own vertices, shuffled"
            if d.endswith("cloud"):
                P = sample_surface(V, F, 20000, rng_for(m + "/cloud"))
                note = "20,000 points on the surface"
                if d == "noisy_cloud":
                    P = noisy_cloud(P, V, rng)
                    note = "20,000 points, noise 0.2%, 1% outliers"
                write_xyz(path, P)
            else:
                write_off(path, Vd, Fd)
            c = Case(name, path, "points" if d.endswith("cloud") else "mesh", m, note)
            c.compare_mesh = xyz
            if d == "overlap":
                c.shift = shift
            cases.append(c)
    for f in DATA_SET_FILES:
        path = os.path.join(data, f)
        if os.path.exists(path):
            note = "data set"
            if path.endswith(".off"):
                try:
                    V, F = read_off(path)
                    if len(F):
                        crossings = crossing_edges(V, F)
                        note += "; %d crossing edges" % crossings if crossings else ""
                except (ValueError, IndexError):
                    pass
            cases.append(Case(f, path, "data set", note=note))
    if large:
        a1 = os.path.join(corpus, "armadillo_loop1.off")
        a2 = os.path.join(corpus, "armadillo_loop2.off")
        if not os.path.exists(a2):
            V, F = read_off(os.path.join(data, "meshes", "armadillo.off"))
            for level in (1, 2):
                V, F = loop_subdivide(V, F)
                print("writing armadillo at Loop level %d (%d vertices)" % (level, len(V)), file=sys.stderr)
                write_off(a2 + ".partial" if level == 2 else a1, V, F)
            os.rename(a2 + ".partial", a2)
        V, F = read_off(a2)
        xyz = os.path.join(corpus, "armadillo_loop2_vertices.xyz")
        if not os.path.exists(xyz):
            write_xyz(xyz, V)
        clean = Case("armadillo_loop2", a2, "mesh", "armadillo_loop2", "clean, closed (Loop level 2)")
        holes = Case("armadillo_loop2_holes", os.path.join(corpus, "armadillo_loop2_holes.off"), "mesh",
                     "armadillo_loop2")
        cloud = Case("armadillo_loop2_cloud_1M", os.path.join(corpus, "armadillo_loop2_cloud_1M.xyz"), "points",
                     "armadillo_loop2", "1,000,000 points on the surface")
        Vh, Fh = punch_holes(V, F, rng_for("armadillo_loop2/holes"))
        holes.note = "%d faces removed" % (len(F) - len(Fh))
        if not os.path.exists(holes.path):
            write_off(holes.path, Vh, Fh)
        if not os.path.exists(cloud.path):
            write_xyz(cloud.path, sample_surface(V, F, 1000000, rng_for("armadillo_loop2/cloud")))
        for c in (clean, holes, cloud):
            c.compare_mesh, c.large = xyz, True
            cases.append(c)
    return cases


# === Runs.
def run_timed(command, timeout, time_file):
    """Runs command under /usr/bin/time in its own process group (killed whole at the timeout); returns
    (exit status, "signal N" or "timeout"; stderr; wall seconds; peak MiB; stdout)."""
    full = ["/usr/bin/time", "-f", "%e %M", "-o", time_file] + command
    start = time.time()
    p = subprocess.Popen(full, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
        status = p.returncode
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        return "timeout", err.decode(errors="replace"), time.time() - start, None, out.decode(errors="replace")
    wall, peak = time.time() - start, None
    try:
        text = open(time_file).read()
        fields = text.split()
        wall, peak = float(fields[-2]), float(fields[-1]) / 1024.0
        signal_line = re.search(r"terminated by signal (\d+)", text)
        if signal_line:
            status = "signal " + signal_line.group(1)
    except (OSError, ValueError, IndexError):
        pass
    return status, err.decode(errors="replace"), wall, peak, out.decode(errors="replace")


def components(nodes, edges):
    ids = {n["id"]: i for i, n in enumerate(nodes)}
    parent = list(range(len(nodes)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for a, b in edges:
        parent[find(ids[a])] = find(ids[b])
    return len({find(i) for i in range(len(nodes))})


def mapping_check(nodes, n):
    count = np.zeros(n, dtype=np.int64)
    outside = 0
    for node in nodes:
        v = np.asarray(node["vertices"], dtype=np.int64)
        bad = (v < 0) | (v >= n)
        outside += int(bad.sum())
        np.add.at(count, v[~bad], 1)
    missing, multiple = int((count == 0).sum()), int((count > 1).sum())
    if not missing and not multiple and not outside:
        return "all", True
    parts = []
    if missing:
        parts.append("%d unmapped" % missing)
    if multiple:
        parts.append("%d in several nodes" % multiple)
    if outside:
        parts.append("%d bad indices" % outside)
    return ", ".join(parts), False


def run_tool(tool, case, work, timeout, extra=(), tag=""):
    """The tool on the case with its default route, or with the options extra (the output files named
    with tag)."""
    out = os.path.join(work, "out", case.file + tag + ".json")
    if os.path.exists(out):
        os.remove(out)
    status, err, wall, peak, _ = run_timed([tool, case.path, "--quiet", "--json", out] + list(extra), timeout,
                                           os.path.join(work, "out", case.file + tag + ".time"))
    r = {"status": status, "wall": wall, "peak": peak, "json": out,
         "error": err.strip().splitlines()[-1] if err.strip() else ""}
    if status == 0 and os.path.exists(out):
        j = json.load(open(out))
        i = j["input"]
        s = j["skeleton"]
        r.update(vertices=i.get("vertices"), faces=i.get("faces"), route=i.get("route"),
                 filled_holes=i.get("filled_holes", 0), wrap=i.get("wrap"), total=j.get("total_seconds"),
                 nodes=len(s["nodes"]), components=components(s["nodes"], s["edges"]),
                 cycles=j["topology"]["cycles"], tunnels=j["topology"].get("tunnels"),
                 homotopic=j["topology"].get("homotopic"))
        # against the file's own count where this script reads it (an STL file has no shared vertices:
        # the indices are those of the tool's reader, which merges the corners)
        n = file_vertices(case)
        r["mapped"], r["mapped_ok"] = mapping_check(s["nodes"], i["vertices"] if n is None else n)
        if n is not None and n != i["vertices"]:
            r["mapped"] += "; the JSON says %d input vertices, the file has %d" % (i["vertices"], n)
            r["mapped_ok"] = False
        r["skeleton"] = s
    return r


def run_mcf(quality, case, work, timeout, faces):
    """CGAL's MCF time from mcs_quality_evaluation --no-robustness, or why it does not run."""
    if case.kind == "points" or case.path.endswith((".xyz", ".pwn")) or faces == 0:
        return "does not run (point cloud)"
    status, err, wall, peak, out = run_timed([quality, "--no-robustness", case.path], timeout,
                                             os.path.join(work, "out", case.file + ".mcf.time"))
    if status == "timeout":
        return "timeout (%d s)" % timeout
    for line in out.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 5:
            continue
        if cells[3] == "MCF":
            return cells[4] if re.match(r"^[0-9.]+$", cells[4]) else "does not run (%s)" % cells[4]
        if cells[1] == "-" and cells[3] == "-":
            why = cells[4]
            if why.endswith("is not closed"):
                why = "open after CGAL's reader"
            elif why.startswith("cannot read"):
                why = "CGAL's reader fails"
            return "does not run (%s)" % why
    if isinstance(status, str):
        return "crash (%s)" % status
    if status != 0:
        return "failed (exit %d)" % status
    return "?"


def skelcompare(compare, mesh, a, b):
    try:
        p = subprocess.run([sys.executable, compare, mesh, a, b], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=600)
    except subprocess.TimeoutExpired:
        return None
    if p.returncode != 0:
        print("skelcompare failed on %s: %s" % (a, p.stderr.decode(errors="replace").strip()[-300:]), file=sys.stderr)
        return None
    return json.loads(p.stdout)


def shifted_reference(reference_json, shift, path):
    """The clean skeleton and its copy translated by shift, as one skeleton JSON."""
    s = json.load(open(reference_json))["skeleton"]
    nodes = [dict(id=n["id"], position=n["position"]) for n in s["nodes"]]
    top = max(n["id"] for n in s["nodes"]) + 1
    nodes += [dict(id=n["id"] + top, position=list(np.asarray(n["position"]) + shift)) for n in s["nodes"]]
    edges = list(s["edges"]) + [[a + top, b + top] for a, b in s["edges"]]
    json.dump({"skeleton": {"nodes": nodes, "edges": edges}}, open(path, "w"))
    return path


def run_alpha(options, data, work):
    """The alpha trade-off runs: per mesh of ALPHA_MESHES the direct route and one wrap per alpha."""
    corpus = os.path.join(work, "corpus")
    os.makedirs(corpus, exist_ok=True)
    os.makedirs(os.path.join(work, "out"), exist_ok=True)
    keep = ("status", "wall", "peak", "error", "vertices", "route", "wrap", "total", "nodes", "components", "cycles",
            "mapped", "mapped_ok")
    results = {}
    for m in ALPHA_MESHES:
        src = os.path.join(data, "meshes", m + ".off")
        if not os.path.exists(src):
            continue
        xyz = os.path.join(corpus, m + "_vertices.xyz")   # skelcompare cannot read every OFF header (dino's COFF)
        write_xyz(xyz, read_off(src)[0])
        case = Case("alpha/" + m, src, "mesh", m)
        case.file = "alpha_" + m
        print("== alpha trade-off: %s" % m, file=sys.stderr)
        direct = run_tool(options.tool, case, work, options.timeout)
        runs = {"direct": {k: direct.get(k) for k in keep}}
        for a in ALPHAS:
            r = run_tool(options.tool, case, work, options.timeout, ["--wrap", "always", "--wrap-alpha", repr(a)],
                         "_alpha%g" % a)
            r["b2b"] = None
            if r["status"] == 0 and direct["status"] == 0:
                c = skelcompare(options.compare, xyz, r["json"], direct["json"])
                if c:
                    r["b2b"] = c["b2b"]
            runs[repr(a)] = dict({k: r.get(k) for k in keep}, b2b=r["b2b"])
            print("   alpha %g: %s %s s" % (a, r["status"], fmt(r["wall"])), file=sys.stderr)
        results[m] = runs
    return results


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def alpha_report(alpha, timeout):
    """The alpha trade-off tables (per mesh, then per alpha) and the runs that went wrong."""
    out = ["### Alpha trade-off: the clean quality meshes wrapped", ""]
    out.append("""On CGAL's %d quality meshes, clean and closed, the tool with its default route (`--quiet --json`:
the direct route, `input.route` `as_given`) and with `--wrap always --wrap-alpha A` for A = %s
(fractions of the bounding-box diagonal; 0.01 is the default), each run timed as above (%d s timeout):
what a wrap costs and how far it moves the skeleton where it is not needed. Columns of the per-mesh
table:
- **input vertices**; **direct route**: the direct run's `input.route`; **direct cycles**: its
  `topology.cycles`; **direct wall (s)**: its whole process, `/usr/bin/time`.
- per alpha A: **wrap vertices** (`input.wrap.vertices`), **wrap (s)** (`input.wrap.seconds`, the
  wrap's own time), **wall (s)** (the whole wrapped run, reading and writing included,
  `/usr/bin/time`), **b2b**: `skelcompare.py`'s b2b of the wrapped skeleton to the direct one (the
  mean symmetric distance between the two sampled skeletons, in %% of the mesh's bounding-box
  diagonal; skelcompare is given the mesh's vertices as `.xyz`), **cycles**: the wrapped run's
  `topology.cycles`, marked * where it differs from the direct run's.

Summary, one row per alpha, over the meshes where both runs succeeded: **mean b2b** (%%);
**b2b > 1%%**: the meshes whose b2b exceeds 1%% of the diagonal; **cycles differ**: the meshes whose
wrapped cycle count differs from the direct one (their names, with wrapped/direct counts); **mean
wrap vertices**, **mean wrap (s)**, **mean wall (s)** (the wrapped run's whole process; the direct
runs' mean wall in the text below).""" % (len(alpha), ", ".join("%g" % a for a in ALPHAS), timeout))
    out.append("")
    header = ["mesh", "input vertices", "direct route", "direct cycles", "direct wall (s)"]
    for a in ALPHAS:
        header += ["%g: %s" % (a, h) for h in ("wrap vertices", "wrap (s)", "wall (s)", "b2b", "cycles")]
    rows, problems = [], []
    for m, runs in alpha.items():
        d = runs["direct"]
        if d["status"] != 0:
            rows.append([m, "-", "exit %s" % d["status"], "-", fmt(d["wall"])] + ["-"] * (5 * len(ALPHAS)))
            problems.append("%s direct: %s" % (m, "timeout" if d["status"] == "timeout" else "exit %s (%s)" % (
                d["status"], d["error"])))
            continue
        cells = [m, str(d["vertices"]), d["route"], str(d["cycles"]), fmt(d["wall"])]
        if d["route"] != "as_given":
            problems.append("%s direct: route %s%s (its row's b2b is to that skeleton)" % (
                m, d["route"], " (%s)" % d["wrap"]["reason"] if d.get("wrap") else ""))
        if not d["mapped_ok"]:
            problems.append("%s direct: input vertices %s" % (m, d["mapped"]))
        for a in ALPHAS:
            r = runs[repr(a)]
            if r["status"] != 0:
                what = "timeout" if r["status"] == "timeout" else "exit %s" % r["status"]
                cells += [what, "-", fmt(r["wall"]), "-", "-"]
                problems.append("%s alpha %g: %s (%s)" % (m, a, what, r["error"] or "no message"))
                continue
            w = r["wrap"] or {}
            cells += [str(w.get("vertices", "-")), fmt(w.get("seconds")), fmt(r["wall"]),
                      fmt(r["b2b"]), str(r["cycles"]) + ("*" if r["cycles"] != d["cycles"] else "")]
            if r["route"] != "wrapped":
                problems.append("%s alpha %g: route %s" % (m, a, r["route"]))
            if not r["mapped_ok"]:
                problems.append("%s alpha %g: input vertices %s" % (m, a, r["mapped"]))
        rows.append(cells)
    out += table(header, rows, 3)
    out.append("")
    summary = []
    for a in ALPHAS:
        ok = [(m, runs["direct"], runs[repr(a)]) for m, runs in alpha.items()
              if runs["direct"]["status"] == 0 and runs[repr(a)]["status"] == 0]
        far = [m for m, d, r in ok if r["b2b"] is not None and r["b2b"] > 1.0]
        differ = ["%s (%d/%d)" % (m, r["cycles"], d["cycles"]) for m, d, r in ok if r["cycles"] != d["cycles"]]
        summary.append(["%g%s" % (a, " (default)" if a == 0.01 else ""), "%d of %d" % (len(ok), len(alpha)),
                        fmt(mean([r["b2b"] for m, d, r in ok])),
                        "%d%s" % (len(far), ": " + ", ".join(far) if far else ""),
                        "%d%s" % (len(differ), ": " + ", ".join(differ) if differ else ""),
                        fmt(mean([(r["wrap"] or {}).get("vertices") for m, d, r in ok]), 0),
                        fmt(mean([(r["wrap"] or {}).get("seconds") for m, d, r in ok])),
                        fmt(mean([r["wall"] for m, d, r in ok]))])
    out += table(["alpha (of the diagonal)", "runs", "mean b2b (%)", "b2b > 1%", "cycles differ (wrapped/direct)",
                  "mean wrap vertices", "mean wrap (s)", "mean wall (s)"], summary, 1)
    out.append("")
    direct = [runs["direct"] for runs in alpha.values() if runs["direct"]["status"] == 0]
    out.append("The direct runs: mean wall %s s over %d meshes." % (fmt(mean([d["wall"] for d in direct])),
                                                                     len(direct)))
    out.append("")
    runs = sum(len(r) for r in alpha.values())
    out.append("Checks of these %d runs (crashes, timeouts, routes, unmapped vertices): %s." % (
        runs, "; ".join(problems) if problems else
        "no crash, no timeout, every direct run `as_given` and every wrapped run `wrapped`, every input "
        "vertex in exactly one node"))
    return out


# === Report.
def fmt(x, digits=2):
    return "-" if x is None else ("%.*f" % (digits, x))


def row(case, r, diag):
    cells = [case.name, case.note]
    if r["status"] != 0:
        what = "timeout (%d s)" % r["timeout"] if r["status"] == "timeout" else "exit %s: %s" % (
            r["status"], r["error"].replace(case.path + ": ", ""))
        return cells + ["-", "-", "-", what] + ["-"] * 8 + [fmt(r["wall"]), fmt(r["peak"], 0), "-", "-", r["mcf"]]
    w = r.get("wrap")
    route = r["route"] + (" (%d)" % r["filled_holes"] if r["route"] == "holes_filled" else "")
    if w:
        route += ": " + w.get("reason", "").replace(case.path + ": ", "")
        for key, what in (("removed_outliers", "outliers removed"), ("dropped_components", "parts left out")):
            if w.get(key):
                route += "; %d %s" % (w[key], what)
    comps = str(r["components"])
    if r.get("ref_components") is not None and r["ref_components"] != r["components"]:
        comps += " (clean: %d)" % r["ref_components"]
    cycles = str(r["cycles"])
    if r.get("ref_cycles") is not None:
        cycles += "" if r["ref_cycles"] == r["cycles"] else " (clean: %d)" % r["ref_cycles"]
    b2b = "-"
    if r.get("b2b") is not None:
        b2b = "%.2f (%.1f)" % (r["b2b"], r["hausdorff"])
    return cells + [str(r["vertices"]), str(r["faces"]), "-" if r.get("shells") is None else str(r["shells"]), route,
                    fmt(100.0 * w["alpha"] / diag, 2) if w and diag else "-", str(w["vertices"]) if w else "-",
                    fmt(w["seconds"]) if w else "-", fmt(r["total"]), str(r["nodes"]), comps, cycles, b2b,
                    fmt(r["wall"]), fmt(r["peak"], 0), r["mapped"], r["same_cycles"], r["mcf"]]


HEADER = ["case", "made by", "input vertices", "input faces", "shells", "route", "wrap alpha (% diag)", "wrap vertices",
          "wrap (s)", "tool total (s)", "nodes", "components", "cycles", "b2b to clean (max)", "wall (s)",
          "peak (MiB)", "vertices mapped", "same cycles", "CGAL MCF (s)"]


def report(cases, results, stamp, options, alpha=None):
    out = [TITLE, ""]
    out.append("""`input_routes_benchmark.py` (run by `run_benchmarks.sh`; `--input-routes-only` for this
section alone) runs the command-line tool with its default route (`skeletonize INPUT --quiet --json
OUT`, `--wrap auto`) on a corpus generated from CGAL's closed meshes (deterministic seeds, under the
build folder) and on open, multi-shell and point-set files of CGAL's data set, each run timed under
`/usr/bin/time` with a %d s timeout. How each case is made (the script's header says it exactly):
`holes`: the faces in 3 random balls of 4%% of the diagonal removed; `overlap`: two copies, the
second translated by 2/3 of the box's longest side (overlap by a third), or by 1/2 where the
surfaces do not cross at 2/3; `crack`: a slit, the vertices shared across a random plane within a
ball of 15%% of the diagonal duplicated (same coordinates); `crack_open`: the same slit with its
duplicates moved 0.3%% of the diagonal off the plane; `flipped`: 10%% of the faces reversed;
`duplicates`: 5%% of the faces written twice; `self_intersecting`: the vertices within 12%% of the
diagonal of the vertex farthest from the centroid (a limb's end) moved towards the centroid by 20%%
of the diagonal, or 30, 40, 50%% until the surface crosses itself; `soup`: every triangle with its
own 3 vertices, the triangles shuffled; `cloud`: 20,000 points uniform on the surface
(area-weighted), as `.xyz`; `noisy_cloud`: the same points with Gaussian noise of 0.2%% of the
diagonal per coordinate plus 1%% (200) outliers uniform in the bounding box. "crossing edges"
(counted here): edges of the file that cross one of its triangles, i.e. a self-intersection, or two
shells that cross.""" % options.timeout)
    if options.large:
        out.append("")
        out.append("""With `--large`: the armadillo at Loop level 2 (416k vertices, the scaling series' mesh,
subdivided here with CGAL's Loop weights), clean and with holes punched as above, and 1,000,000
points sampled on it (the last rows).""")
    out.append("")
    out.append("- Machine: " + machine())
    out.append("")
    out.append("Measured " + stamp + ".")
    out.append("")
    out.append("""Columns:
- **made by**: what was done to the clean mesh, or "data set" for a file of CGAL's data set as it is.
- **input vertices / faces**: as the tool read the file (the JSON's `input`); a point cloud has 0
  faces. **shells**: connected components of the file's faces across their edges, counted here with
  the vertices of equal coordinates taken as one (a soup or an unopened crack counts as the surface
  it describes; two parts that touch at a vertex count as two).
- **route**: the JSON's `input.route`: `as_given` (used as it is, after the reader's repairs),
  `holes_filled` (the number of holes filled in parentheses), `shells_united` (shells that cross or
  nest, united into one surface), `wrapped` (CGAL's alpha wrap, with the tool's reason, and the
  outliers it removed or the small parts it left out, if any).
- **wrap alpha**: the wrap's alpha in % of the input's bounding-box diagonal (computed here from the
  file's vertices or points); **wrap vertices**: the wrap's vertices; **wrap (s)**: the wrap's own time
  (`input.wrap.seconds`).
- **tool total (s)**: the JSON's `total_seconds`; **wall (s)** and **peak (MiB)**: the whole process
  (reading and writing included), `/usr/bin/time -f "%e %M"`.
- **nodes**; **components**: connected components of the skeleton graph, counted here from the
  JSON's edges; **cycles**: the JSON's `topology.cycles` (E - V + C); in parentheses the clean mesh's
  value where it differs.
- **b2b to clean (max)**: for a case made from a closed mesh, `skelcompare.py`'s b2b, the mean
  symmetric distance between the case's sampled skeleton and the clean mesh's (the clean mesh through
  the direct route, first row of each group), in % of the clean mesh's bounding-box diagonal; in
  parentheses the larger one-sided Hausdorff distance. For `overlap` the reference is the clean
  skeleton plus its translated copy; the union is one solid, so one component is expected, and its
  cycles need not be the sum of the copies' (the overlap can open or close loops).
- **vertices mapped**: "all" when every input vertex (or point) index of the file is in exactly one
  node's `vertices`, otherwise how many are in none or in several (an STL file shares no vertices:
  there the indices are those of the tool's reader, which merges equal corners).
- **same cycles**: the cycle count equals the clean mesh's (n/a for overlap and the data set).
- **CGAL MCF (s)**: the time of CGAL's `Mean_curvature_flow_skeletonization` in
  `mcs_quality_evaluation --no-robustness`, which reads the file with CGAL's `read_polygon_mesh()` and
  runs MCF on a closed mesh of one component; otherwise why it does not run (CGAL's reader fails, the
  mesh is open after it, several components, a point cloud).""")
    out.append("")
    out.append("| " + " | ".join(HEADER) + " |")
    out.append("|" + "|".join("---" if i < 2 or h in ("route", "vertices mapped", "same cycles") else "---:"
                             for i, h in enumerate(HEADER)) + "|")
    for case in cases:
        out.append("| " + " | ".join(row(case, results[case.name], results[case.name]["diag"])) + " |")
    out.append("")
    # Targets and anomalies.
    out.append("Targets (issue 45):")
    out.append("")
    clouds = [c for c in cases if c.name.endswith("_cloud") and not c.large]
    ok = [results[c.name] for c in clouds if results[c.name]["status"] == 0]
    if clouds:
        worst = max(ok, key=lambda r: r["wall"]) if ok else None
        met = len(ok) == len(clouds) and all(r["wall"] < 2.0 for r in ok)
        out.append("- a 20k-point cloud under 2 s: %s; wall time over the %d clouds (clean and noisy) %s-%s s "
                   "(tool total %s-%s s)%s" % (
                       "met" if met else "missed", len(clouds),
                       fmt(min(r["wall"] for r in ok)) if ok else "-", fmt(worst["wall"]) if ok else "-",
                       fmt(min(r["total"] for r in ok)) if ok else "-", fmt(max(r["total"] for r in ok)) if ok else "-",
                       "" if met else "; over 2 s or failed: " + ", ".join(
                           c.name for c in clouds if results[c.name]["status"] != 0 or results[c.name]["wall"] >= 2.0)))
    big = [c for c in cases if c.name == "armadillo_loop2_holes"]
    if big:
        r = results[big[0].name]
        if r["status"] == 0:
            out.append("- the 416k-vertex open armadillo under 10 s: %s; %s s wall, %s s tool total, %s MiB" % (
                "met" if r["wall"] < 10.0 else "missed", fmt(r["wall"]), fmt(r["total"]), fmt(r["peak"], 0)))
        else:
            out.append("- the 416k-vertex open armadillo under 10 s: missed (%s)" % (r["error"] or r["status"]))
    else:
        out.append("- the 416k-vertex open armadillo under 10 s: not measured (run with `--large`)")
    for name, what in (("armadillo_loop2", "the same mesh closed (direct route)"),
                       ("armadillo_loop2_cloud_1M", "1,000,000 points sampled on it (no target)")):
        if name in results and results[name]["status"] == 0:
            r = results[name]
            w = r.get("wrap") or {}
            out.append("- %s: %s s wall, %s s tool total%s, %s MiB" % (
                what, fmt(r["wall"]), fmt(r["total"]), ", of which %s s the wrap" % fmt(w["seconds"]) if w else "",
                fmt(r["peak"], 0)))
    out.append("")
    problems, differs, apart = [], [], []
    for case in cases:
        r = results[case.name]
        if r["status"] == "timeout":
            problems.append("%s: timeout after %d s" % (case.name, options.timeout))
        elif r["status"] != 0:
            if r["status"] != 3:
                problems.append("%s: exit %s (%s)" % (case.name, r["status"], r["error"] or "no message"))
            continue
        else:
            if not r["mapped_ok"]:
                problems.append("%s: input vertices %s" % (case.name, r["mapped"]))
            if r.get("ref_components") is not None and r["components"] != r["ref_components"]:
                if r.get("shells") is not None and r["shells"] > r["ref_components"] and r["components"] <= r["shells"]:
                    # the change made the input fall apart (a ball cut a foot off): no more parts than shells
                    apart.append("%s (%d components, %d shells)" % (case.name, r["components"], r["shells"]))
                else:
                    problems.append("%s: %d skeleton components, the clean mesh's %d (the input has %s shells)" % (
                        case.name, r["components"], r["ref_components"], r.get("shells") or "-"))
            if case.name.endswith("_overlap") and r["components"] != 1:
                problems.append("%s: %d skeleton components for one solid" % (case.name, r["components"]))
            if r.get("homotopic") is False:
                problems.append("%s: the tool says the skeleton is not homotopic (%s tunnels, %d cycles)" % (
                    case.name, r.get("tunnels"), r["cycles"]))
            if r.get("same_cycles") == "no":
                differs.append("%s (%d, clean %d)" % (case.name, r["cycles"], r["ref_cycles"]))
    ran = [results[c.name] for c in cases if results[c.name]["status"] == 0]
    routes = {}
    for r in ran:
        routes[r["route"]] = routes.get(r["route"], 0) + 1
    out.append("Routes taken: " + ", ".join("%s %d" % kv for kv in sorted(routes.items())) +
               " (of %d inputs; %d refused or failed)." % (len(cases), len(cases) - len(ran)))
    same = {}
    for case in cases:
        r = results[case.name]
        if case.base and case.name != case.base and r.get("b2b") == 0.0 and r.get("ref_cycles") is not None \
                and r["nodes"] == results[case.base]["nodes"]:
            kind = case.name[len(case.base) + 1:]
            same[kind] = same.get(kind, 0) + 1
    if same:
        out.append("")
        out.append("Exactly the clean mesh's skeleton (b2b 0.00, the same node count): " + ", ".join(
            "%s on %d of %d meshes" % (k, n, len(BASE_MESHES)) for k, n in sorted(same.items())) +
            " (the reader's repairs give back the clean mesh).")
    out.append("")
    out.append("Checks (crashes, timeouts, unmapped vertices, components): %s." % (
        "; ".join(problems) if problems else
        "no crash, no timeout, every input vertex and point in exactly one node, the components as expected"))
    if apart:
        out.append("")
        out.append("Components other than the clean mesh's where the change cut the input into shells (as "
                   "many components as shells or fewer, as expected): " + ", ".join(apart) + ".")
    out.append("")
    out.append("Cycle count other than the clean mesh's: %s." % (", ".join(differs) if differs else "none"))
    exits3 = [c.name for c in cases if results[c.name]["status"] == 3]
    if exits3:
        out.append("")
        out.append("Refused with exit status 3 (input the tool cannot process; its reason in the table): " +
                   ", ".join(exits3) + ".")
    if alpha:
        out.append("")
        out += alpha_report(alpha, options.timeout)
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description="The command-line tool on open meshes, crossing shells, cracks, "
                                "soups and point clouds (issue 45); prints a Markdown section of RESULTS.md.")
    p.add_argument("--tool", default=os.path.join(ROOT, "build", "bin", "skeletonize"))
    p.add_argument("--quality", default=os.path.join(ROOT, "build", "bin", "mcs_quality_evaluation"))
    p.add_argument("--data", default=os.path.join(ROOT, "build", "data"))
    p.add_argument("--work", default=os.path.join(ROOT, "build", "input_routes"))
    # the scorer of the project's shared folder, beside the repository
    p.add_argument("--compare", default=os.path.join(ROOT, "..", "shared", "eval", "skelcompare.py"))
    p.add_argument("--large", action="store_true")
    p.add_argument("--timeout", type=int, default=300)
    p.add_argument("--output", help="also write the section into this file, between its markers")
    p.add_argument("--report-only", action="store_true",
                   help="run nothing: the section from the last run's results (WORK/results.json)")
    options = p.parse_args()
    work = os.path.abspath(options.work)
    os.makedirs(os.path.join(work, "out"), exist_ok=True)
    saved = os.path.join(work, "results.json")
    if options.report_only:
        state = json.load(open(saved))
        cases = []
        for c in state["cases"]:
            case = Case(c["name"], c["path"], c["kind"], c["base"], c["note"])
            case.large = c["large"]
            cases.append(case)
        options.large, options.timeout = state["large"], state["timeout"]
        for case in cases:   # counted here, cheap: recounted with this version of the script
            r = state["results"][case.name]
            r["shells"] = input_shells(case) if r.get("faces") != 0 and case.kind != "points" else None
        print_section(report(cases, state["results"], state["stamp"], options, state.get("alpha")), options.output, BEGIN, END)
        return

    load = load_average()
    built = os.path.getmtime(options.tool) if os.path.exists(options.tool) else None
    stamp = "%s on %s (the tool built %s), load average before the run: %s" % (
        utc(time.time()), code_label(ROOT), utc(built) if built else "?", load)
    cases = build_corpus(options.data, work, options.large)
    results = {}
    for case in cases:
        print("== %s" % case.name, file=sys.stderr)
        r = run_tool(options.tool, case, work, options.timeout)
        r["timeout"] = options.timeout
        r["mcf"] = run_mcf(options.quality, case, work, options.timeout, r.get("faces"))
        r["shells"] = input_shells(case) if r.get("faces") != 0 and case.kind != "points" else None
        # the input's diagonal (the wrap's alpha is relative to it)
        r["diag"] = None
        if r["status"] == 0:
            r["diag"] = input_diagonal(case)
        reference = results.get(case.base) if case.base else None
        if case.base and case.name != case.base and reference and reference["status"] == 0 and r["status"] == 0:
            ref_json = reference["json"]
            r["ref_cycles"], r["ref_components"] = reference["cycles"], reference["components"]
            if case.name.endswith("_overlap"):
                ref_json = shifted_reference(ref_json, case.shift, os.path.join(work, "out", case.name + ".reference.json"))
                r["ref_cycles"], r["ref_components"] = None, None
                r["same_cycles"] = "n/a"
            else:
                r["same_cycles"] = "yes" if r["cycles"] == reference["cycles"] else "no"
            c = skelcompare(options.compare, case.compare_mesh, r["json"], ref_json)
            if c:
                r["b2b"], r["hausdorff"] = c["b2b"], max(c["gt_to_ours_max"], c["ours_to_gt_max"])
        else:
            r["same_cycles"] = "-" if case.name == case.base else "n/a"
        r.pop("skeleton", None)
        results[case.name] = r
        print("   %s %s %s" % (r["status"], r.get("route"), r["mcf"]), file=sys.stderr)
    alpha = run_alpha(options, options.data, work)
    if built and os.path.getmtime(options.tool) != built:
        print("warning: %s was rebuilt during the run: rerun" % options.tool, file=sys.stderr)
        stamp += "; the tool was rebuilt during the run (%s)" % utc(os.path.getmtime(options.tool))
    stamp += "; load average after the run: " + load_average()
    state = {"stamp": stamp, "large": options.large, "timeout": options.timeout, "results": results, "alpha": alpha,
             "cases": [dict(name=c.name, path=c.path, kind=c.kind, base=c.base, note=c.note, large=c.large)
                       for c in cases]}
    json.dump(state, open(saved, "w"), indent=1)
    print_section(report(cases, results, stamp, options, alpha), options.output, BEGIN, END)


_diagonals = {}


def input_diagonal(case):
    """Bounding-box diagonal of the input file's vertices or points."""
    if case.path in _diagonals:
        return _diagonals[case.path]
    P = None
    try:
        if case.path.endswith(".xyz"):
            P = np.loadtxt(case.path, usecols=(0, 1, 2))
        elif case.path.endswith(".off"):
            P = read_off(case.path)[0]
    except (OSError, ValueError, IndexError):
        P = None
    if P is None:
        P = other_points(case.path)
    d = diagonal(P) if P is not None and len(P) else None
    _diagonals[case.path] = d
    return d


def file_vertices(case):
    """Vertices or points in an OFF, XYZ or PLY file (None for other formats)."""
    try:
        if case.path.endswith(".off"):
            return len(read_off(case.path)[0])
        if case.path.endswith(".xyz"):
            with open(case.path) as f:
                return sum(1 for line in f if line.strip() and not line.lstrip().startswith("#"))
        if case.path.endswith(".ply"):
            P = other_points(case.path)
            return None if P is None else len(P)
    except (OSError, ValueError, IndexError):
        return None
    return None


def input_shells(case):
    """Shells of a mesh file (OFF or STL; None for other formats)."""
    try:
        if case.path.endswith(".off"):
            V, F = read_off(case.path)
        elif case.path.endswith(".stl"):
            V = other_points(case.path)
            F = np.arange(len(V)).reshape(-1, 3)
        else:
            return None
    except (OSError, ValueError, IndexError):
        return None
    return shells(V, F) if len(F) else None


def other_points(path):
    """Vertices of a PLY (ASCII or binary) or STL (ASCII or binary) file."""
    try:
        b = open(path, "rb").read()
        if path.endswith(".ply"):
            end = b.index(b"end_header") + len(b"end_header")
            end += 2 if b[end:end + 2] == b"\r\n" else 1   # one line end: binary data may begin with 0x0a
            head = b[:end].decode("latin-1").split("\n")
            fmt_ = [l.split()[1] for l in head if l.startswith("format")][0]
            props, nv, in_vertex = [], 0, False
            for l in head:
                t = l.split()
                if t[:2] == ["element", "vertex"]:
                    nv, in_vertex = int(t[2]), True
                elif t and t[0] == "element":
                    in_vertex = False
                elif in_vertex and t and t[0] == "property":
                    props.append((t[2], t[1]))
            if fmt_ == "ascii":
                rows = b[end:].decode().split("\n")[:nv]
                return np.array([[float(x) for x in r.split()[:3]] for r in rows])
            sizes = {"float": "f4", "float32": "f4", "double": "f8", "float64": "f8", "uchar": "u1",
                     "uint8": "u1", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4", "short": "i2",
                     "ushort": "u2", "char": "i1", "int8": "i1"}
            e = "<" if "little" in fmt_ else ">"
            a = np.frombuffer(b, dtype=np.dtype([(n, e + sizes[t]) for n, t in props]), count=nv, offset=end)
            return np.stack([a["x"], a["y"], a["z"]], 1).astype(float)
        if path.endswith(".stl"):
            if b[:5] == b"solid" and b"facet" in b[:1000]:
                return np.array([[float(x) for x in l.split()[1:4]] for l in b.decode(errors="replace").splitlines()
                                 if l.strip().startswith("vertex")])
            n = int(np.frombuffer(b, dtype="<u4", count=1, offset=80)[0])
            a = np.frombuffer(b, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("c", "<u2")]), count=n,
                              offset=84)
            return a["v"].reshape(-1, 3).astype(float)
    except (OSError, ValueError, IndexError, KeyError):
        return None
    return None


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
# Checks the outputs of one `skeletonize` run; exits non-zero with a reason when a property fails.
# Usage: check_outputs.py JSON INPUT_VERTICES [--components C] [--cycles L] [--converged true|false]
#          [--csv FILE] [--obj FILE] [--polylines FILE] [--contracted FILE INPUT_FACES] [--svg FILE]
#          [--same-node A B]... [--refined true|false] [--tunnels T] [--homotopic true|false]
#          [--parameter GROUP.NAME VALUE]...  (e.g. --parameter skeletonization.node_spacing 2)
#          [--branches N] [--joints N] [--removed-branches N] [--root NODE] [--swc FILE] [--bvh FILE]
# Every run: the structure (skeleton.branches, skeleton.root, pruning, bone_skeleton) is consistent
# with the skeleton's nodes and edges.
import json
import math
import sys
import xml.etree.ElementTree as ET

TOP_KEYS = {"parameters", "input", "contraction", "skeleton", "pruning", "bone_skeleton", "surgery", "refinement", "topology",
            "structure_seconds", "total_seconds"}
KEYS = {
    "input": {"path", "vertices", "faces", "route", "filled_holes"},
    "contraction": {"iterations", "volume_ratio", "converged", "on_proxy", "seconds"},
    "skeleton": {"nodes", "edges", "branches", "root"},
    "pruning": {"applied", "volume_fraction", "max_branches", "removed_branches", "removed_nodes", "total_volume"},
    "bone_skeleton": {"root", "angle_degrees", "joints"},
    "surgery": {"on_proxy", "seconds"},
    "refinement": {"seconds", "merged_spurs", "junction_merges", "joined_chain_nodes", "region_slices", "nodes_moved_inside",
                   "medially_centred", "centred_terminals", "merged_branches", "merged_branch_nodes", "edge_splits"},
    "topology": {"tunnels", "cycles", "homotopic"},
}
NODE_KEYS = {"id", "position", "vertices", "radius"}
# parameters: every field of CGAL::Mesh_contraction_skeletonization_options and of
# CGAL::Skeletonizable_mesh_options, by their names, and the tool's own skip_refinement
PARAMETER_KEYS = {
    "skeletonization": {
        "attraction_weight", "contraction_strength", "initial_contraction_weight", "contraction_weight_growth",
        "volume_ratio_threshold", "max_iterations", "proxy_vertex_count", "proxy_adapts_to_thickness",
        "contract_at_full_resolution", "shape_weight", "sampling_weight", "junction_merge_ratio",
        "centre_at_boundary_loops", "split_edges_leaving_the_mesh", "slice_long_regions", "node_spacing",
        "merge_small_terminal_nodes", "centre_terminal_nodes", "centre_nodes_on_medial_axis",
        "merge_branches_inside_junction_balls", "merge_flush_branches", "merge_round_ends",
        "collapse_round_components", "parallel"},
    "input": {"wrap", "relative_alpha", "relative_offset", "remove_outliers", "fill_holes", "repair"},
}
# input.wrap: present exactly when the input was wrapped
WRAP_KEYS = {"reason", "alpha", "offset", "vertices", "faces", "removed_outliers", "dropped_components",
             "dropped_cavities", "largest_mapping_distance", "seconds"}


def fail(message):
    print("check_outputs: " + message)
    sys.exit(1)


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def components_and_cycles(n, edges):
    parent = list(range(n))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in edges:
        parent[find(a)] = find(b)
    c = len({find(i) for i in range(n)})
    return c, len(edges) - n + c


def check_structure(doc, nodes, edges):
    """Branches partition the edges into chains between nodes of degree != 2; the root is a node; the
    bone skeleton is a tree of distinct nodes, parents first, at the nodes' positions."""
    s, n = doc["skeleton"], len(nodes)
    degree = [0] * n
    for a, b in edges:
        degree[a] += 1
        degree[b] += 1
    edge_set = {tuple(sorted(e)) for e in edges}
    covered = []
    for k, branch in enumerate(s["branches"]):
        if set(branch) != {"id", "nodes", "length", "volume", "path_volume", "is_cycle"} or branch["id"] != k:
            fail("branch %d: %s" % (k, sorted(branch)))
        chain = branch["nodes"]
        if not chain or not all(isinstance(x, int) and 0 <= x < n for x in chain):
            fail("branch %d nodes %s" % (k, chain))
        # r^3 in the input's unit overflows for radii above 1e102 (the JSON says null), and so does the total
        volume_ok = (finite(branch["volume"]) and branch["volume"] >= 0) or (branch["volume"] is None and doc["pruning"]["total_volume"] is None)
        if not volume_ok or not all(finite(branch[x]) and branch[x] >= 0 for x in ("length", "path_volume")):
            fail("branch %d numbers %s" % (k, branch))
        for a, b in zip(chain, chain[1:]):
            if tuple(sorted((a, b))) not in edge_set:
                fail("branch %d: %d-%d is no edge" % (k, a, b))
            covered.append(tuple(sorted((a, b))))
        if any(degree[x] != 2 for x in chain[1:-1]):
            fail("branch %d passes a node of degree != 2: %s" % (k, chain))
        if len(chain) > 1 and not branch["is_cycle"] and (degree[chain[0]] == 2 or degree[chain[-1]] == 2):
            fail("branch %d ends at a node of degree 2: %s" % (k, chain))
    if sorted(covered) != sorted(edge_set):
        fail("the branches cover %d edges, the skeleton has %d (each edge must be in one branch)" % (len(covered), len(edge_set)))
    if not isinstance(s["root"], int) or not 0 <= s["root"] < n:
        fail("skeleton.root %r" % s["root"])
    p = doc["pruning"]
    if not isinstance(p["applied"], bool) or not 0 <= p["volume_fraction"] < 1 or p["removed_nodes"] < p["removed_branches"]:
        fail("pruning %s" % p)
    if p["max_branches"] is not None and p["max_branches"] < 1:
        fail("pruning.max_branches %r" % p["max_branches"])
    b = doc["bone_skeleton"]
    joints = b["joints"]
    if b["root"] != 0 or not joints or joints[0]["parent"] is not None or joints[0]["node"] != s["root"]:
        fail("bone_skeleton root %s, first joint %s, skeleton.root %s" % (b["root"], joints[:1], s["root"]))
    seen_nodes = set()
    for j, joint in enumerate(joints):
        if set(joint) != {"id", "node", "position", "parent"} or joint["id"] != j:
            fail("joint %d: %s" % (j, joint))
        if j > 0 and not (isinstance(joint["parent"], int) and 0 <= joint["parent"] < j):
            fail("joint %d has parent %r (parents come first)" % (j, joint["parent"]))
        if not 0 <= joint["node"] < n or joint["node"] in seen_nodes:
            fail("joint %d at node %r" % (j, joint["node"]))
        seen_nodes.add(joint["node"])
        if any(abs(x - y) > 1e-9 * (1 + abs(y)) for x, y in zip(joint["position"], nodes[joint["node"]]["position"])):
            fail("joint %d is not at its node's position" % j)
    return joints


def read_swc(path):
    rows = []
    for line in open(path):
        if line.strip() and not line.startswith("#"):
            t = line.split()
            if len(t) != 7:
                fail("swc: line %r has %d fields" % (line, len(t)))
            rows.append((int(t[0]), int(t[1]), float(t[2]), float(t[3]), float(t[4]), float(t[5]), int(t[6])))
    cycle_edges = [l.split()[3:5] for l in open(path) if l.startswith("# cycle edge")]
    return rows, cycle_edges


def read_bvh_joints(path):
    """(name, absolute offset) per JOINT/ROOT and the frame count; offsets summed along the hierarchy."""
    tokens = open(path).read().split()
    if tokens[0] != "HIERARCHY":
        fail("bvh: starts with %r" % tokens[0])
    joints, stack, i, pending = [], [], 1, None
    while tokens[i] != "MOTION":
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            pending = tokens[i + 1]
            i += 2
        elif t == "End":
            pending = None
            i += 2
        elif t == "{":
            stack.append(pending)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            offset = [float(x) for x in tokens[i + 1:i + 4]]
            parent = [j for j in joints if j[0] == stack[-2]] if len(stack) > 1 else []
            base = parent[0][1] if parent else [0., 0., 0.]
            if stack[-1] is not None:
                joints.append((stack[-1], [base[k] + offset[k] for k in range(3)], stack[-2] if len(stack) > 1 else None))
            i += 4
        elif t == "CHANNELS":
            i += 2 + int(tokens[i + 1])
        else:
            fail("bvh: unexpected %r" % t)
    if stack:
        fail("bvh: unbalanced braces")
    frames = int(tokens[tokens.index("Frames:") + 1])
    # the first frame's first values are the root's position channels (its OFFSET may be 0)
    first = [float(x) for x in tokens[tokens.index("Time:") + 2:tokens.index("Time:") + 5]]
    joints = [(name, [p[k] + first[k] for k in range(3)], parent) for name, p, parent in joints]
    return joints, frames


def main(argv):
    doc = json.load(open(argv[0]))
    nv = int(argv[1])
    opts = argv[2:]
    if set(doc) != TOP_KEYS:
        fail("top-level keys %s" % sorted(doc))
    for k, keys in KEYS.items():
        if set(doc[k]) - {"wrap"} != keys:
            fail("keys of %s: %s" % (k, sorted(doc[k])))
    parameters = doc["parameters"]
    if set(parameters) != set(PARAMETER_KEYS) | {"skip_refinement"} or not isinstance(parameters["skip_refinement"], bool):
        fail("parameters: %s" % sorted(parameters))
    for k, keys in PARAMETER_KEYS.items():
        if set(parameters[k]) != keys:
            fail("keys of parameters.%s: %s" % (k, sorted(set(parameters[k]) ^ keys)))
        if not all(isinstance(v, (bool, str)) or finite(v) for v in parameters[k].values()):
            fail("parameters.%s: %s" % (k, parameters[k]))
    route = doc["input"]["route"]
    if route not in ("as_given", "holes_filled", "shells_united", "wrapped"):
        fail("input.route = %r" % route)
    if ("wrap" in doc["input"]) != (route == "wrapped"):
        fail("input.wrap present: %s, route %s" % ("wrap" in doc["input"], route))
    if route == "wrapped":
        w = doc["input"]["wrap"]
        if set(w) != WRAP_KEYS:
            fail("keys of input.wrap: %s" % sorted(w))
        if not (finite(w["alpha"]) and w["alpha"] > 0 and finite(w["offset"]) and w["offset"] > 0 and w["vertices"] > 0):
            fail("input.wrap: %s" % w)
    if doc["input"]["vertices"] != nv:
        fail("input.vertices = %s, expected %d" % (doc["input"]["vertices"], nv))
    c = doc["contraction"]
    if not isinstance(c["converged"], bool) or not isinstance(c["iterations"], int) or c["iterations"] < 1:
        fail("bad contraction block %s" % c)
    if not isinstance(c["on_proxy"], bool) or not isinstance(doc["surgery"]["on_proxy"], bool):
        fail("on_proxy is no boolean: %s, %s" % (c, doc["surgery"]))
    if c["on_proxy"] and not doc["surgery"]["on_proxy"]:
        fail("the contraction ran on a proxy and the surgery did not")
    for x in (c["volume_ratio"], c["seconds"], doc["surgery"]["seconds"], doc["refinement"]["seconds"], doc["total_seconds"]):
        if not finite(x) or x < 0:
            fail("non-finite or negative number %r" % x)
    counts = {k: v for k, v in doc["refinement"].items() if k != "seconds"}
    if not all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in counts.values()):
        fail("bad refinement counts %s" % counts)
    nodes = doc["skeleton"]["nodes"]
    if not nodes:
        fail("no skeleton node")
    seen = [0] * nv
    node_of = [-1] * nv
    for i, node in enumerate(nodes):
        if set(node) != NODE_KEYS:
            fail("node keys %s" % sorted(node))
        if node["id"] != i:
            fail("node %d has id %s" % (i, node["id"]))
        if len(node["position"]) != 3 or not all(finite(x) for x in node["position"]):
            fail("node %d position %s" % (i, node["position"]))
        if not finite(node["radius"]) or node["radius"] < 0:
            fail("node %d radius %s" % (i, node["radius"]))
        for v in node["vertices"]:
            if not isinstance(v, int) or v < 0 or v >= nv:
                fail("node %d lists vertex %r, not an input vertex (0..%d)" % (i, v, nv - 1))
            seen[v] += 1
            node_of[v] = i
    bad = [v for v in range(nv) if seen[v] != 1]
    if bad:
        fail("input vertices not in exactly one node: %s (counts %s)" % (bad[:10], [seen[v] for v in bad[:10]]))
    edges = doc["skeleton"]["edges"]
    pairs = set()
    for e in edges:
        if len(e) != 2 or not all(isinstance(x, int) and 0 <= x < len(nodes) for x in e) or e[0] == e[1]:
            fail("bad edge %s" % e)
        key = tuple(sorted(e))
        if key in pairs:
            fail("parallel edge %s" % e)
        pairs.add(key)
    comps, cycles = components_and_cycles(len(nodes), edges)
    joints = check_structure(doc, nodes, edges)
    t = doc["topology"]
    if t["cycles"] != cycles or t["homotopic"] != (t["cycles"] == t["tunnels"]) or t["tunnels"] < 0:
        fail("topology block %s, but the edges have %d independent cycles" % (t, cycles))

    i = 0
    while i < len(opts):
        o = opts[i]
        if o == "--components":
            if comps != int(opts[i + 1]):
                fail("%d skeleton components, expected %s" % (comps, opts[i + 1]))
            i += 2
        elif o == "--cycles":
            if cycles != int(opts[i + 1]):
                fail("%d independent cycles, expected %s" % (cycles, opts[i + 1]))
            i += 2
        elif o == "--tunnels":
            if t["tunnels"] != int(opts[i + 1]):
                fail("topology.tunnels = %s, expected %s" % (t["tunnels"], opts[i + 1]))
            i += 2
        elif o == "--homotopic":
            if t["homotopic"] != (opts[i + 1] == "true"):
                fail("topology.homotopic = %s, expected %s" % (t["homotopic"], opts[i + 1]))
            i += 2
        elif o == "--converged":
            if c["converged"] != (opts[i + 1] == "true"):
                fail("converged = %s, expected %s" % (c["converged"], opts[i + 1]))
            i += 2
        elif o == "--refined":
            if (doc["refinement"]["seconds"] > 0) != (opts[i + 1] == "true"):
                fail("refinement seconds %s" % doc["refinement"]["seconds"])
            if opts[i + 1] != "true" and any(counts.values()):
                fail("refinement counts %s without a refinement" % counts)
            i += 2
        elif o == "--unrefined":
            # the counts account for every node the refinement removed or added
            before = len(json.load(open(opts[i + 1]))["skeleton"]["nodes"])
            if doc["pruning"]["applied"]:
                before -= doc["pruning"]["removed_nodes"]
            expected = (before - counts["merged_spurs"] - counts["junction_merges"] - counts["joined_chain_nodes"]
                        + counts["region_slices"]
                        - counts["merged_branch_nodes"] + counts["edge_splits"])
            if len(nodes) != expected or counts["merged_branch_nodes"] < counts["merged_branches"]:
                fail("%d nodes after the refinement, %d before, counts %s" % (len(nodes), before, counts))
            i += 2
        elif o == "--parameter":
            group, name = opts[i + 1].split(".") if "." in opts[i + 1] else (None, opts[i + 1])
            value = parameters[group][name] if group else parameters[name]
            expected = opts[i + 2]
            if isinstance(value, bool):
                ok = value == (expected == "true") and expected in ("true", "false")
            elif isinstance(value, str):
                ok = value == expected
            else:
                ok = math.isclose(value, float(expected), rel_tol=1e-12)
            if not ok:
                fail("parameters.%s = %r, expected %s" % (opts[i + 1], value, expected))
            i += 3
        elif o == "--same-node":
            a, b = int(opts[i + 1]), int(opts[i + 2])
            if node_of[a] != node_of[b]:
                fail("vertices %d and %d are in nodes %d and %d" % (a, b, node_of[a], node_of[b]))
            i += 3
        elif o == "--csv":
            lines = open(opts[i + 1]).read().splitlines()
            if lines[0] != "vertex,node" or len(lines) != nv + 1:
                fail("correspondence: header %r, %d rows for %d vertices" % (lines[0], len(lines) - 1, nv))
            for row, line in enumerate(lines[1:]):
                v, n = (int(x) for x in line.split(","))
                if v != row or n != node_of[v]:
                    fail("correspondence row %d = %s, JSON says node %d" % (row, line, node_of[row]))
            i += 2
        elif o == "--obj":
            vl = [l for l in open(opts[i + 1]) if l.startswith("v ")]
            ll = [l for l in open(opts[i + 1]) if l.startswith("l ")]
            if len(vl) != len(nodes) or len(ll) != len(edges):
                fail("obj: %d v, %d l lines for %d nodes, %d edges" % (len(vl), len(ll), len(nodes), len(edges)))
            for l in vl:
                if not all(math.isfinite(float(x)) for x in l.split()[1:4]):
                    fail("obj: %s" % l)
            i += 2
        elif o == "--polylines":
            pl = open(opts[i + 1]).read().splitlines()
            if len(pl) != len(edges) or not all(len(l.split()) == 7 and l.split()[0] == "2" for l in pl):
                fail("polylines: %d lines for %d edges" % (len(pl), len(edges)))
            i += 2
        elif o == "--contracted":
            tokens = [l.split("#")[0].split() for l in open(opts[i + 1])]
            tokens = [t for t in tokens if t]
            nf = int(opts[i + 2])
            if tokens[0] != ["OFF"] or tokens[1][:2] != [str(nv), str(nf)] or len(tokens) != 2 + nv + nf:
                fail("contracted OFF header %s %s, %d lines" % (tokens[0], tokens[1], len(tokens)))
            if not all(math.isfinite(float(x)) for t in tokens[2:2 + nv] for x in t):
                fail("contracted OFF has a non-finite coordinate")
            i += 3
        elif o == "--svg":
            root = ET.parse(opts[i + 1]).getroot()
            ns = "{http://www.w3.org/2000/svg}"
            if root.tag != ns + "svg":
                fail("svg root %s" % root.tag)
            polys = root.findall(".//" + ns + "polygon")
            circles = root.findall(".//" + ns + "circle")
            lines = root.findall(".//" + ns + "line")
            # with --svg-bones, a square per joint in each view (and one in the legend), a line per bone
            bones = len(joints) - 1 if root.findall(".//" + ns + "rect[@width='7']") else 0
            # Three views: each draws every node twice (thickness circle and marker) and every edge.
            if len(circles) < 3 * 2 * len(nodes) or len(lines) != 3 * (len(edges) + bones) or not polys:
                fail("svg: %d polygons, %d circles, %d lines" % (len(polys), len(circles), len(lines)))
            i += 2
        elif o in ("--branches", "--joints", "--removed-branches", "--root"):
            value = {"--branches": len(doc["skeleton"]["branches"]), "--joints": len(joints),
                     "--removed-branches": doc["pruning"]["removed_branches"], "--root": doc["skeleton"]["root"]}[o]
            if value != int(opts[i + 1]):
                fail("%s: %d, expected %s" % (o[2:], value, opts[i + 1]))
            i += 2
        elif o == "--swc":
            # read back: one row per node, ids 1..n, parents earlier (-1 at a root), the root first,
            # tree edges plus the cycle edges in comments are the skeleton's edges, radii as in the JSON
            rows, cycle_edges = read_swc(opts[i + 1])
            if len(rows) != len(nodes) or [r[0] for r in rows] != list(range(1, len(nodes) + 1)):
                fail("swc: %d rows for %d nodes" % (len(rows), len(nodes)))
            if rows[0][6] != -1 or any(not (r[6] == -1 or 1 <= r[6] < r[0]) for r in rows):
                fail("swc: bad parents")
            index = {}
            for r in rows:
                k = min(range(len(nodes)), key=lambda q: sum((a - b) ** 2 for a, b in zip(nodes[q]["position"], r[2:5])))
                index[r[0]] = k
                if abs(nodes[k]["radius"] - r[5]) > 1e-6 * (1 + nodes[k]["radius"]):
                    fail("swc: row %d radius %s, node %d has %s" % (r[0], r[5], k, nodes[k]["radius"]))
            if index[1] != doc["skeleton"]["root"] or len(set(index.values())) != len(nodes):
                fail("swc: the first row is not the root, or rows share a node")
            swc_edges = {tuple(sorted((index[r[0]], index[r[6]]))) for r in rows if r[6] != -1}
            swc_edges |= {tuple(sorted((index[int(a)], index[int(b)]))) for a, b in cycle_edges}
            if swc_edges != {tuple(sorted(e)) for e in edges}:
                fail("swc: its edges are not the skeleton's")
            i += 2
        elif o == "--bvh":
            bvh, frames = read_bvh_joints(opts[i + 1])
            if len(bvh) != len(joints) or frames != 1:
                fail("bvh: %d joints (JSON: %d), %d frames" % (len(bvh), len(joints), frames))
            for name, position, parent in bvh:
                if not any(all(abs(a - b) <= 1e-6 * (1 + abs(b)) for a, b in zip(position, j["position"])) for j in joints):
                    fail("bvh: joint %s at %s is at no joint of the JSON" % (name, position))
            i += 2
        else:
            fail("unknown option %s" % o)
    print("check_outputs: ok: %d nodes, %d edges, %d components, %d cycles" % (len(nodes), len(edges), comps, cycles))


if __name__ == "__main__":
    main(sys.argv[1:])

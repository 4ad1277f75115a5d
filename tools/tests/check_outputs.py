#!/usr/bin/env python3
# Checks the outputs of one `skeletonize` run; exits non-zero with a reason when a property fails.
# Usage: check_outputs.py JSON INPUT_VERTICES [--components C] [--cycles L] [--converged true|false]
#          [--csv FILE] [--obj FILE] [--polylines FILE] [--contracted FILE INPUT_FACES] [--svg FILE]
#          [--same-node A B]... [--refined true|false] [--tunnels T] [--homotopic true|false]
#          [--parameter GROUP.NAME VALUE]...  (e.g. --parameter skeletonization.node_spacing 2)
import json
import math
import sys
import xml.etree.ElementTree as ET

TOP_KEYS = {"parameters", "input", "contraction", "skeleton", "surgery", "refinement", "topology", "total_seconds"}
KEYS = {
    "input": {"path", "vertices", "faces", "route", "filled_holes"},
    "contraction": {"iterations", "volume_ratio", "converged", "on_proxy", "seconds"},
    "skeleton": {"nodes", "edges"},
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
            # Three views: each draws every node twice (thickness circle and marker) and every edge.
            if len(circles) < 3 * 2 * len(nodes) or len(lines) != 3 * len(edges) or not polys:
                fail("svg: %d polygons, %d circles, %d lines" % (len(polys), len(circles), len(lines)))
            i += 2
        else:
            fail("unknown option %s" % o)
    print("check_outputs: ok: %d nodes, %d edges, %d components, %d cycles" % (len(nodes), len(edges), comps, cycles))


if __name__ == "__main__":
    main(sys.argv[1:])

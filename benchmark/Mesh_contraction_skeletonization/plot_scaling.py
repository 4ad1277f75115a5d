#!/usr/bin/env python3
# The scaling curve (issue 5: "show the curve"): reads the scaling table that mcs_scaling_benchmark
# prints (Markdown, one row per mesh and method) and draws, for ours and CGAL's MCF, the whole
# pipeline's wall-clock seconds, its cost per vertex and its peak memory against the number of
# vertices, as one SVG (no plotting library needed). run_benchmarks.sh writes it next to RESULTS.md.
#
# usage: plot_scaling.py SCALING_TABLE.md OUT.svg
import math
import sys

COLOURS = {"ours": "#1f5fbf", "MCF": "#d9730d"}
LABELS = {"ours": "ours (mesh contraction)", "MCF": "CGAL's Mean_curvature_flow_skeletonization"}
# Ours contracts meshes above twice the default proxy size (20000) on a proxy: drawn as a dashed line.
PROXY_THRESHOLD = 40000


def read_table(path):
    """{method: [(vertices, total seconds, microseconds per vertex, peak MiB)]}, sorted by vertices."""
    header, series = None, {}
    for line in open(path):
        if not line.startswith("|"):
            header = None  # a table ends; the next one has its own header
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 3 or set(cells[0]) <= set("-:"):
            continue
        if header is None:
            header = cells
            continue
        row = dict(zip(header, cells))
        try:
            point = (int(row["vertices"]), float(row["total (s)"]), float(row["total / vertex (us)"]),
                     float(row["peak memory (MiB)"]))
        except (KeyError, ValueError):
            continue  # a run that failed or timed out has no numbers
        series.setdefault(row["method"], []).append(point)
    for points in series.values():
        points.sort()
    return series


def ticks(low, high):
    """Powers of ten and their 2 and 5 multiples within [low, high]."""
    out = []
    for e in range(int(math.floor(math.log10(low))) - 1, int(math.ceil(math.log10(high))) + 1):
        for m in (1, 2, 5):
            v = m * 10 ** e
            if low <= v <= high:
                out.append(v)
    return out


def label(v):
    if v >= 1e6:
        return "%gM" % (v / 1e6)
    if v >= 1e3:
        return "%gk" % (v / 1e3)
    return "%g" % v


def panel(series, column, title, x0, y0, width, height):
    """One log-log panel; returns SVG elements."""
    xs = [p[0] for points in series.values() for p in points]
    ys = [p[column] for points in series.values() for p in points if p[column] > 0]
    xlo, xhi = min(xs) / 1.3, max(xs) * 1.3
    ylo, yhi = min(ys) / 1.5, max(ys) * 1.5
    lx = lambda x: x0 + width * (math.log(x) - math.log(xlo)) / (math.log(xhi) - math.log(xlo))
    ly = lambda y: y0 + height - height * (math.log(y) - math.log(ylo)) / (math.log(yhi) - math.log(ylo))
    out = ['<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" stroke="#888"/>' % (x0, y0, width, height),
           '<text x="%.1f" y="%.1f" font-size="14" text-anchor="middle">%s</text>' % (x0 + width / 2, y0 - 10, title)]
    x_ticks = ticks(xlo, xhi)
    for v in x_ticks:
        if str(v)[0] == "1" or len(x_ticks) < 8:
            out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#ddd"/>' % (lx(v), y0, lx(v), y0 + height))
            out.append('<text x="%.1f" y="%.1f" font-size="11" text-anchor="middle">%s</text>' % (lx(v), y0 + height + 15, label(v)))
    for v in ticks(ylo, yhi):
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#eee"/>' % (x0, ly(v), x0 + width, ly(v)))
        out.append('<text x="%.1f" y="%.1f" font-size="11" text-anchor="end">%s</text>' % (x0 - 5, ly(v) + 4, label(v)))
    out.append('<text x="%.1f" y="%.1f" font-size="12" text-anchor="middle">vertices</text>' % (x0 + width / 2, y0 + height + 32))
    if xlo < PROXY_THRESHOLD < xhi:
        x = lx(PROXY_THRESHOLD)
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#999" stroke-dasharray="4,3"/>' % (x, y0, x, y0 + height))
        out.append('<text x="%.1f" y="%.1f" font-size="10" fill="#666">proxy above</text>' % (x + 3, y0 + 12))
    for method, points in sorted(series.items()):
        colour = COLOURS.get(method, "#444")
        pts = [(lx(p[0]), ly(p[column])) for p in points if p[column] > 0]
        out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>'
                   % (colour, " ".join("%.1f,%.1f" % q for q in pts)))
        for q in pts:
            out.append('<circle cx="%.1f" cy="%.1f" r="3.5" fill="%s"/>' % (q[0], q[1], colour))
    return out


def main(argv):
    series = read_table(argv[0])
    if not series:
        sys.exit("plot_scaling.py: no rows with numbers in " + argv[0])
    width, height, margin = 300, 230, 70
    body = []
    titles = [(1, "whole pipeline (s)"), (2, "per vertex (microseconds)"), (3, "peak memory (MiB)")]
    for i, (column, title) in enumerate(titles):
        body += panel(series, column, title, margin + i * (width + margin), 50, width, height)
    legend_y = 50 + height + 60
    for i, method in enumerate(sorted(series)):
        x = margin + i * 360
        body.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="3"/>'
                    % (x, legend_y, x + 25, legend_y, COLOURS.get(method, "#444")))
        body.append('<text x="%d" y="%d" font-size="12">%s</text>' % (x + 32, legend_y + 4, LABELS.get(method, method)))
    total_width = margin + 3 * (width + margin)
    total_height = legend_y + 20
    with open(argv[1], "w") as out:
        out.write('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif">\n'
                  % (total_width, total_height))
        out.write('<rect width="100%" height="100%" fill="white"/>\n')
        out.write("\n".join(body) + "\n</svg>\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_scaling.py SCALING_TABLE.md OUT.svg")
    main(sys.argv[1:])

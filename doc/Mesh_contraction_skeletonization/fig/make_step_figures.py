#!/usr/bin/env python3
# Draws the manual's pictures of the steps from the command-line tool's outputs, as PNG files in
# this folder (rsvg-convert turns the SVG drawn here into PNG):
#   contraction.png  the input mesh and the contracted mesh (Step 1), front view
#   refinement.png   the skeleton as the surgery leaves it and after the refinement (Steps 2 and 3)
#
# usage: make_step_figures.py SKELETONIZE MESH.off [OUTPUT_FOLDER]
#   e.g. make_step_figures.py build/bin/skeletonize build/data/meshes/elephant.off
import json
import os
import subprocess
import sys
import tempfile

WIDTH = 520  # pixels per panel


def read_off(path):
    with open(path) as f:
        tokens = [t for line in f for t in line.split('#')[0].split()]
    assert tokens[0].endswith('OFF')
    nv, nf = int(tokens[1]), int(tokens[2])
    values = tokens[4:]
    points = [tuple(float(v) for v in values[3 * i:3 * i + 3]) for i in range(nv)]
    faces, k = [], 3 * nv
    for _ in range(nf):
        n = int(values[k])
        faces.append(tuple(int(v) for v in values[k + 1:k + 1 + n]))
        k += 1 + n
    return points, faces


def frame(points):
    # the front view (looking down -z) of the input's bounding box, with a margin
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    size = max(max(xs) - min(xs), max(ys) - min(ys)) * 1.08
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    return lambda p: (WIDTH / 2 + (p[0] - cx) / size * WIDTH, WIDTH / 2 - (p[1] - cy) / size * WIDTH)


def mesh_polygons(points, faces, to_screen, dx, colour, opacity, dy=0):
    # painter's algorithm on the mean depth; flat shading by |n . z|
    out = []
    for f in sorted(faces, key=lambda f: sum(points[i][2] for i in f)):
        a, b, c = (points[i] for i in f[:3])
        u = [b[j] - a[j] for j in range(3)]
        v = [c[j] - a[j] for j in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        length = sum(x * x for x in n) ** 0.5
        light = abs(n[2]) / length if length > 0 else 0.5
        shade = [int(c * (0.45 + 0.55 * light)) for c in colour]
        corners = ' '.join('%.1f,%.1f' % (to_screen(points[i])[0] + dx, to_screen(points[i])[1] + dy) for i in f)
        out.append('<polygon points="%s" fill="rgb(%d,%d,%d)" fill-opacity="%.2f"/>' % ((corners,) + tuple(shade) + (opacity,)))
    return out


def skeleton_elements(document, to_screen, dx):
    nodes = document['skeleton']['nodes']
    edges = document['skeleton']['edges']
    degree = [0] * len(nodes)
    for a, b in edges:
        degree[a] += 1
        degree[b] += 1
    out = []
    for a, b in edges:
        (x1, y1), (x2, y2) = to_screen(nodes[a]['position']), to_screen(nodes[b]['position'])
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="black" stroke-width="2.2"/>' % (x1 + dx, y1, x2 + dx, y2))
    for k, node in enumerate(nodes):
        x, y = to_screen(node['position'])
        colour = 'rgb(215,40,40)' if degree[k] == 1 else 'rgb(40,80,220)' if degree[k] >= 3 else 'rgb(30,150,60)'
        out.append('<circle cx="%.1f" cy="%.1f" r="%.1f" fill="%s"/>' % (x + dx, y, 3.2, colour))
    return out


def write_png(elements, panels, captions, path):
    height = WIDTH + 30
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (WIDTH * panels, height),
           '<rect width="100%" height="100%" fill="white"/>'] + elements
    for i, caption in enumerate(captions):
        svg.append('<text x="%d" y="%d" font-family="sans-serif" font-size="17" text-anchor="middle">%s</text>'
                   % (WIDTH * i + WIDTH // 2, height - 10, caption))
    svg.append('</svg>')
    with tempfile.NamedTemporaryFile('w', suffix='.svg', delete=False) as f:
        f.write('\n'.join(svg))
    subprocess.run(['rsvg-convert', '-o', path, f.name], check=True)
    os.unlink(f.name)


def main():
    if len(sys.argv) < 3:
        sys.exit('usage: make_step_figures.py SKELETONIZE MESH.off [OUTPUT_FOLDER]')
    tool, mesh = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as work:
        contracted, unrefined, refined = (os.path.join(work, n) for n in ('contracted.off', 'unrefined.json', 'refined.json'))
        subprocess.run([tool, mesh, '--quiet', '--contracted', contracted, '--skip-refinement', '--json', unrefined], check=True)
        subprocess.run([tool, mesh, '--quiet', '--json', refined], check=True)
        points, faces = read_off(mesh)
        contracted_points, _ = read_off(contracted)
        documents = [json.load(open(unrefined)), json.load(open(refined))]
    to_screen = frame(points)
    grey, blue = (235, 235, 235), (120, 160, 230)
    elements = mesh_polygons(points, faces, to_screen, 0, grey, 1.)
    elements += mesh_polygons(points, faces, to_screen, WIDTH, grey, 0.25)
    elements += mesh_polygons(contracted_points, faces, to_screen, WIDTH, blue, 1.)
    write_png(elements, 2, ['the input', 'contracted (the input shown faintly)'], os.path.join(out, 'contraction.png'))
    elements = []
    for i, document in enumerate(documents):
        elements += mesh_polygons(points, faces, to_screen, WIDTH * i, grey, 0.35)
        elements += skeleton_elements(document, to_screen, WIDTH * i)
    captions = ['after the surgery: %d nodes' % len(documents[0]['skeleton']['nodes']),
                'after the refinement: %d nodes' % len(documents[1]['skeleton']['nodes'])]
    write_png(elements, 2, captions, os.path.join(out, 'refinement.png'))


if __name__ == '__main__':
    main()

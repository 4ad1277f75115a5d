#!/usr/bin/env python3
# Draws the manual's pictures of the skeleton's structure from the command-line tool's JSON, as PNG
# files in this folder (rsvg-convert turns the SVG drawn here into PNG):
#   pruning.png        one mesh at four pruning levels: unpruned, the default (--prune) and two
#                      --prune-level fractions; the branches that the next level removes in orange
#   bone_skeleton.png  the pruned curve skeleton with its root, and the bone skeleton (--bone-angle,
#                      default 20 degrees) drawn over it: each bone from its parent joint to its joint
#
# usage: make_structure_figures.py SKELETONIZE MESH.off [OUTPUT_FOLDER]
#   e.g. make_structure_figures.py build/bin/skeletonize build/data/meshes/elephant.off
import json
import os
import subprocess
import sys
import tempfile

# the OFF reader, the front view's frame and the mesh drawing are the step figures' (same panel width)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_step_figures import WIDTH, frame, mesh_polygons, read_off  # noqa: E402

CAPTION = 30  # pixels below a panel
LEVELS = [0.002, 0.05]  # the --prune-level fractions after the unpruned skeleton and the default
ORANGE, PURPLE = 'rgb(240,140,0)', 'rgb(150,40,170)'


def edge_key(document, edge):
    # an edge by the positions of its ends: the pruning renumbers the nodes but keeps their points
    nodes = document['skeleton']['nodes']
    return frozenset(tuple(round(x, 9) for x in nodes[k]['position']) for k in edge)


def skeleton_elements(document, to_screen, dx, dy, removed=frozenset(), thin=False):
    # edges in black (those whose key is in `removed` in orange, thicker), nodes by degree:
    # red terminals, blue junctions, green regular nodes; `thin`: grey edges and no nodes
    nodes = document['skeleton']['nodes']
    edges = document['skeleton']['edges']
    degree = [0] * len(nodes)
    for a, b in edges:
        degree[a] += 1
        degree[b] += 1
    out = []
    for edge in edges:
        (x1, y1), (x2, y2) = (to_screen(nodes[k]['position']) for k in edge)
        gone = edge_key(document, edge) in removed
        colour, width = ('rgb(150,150,150)', 1.4) if thin else (ORANGE, 4.5) if gone else ('black', 2.2)
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="%s" stroke-width="%.1f" stroke-linecap="round"/>'
                   % (x1 + dx, y1 + dy, x2 + dx, y2 + dy, colour, width))
    if thin:
        return out
    for k, node in enumerate(nodes):
        x, y = to_screen(node['position'])
        colour = 'rgb(215,40,40)' if degree[k] == 1 else 'rgb(40,80,220)' if degree[k] >= 3 else 'rgb(30,150,60)'
        out.append('<circle cx="%.1f" cy="%.1f" r="%.1f" fill="%s"/>' % (x + dx, y + dy, 3.2, colour))
    return out


def root_marker(position, to_screen, dx, dy):
    x, y = to_screen(position)
    return ['<circle cx="%.1f" cy="%.1f" r="8" fill="%s" stroke="white" stroke-width="1.5"/>' % (x + dx, y + dy, PURPLE),
            '<text x="%.1f" y="%.1f" font-family="sans-serif" font-size="16" font-weight="bold" fill="%s"'
            ' stroke="white" stroke-width="3" paint-order="stroke">root</text>'
            % (x + dx + 11, y + dy + 5, PURPLE)]


def bone_elements(document, to_screen, dx, dy):
    # each bone as a kite from its parent joint (wide end near the parent) to its joint, as 3D tools
    # draw them; joints as white dots, the root as a purple one
    joints = document['bone_skeleton']['joints']
    by_id = {j['id']: j for j in joints}
    out = []
    for j in joints:
        if j['parent'] is None:
            continue
        (x1, y1), (x2, y2) = to_screen(by_id[j['parent']]['position']), to_screen(j['position'])
        length = ((x2 - x1) ** 2 + (y2 - y1) ** 2) ** 0.5
        if length == 0:
            continue
        ux, uy = (x2 - x1) / length, (y2 - y1) / length
        w = min(0.12 * length, 5.5)
        mx, my = x1 + 0.2 * (x2 - x1), y1 + 0.2 * (y2 - y1)
        corners = [(x1, y1), (mx - uy * w, my + ux * w), (x2, y2), (mx + uy * w, my - ux * w)]
        out.append('<polygon points="%s" fill="rgb(90,140,220)" stroke="rgb(20,50,120)" stroke-width="1.2"/>'
                   % ' '.join('%.1f,%.1f' % (x + dx, y + dy) for x, y in corners))
    for j in joints:
        x, y = to_screen(j['position'])
        out.append('<circle cx="%.1f" cy="%.1f" r="3.3" fill="white" stroke="rgb(20,50,120)" stroke-width="1.4"/>' % (x + dx, y + dy))
    return out


def write_png(elements, columns, captions, path):
    # panels in rows of `columns`, each with its caption below
    rows = (len(captions) + columns - 1) // columns
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (WIDTH * columns, (WIDTH + CAPTION) * rows),
           '<rect width="100%" height="100%" fill="white"/>'] + elements
    for i, caption in enumerate(captions):
        x, y = offset(i, columns)
        svg.append('<text x="%d" y="%d" font-family="sans-serif" font-size="17" text-anchor="middle">%s</text>'
                   % (x + WIDTH // 2, y + WIDTH + CAPTION - 10, caption))
    svg.append('</svg>')
    with tempfile.NamedTemporaryFile('w', suffix='.svg', delete=False) as f:
        f.write('\n'.join(svg))
    subprocess.run(['rsvg-convert', '-o', path, f.name], check=True)
    os.unlink(f.name)


def offset(panel, columns):
    return WIDTH * (panel % columns), (WIDTH + CAPTION) * (panel // columns)


def main():
    if len(sys.argv) < 3:
        sys.exit('usage: make_structure_figures.py SKELETONIZE MESH.off [OUTPUT_FOLDER]')
    tool, mesh = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as work:
        def skeletonize(name, options):
            path = os.path.join(work, name + '.json')
            subprocess.run([tool, mesh, '--quiet', '--json', path] + options, check=True)
            with open(path) as f:
                return json.load(f)
        runs = [('unpruned', skeletonize('unpruned', [])), ('default', skeletonize('default', ['--prune']))]
        for fraction in LEVELS:
            if fraction != runs[1][1]['pruning']['volume_fraction']:
                runs.append((fraction, skeletonize('level%g' % fraction, ['--prune-level', '%g' % fraction])))
    points, faces = read_off(mesh)
    to_screen = frame(points)
    grey = (235, 235, 235)

    # === pruning.png: each level beside the next, what the next level removes in orange
    elements, captions = [], []
    for i, (level, document) in enumerate(runs):
        dx, dy = offset(i, 2)
        removed = frozenset()
        if i + 1 < len(runs):
            kept = {edge_key(runs[i + 1][1], e) for e in runs[i + 1][1]['skeleton']['edges']}
            removed = {edge_key(document, e) for e in document['skeleton']['edges']} - kept
        elements += mesh_polygons(points, faces, to_screen, dx, grey, 0.35, dy=dy)
        elements += skeleton_elements(document, to_screen, dx, dy, removed)
        branches = len(document['skeleton']['branches'])
        if level == 'unpruned':
            captions.append('unpruned: %d branches' % branches)
        else:
            pruning = document['pruning']
            name = '--prune (%g%% of the volume)' % (100 * pruning['volume_fraction']) if level == 'default' \
                else '--prune-level %g' % level
            captions.append('%s: %d branches, %d removed' % (name, branches, pruning['removed_branches']))
    write_png(elements, 2, captions, os.path.join(out, 'pruning.png'))

    # === bone_skeleton.png: the default pruning's curve skeleton with its root, then its bone skeleton
    document = runs[1][1]
    nodes, bones = document['skeleton']['nodes'], document['bone_skeleton']
    root_position = nodes[document['skeleton']['root']]['position']
    elements = mesh_polygons(points, faces, to_screen, 0, grey, 0.35)
    elements += skeleton_elements(document, to_screen, 0, 0)
    elements += root_marker(root_position, to_screen, 0, 0)
    elements += mesh_polygons(points, faces, to_screen, WIDTH, grey, 0.35)
    elements += skeleton_elements(document, to_screen, WIDTH, 0, thin=True)
    elements += bone_elements(document, to_screen, WIDTH, 0)
    elements += root_marker(bones['joints'][bones['root']]['position'], to_screen, WIDTH, 0)
    captions = ['pruned (--prune): %d nodes, root at node %d' % (len(nodes), document['skeleton']['root']),
                'bone skeleton (%g degrees): %d joints, %d bones'
                % (bones['angle_degrees'], len(bones['joints']), len(bones['joints']) - 1)]
    write_png(elements, 2, captions, os.path.join(out, 'bone_skeleton.png'))


if __name__ == '__main__':
    main()

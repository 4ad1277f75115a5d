#!/usr/bin/env python3
"""A mesh read by meshio (any format it knows: OFF, OBJ, PLY, STL, VTK, glTF, ...), its skeleton,
and the skeleton as SWC for neuron and plant tools (NeuroM, navis, MorphIO).

    python3 meshio_example.py MESH OUTPUT_FOLDER
"""
import os
import sys

import meshio
import numpy

import mesh_contraction_skeletonization as mcs

mesh_path, out = sys.argv[1], sys.argv[2]
mesh = meshio.read(mesh_path)
# the triangles; a mesh of several cell blocks (triangles and quads) can pass them all as polygons
faces = numpy.concatenate([c.data for c in mesh.cells if c.type == "triangle"])
skeleton = mcs.skeletonize(mesh.points, faces, prune=True)

print("%d nodes, %d edges, %d branches, root node %d"
      % (len(skeleton.radii), len(skeleton.edges), len(skeleton.branches), skeleton.root))
thickest = max(skeleton.branches, key=lambda b: b["volume"])
print("thickest branch: %d nodes, %.3g long" % (len(thickest["nodes"]), thickest["length"]))
# every mesh vertex belongs to one node: e.g. the vertices the root stands for
print("the root stands for %d vertices" % numpy.count_nonzero(skeleton.node_of_vertex == skeleton.root))
skeleton.write_swc(os.path.join(out, "skeleton.swc"))

#!/usr/bin/env python3
"""Arrays from a NumPy file in, arrays out: the pipeline's input and result without any mesh file
format, as a processing script keeps them (here the .npz is made from MESH first).

    python3 numpy_file_example.py MESH OUTPUT_FOLDER
"""
import os
import sys

import numpy

import mesh_contraction_skeletonization as mcs

mesh_path, out = sys.argv[1], sys.argv[2]
vertices, faces = mcs.read_mesh(mesh_path)
numpy.savez(os.path.join(out, "mesh.npz"), vertices=vertices, faces=faces)

data = numpy.load(os.path.join(out, "mesh.npz"))
skeleton = mcs.skeletonize(data["vertices"], data["faces"], node_spacing=3.)
# the skeleton as arrays, in one file again
numpy.savez(os.path.join(out, "skeleton.npz"), positions=skeleton.positions, radii=skeleton.radii,
            edges=skeleton.edges, node_of_vertex=skeleton.node_of_vertex)
print("%d nodes; radii from %.3g to %.3g" % (len(skeleton.radii), skeleton.radii.min(), skeleton.radii.max()))

# a point cloud: the vertices alone (the route wraps them first)
cloud = mcs.skeletonize(data["vertices"])
print("point cloud: %d nodes, %d cycles" % (len(cloud.radii), cloud.cycles))

#!/usr/bin/env python3
"""A folder of meshes skeletonized on a local Dask cluster, one process per mesh, with a summary;
on a real cluster pass client="tcp://SCHEDULER:8786" (see the user manual, "Python and Batches").

    python3 batch_example.py MESH OUTPUT_FOLDER
"""
import os
import shutil
import sys

import mesh_contraction_skeletonization as mcs


def main(mesh_path, out):
    inputs = os.path.join(out, "inputs")
    os.makedirs(inputs, exist_ok=True)
    for name in ("first", "second"):
        shutil.copy(mesh_path, os.path.join(inputs, name + os.path.splitext(mesh_path)[1]))
    rows = mcs.batch(inputs, os.path.join(out, "skeletons"), formats=("json", "swc"), prune=True)
    for row in rows:
        print(row["file"], row["status"], row["nodes"], row["error"])


if __name__ == "__main__":  # Dask's worker processes may import this file: start the cluster once
    main(sys.argv[1], sys.argv[2])

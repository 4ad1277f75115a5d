"""One mesh of a batch, in a process of its own (_batch.py runs it), so that a crash loses one mesh.

    python3 -m mesh_contraction_skeletonization INPUT OUTPUT_BASE FORMATS [OPTIONS_JSON]

writes OUTPUT_BASE + the extension of each format (a comma list, see _batch.FORMATS), each file
atomically, and prints {"nodes": k} on its last stdout line. Exit status as the tool's: 0 done,
1 an output could not be written, 3 the input cannot be processed (one line on stderr).
"""

import json
import sys
import warnings

from . import Error, skeletonize
from ._batch import FORMATS


def main(argv):
    if len(argv) not in (3, 4):
        sys.stderr.write(__doc__)
        return 2
    path, base, formats = argv[0], argv[1], argv[2].split(",")
    options = json.loads(argv[3]) if len(argv) == 4 else {}
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        sys.stderr.write("unknown format(s) %s; known: %s\n" % (", ".join(unknown), ", ".join(FORMATS)))
        return 2
    warnings.simplefilter("ignore", RuntimeWarning)  # written below, one line each
    try:
        result = skeletonize(path, **options)
    except (Error, TypeError, ValueError) as e:
        sys.stderr.write("%s: %s\n" % (path, e))
        return 3
    for line in result.warnings:
        sys.stderr.write("%s: warning: %s\n" % (path, line))
    try:
        for f in formats:
            getattr(result, "write_" + f)(base + FORMATS[f])
    except OSError as e:
        sys.stderr.write("%s: %s\n" % (path, e))
        return 1
    print(json.dumps({"nodes": result.node_count}))  # not len(radii): no NumPy import, 0.1 s a mesh
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

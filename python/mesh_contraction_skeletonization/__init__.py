"""Curve skeletons by mesh contraction (Au et al., SIGGRAPH 2008), from Python.

    import mesh_contraction_skeletonization as mcs
    vertices, faces = mcs.read_mesh("elephant.off")
    skeleton = mcs.skeletonize(vertices, faces, prune=True)
    skeleton.positions, skeleton.radii, skeleton.edges, skeleton.node_of_vertex
    skeleton.write_swc("elephant.swc")

`skeletonize()` runs the pipeline of the command-line tool `skeletonize` (the same code, so the
same skeleton and, from `to_json()`, the same JSON document), on NumPy arrays or on a file. Batches
of files: `batch()` (one process per mesh, on a Dask cluster or on this machine).
"""

import os
import warnings

from ._mesh_contraction_skeletonization import Error, Result, default_options as _default_options
from ._mesh_contraction_skeletonization import read_mesh as _read_mesh
from ._mesh_contraction_skeletonization import skeletonize_arrays as _skeletonize_arrays
from ._mesh_contraction_skeletonization import skeletonize_file as _skeletonize_file
from ._batch import FORMATS, batch

__all__ = ["Error", "Result", "FORMATS", "OPTIONS", "batch", "read_mesh", "skeletonize"]

#: Every keyword of skeletonize() with its default (the C++ defaults; the JSON's "parameters").
#: prune_level, prune_branches and root are None by default: the default pruning level and the
#: root found from the contraction paths.
OPTIONS = dict(_default_options())

Error.__doc__ = """An input that cannot be skeletonized or an option outside its range, with the
C++ library's message; `kind` names the problem ('empty_mesh', 'open_mesh', 'non_manifold',
'non_finite_point', 'coordinate_out_of_range', 'invalid_parameter', 'solver_failure', ...)."""


def read_mesh(path):
    """Reads a mesh or a point cloud as the tool does (OFF, OBJ, PLY, STL, XYZ).

    Returns (vertices, faces): vertices a float64 array (n, 3); faces an int64 array (m, k) when
    every face has k corners (an empty (0, 3) array for a point cloud), else a list of int64 arrays.
    Raises Error for a file it cannot read (missing, garbage, unknown extension, NaN coordinates).
    """
    return _read_mesh(os.fspath(path))


def skeletonize(vertices, faces=None, **options):
    """The curve skeleton of a mesh or a point cloud.

    vertices: an array (n, 3) of coordinates, or the path of a file (then faces must be None; the
        JSON's input.path names it). faces: an integer array (m, k) of 0-based vertex indices (k = 3
        for triangles), or None (or an empty array) for a point cloud.
    options: keywords, each with its C++ default (see OPTIONS and the user manual): the library's
        options (contraction_strength, node_spacing, max_iterations, proxy_vertex_count, ...), the
        input route's (wrap='auto'|'always'|'never', relative_alpha, relative_offset,
        remove_outliers, fill_holes, repair), skip_refinement, and the structure's (prune,
        prune_level, prune_branches, root, bone_angle), as the tool's options of the same names.

    Returns a Result: positions (k, 3), radii (k,), edges (e, 2), node_of_vertex (n,), branches,
    root, joint_positions / joint_parents / joint_nodes (the bone skeleton), bone_of_vertex,
    contracted_vertices, tunnels, cycles, converged, warnings, notices, to_json() and writers
    (write_json, write_obj, write_polylines, write_correspondence, write_contracted,
    write_closed_mesh, write_svg, write_swc, write_bvh, write_gltf). Every vertex index is a
    0-based index into `vertices`.

    The GIL is released while it runs, so threads can skeletonize several meshes at once; Ctrl-C
    ends it at the next step or contraction iteration. What the
    tool prints as warnings (no convergence, a skeleton not homotopic to the shape) is in
    Result.warnings and is also issued as a RuntimeWarning.
    Raises Error for an input it cannot process or an option outside its range, TypeError for an
    unknown keyword, ValueError for arrays of the wrong shape.
    """
    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise TypeError("skeletonize() got unexpected keyword argument(s) %s; the options are: %s"
                        % (", ".join(repr(k) for k in unknown), ", ".join(sorted(OPTIONS))))
    if isinstance(vertices, (str, bytes, os.PathLike)):
        if faces is not None:
            raise TypeError("skeletonize(path) reads the faces from the file; faces must be None")
        result = _skeletonize_file(os.fsdecode(vertices), options)
    else:
        import numpy
        faces_array = None
        if faces is not None:
            faces_array = numpy.asarray(faces)
            if faces_array.size == 0:
                faces_array = None
            elif faces_array.dtype.kind not in "iu":
                raise ValueError("faces must be an integer array, got dtype %s" % faces_array.dtype)
        result = _skeletonize_arrays(numpy.asarray(vertices, dtype=numpy.float64), faces_array, options)
    for line in result.warnings:
        warnings.warn(line, RuntimeWarning, stacklevel=2)
    return result

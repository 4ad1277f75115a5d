#!/usr/bin/env python3
# Writes the small test meshes of the tool's tests (good and broken ones) into a folder, so that no
# mesh file is committed and each test documents in code what is wrong with its input.
# Usage: make_meshes.py FOLDER [--large]
#   --large: only the large meshes (a few MB, written by the cases that need them)
import math
import os
import struct
import sys

TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
# Outward-oriented quads of the unit cube (vertex i = x + 2y + 4z).
CUBE_Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
OCTA_V = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
OCTA_F = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]


def off(path, vertices, faces, fmt="%.17g"):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for v in vertices:
            f.write(" ".join(fmt % c if isinstance(c, (int, float)) else str(c) for c in v) + "\n")
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(str(i) for i in face)))


def obj(path, vertices, faces):
    with open(path, "w") as f:
        for v in vertices:
            f.write("v %s\n" % " ".join(str(c) for c in v))
        for face in faces:
            f.write("f %s\n" % " ".join(str(i + 1) for i in face))


def ply(path, vertices, faces):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
                "property double z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                % (len(vertices), len(faces)))
        for v in vertices:
            f.write("%r %r %r\n" % tuple(float(c) for c in v))
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(str(i) for i in face)))


def stl_binary(path, vertices, faces):
    with open(path, "wb") as f:
        f.write(b"binary stl written by make_meshes.py".ljust(80, b" "))
        f.write(struct.pack("<I", len(faces)))
        for face in faces:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in face:
                f.write(struct.pack("<3f", *vertices[i]))
            f.write(struct.pack("<H", 0))


def off_binary(path, vertices, faces, truncate=0):
    """Binary OFF: 'OFF BINARY', then big-endian int32 counts, float32 coordinates, faces."""
    data = b"OFF BINARY\n" + struct.pack(">3i", len(vertices), len(faces), 0)
    for v in vertices:
        data += struct.pack(">3f", *v)
    for face in faces:
        data += struct.pack(">%di" % (len(face) + 2), len(face), *face, 0)
    with open(path, "wb") as f:
        f.write(data[:len(data) - truncate])


def ellipsoid(rings=12, segments=24, radii=(3.0, 1.0, 1.0)):
    """A closed UV ellipsoid, long along x: its skeleton is a path."""
    v = [(radii[0], 0.0, 0.0)]
    for i in range(1, rings):
        t = math.pi * i / rings
        for j in range(segments):
            p = 2 * math.pi * j / segments
            v.append((radii[0] * math.cos(t), radii[1] * math.sin(t) * math.cos(p), radii[2] * math.sin(t) * math.sin(p)))
    v.append((-radii[0], 0.0, 0.0))
    f = []
    ring = lambda i, j: 1 + (i - 1) * segments + (j % segments)
    for j in range(segments):
        f.append((0, ring(1, j), ring(1, j + 1)))
    for i in range(1, rings - 1):
        for j in range(segments):
            a, b, c, d = ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)
            f.append((a, b, c))
            f.append((a, c, d))
    last = len(v) - 1
    for j in range(segments):
        f.append((last, ring(rings - 1, j + 1), ring(rings - 1, j)))
    return v, f


def main():
    d = sys.argv[1]
    os.makedirs(d, exist_ok=True)
    p = lambda name: os.path.join(d, name)
    if sys.argv[2:] == ["--large"]:
        # 47,680 triangles: more than the SVG draws (svg_writer.h: svg_max_triangles)
        lv, lf = ellipsoid(rings=150, segments=160)
        off(p("ellipsoid_large.off"), lv, lf, fmt="%.9g")
        return

    off(p("tetrahedron.off"), TETRA_V, TETRA_F)
    obj(p("tetrahedron.obj"), TETRA_V, TETRA_F)
    ply(p("tetrahedron.ply"), TETRA_V, TETRA_F)
    stl_binary(p("tetrahedron.stl"), TETRA_V, TETRA_F)
    off_binary(p("tetrahedron_binary.off"), TETRA_V, TETRA_F)
    off_binary(p("truncated_binary.off"), TETRA_V, TETRA_F, truncate=6)
    off(p("cube_quads.off"), CUBE_V, CUBE_Q)
    off(p("octahedron.off"), OCTA_V, OCTA_F)
    ev, ef = ellipsoid()
    off(p("ellipsoid.off"), ev, ef)
    # 1e120 and 1e-120: inside the coordinate range the library accepts (before, the reader's
    # volume test cubed raw coordinates, overflowed or underflowed, and called such meshes flat);
    # 1e155 and 1e-160: outside it (squared lengths would overflow or underflow)
    for s in ("1e-9", "1e9", "1e-120", "1e120", "1e-160", "1e155"):
        off(p("ellipsoid_%s.off" % s), [tuple(c * float(s) for c in x) for x in ev], ef)

    # Open: the cube without its top face -> one boundary loop; without top and bottom -> two.
    off(p("cube_open1.off"), CUBE_V, CUBE_Q[:1] + CUBE_Q[2:])
    off(p("cube_open2.off"), CUBE_V, CUBE_Q[2:])
    # Duplicates: every quad has its own 4 vertices (as an STL export would), 24 vertices in all.
    sv, sf = [], []
    for q in CUBE_Q:
        sf.append(tuple(range(len(sv), len(sv) + 4)))
        sv.extend(CUBE_V[i] for i in q)
    off(p("cube_soup.off"), sv, sf)
    # Unreferenced: the tetrahedron plus two vertices no face uses (one far away, one in the middle).
    off(p("tetrahedron_unreferenced.off"), TETRA_V + [(5, 5, 5), (0.2, 0.2, 0.2)], TETRA_F)
    # Non-manifold vertex: two tetrahedra that share only vertex 0.
    tv2 = TETRA_V + [(-1, 0, 0), (0, -1, 0), (0, 0, -1)]
    tf2 = TETRA_F + [(0, 4, 5), (0, 6, 4), (0, 5, 6), (4, 6, 5)]
    off(p("bowtie.off"), tv2, tf2)
    # Inconsistent orientation: one octahedron face reversed.
    off(p("octahedron_flipped.off"), OCTA_V, [OCTA_F[0][::-1]] + OCTA_F[1:])
    # Zero-area face: octahedron edge (0, 2) split at its midpoint M on one side only, the crack
    # closed by the collinear triangle (0, M, 2) -- closed, manifold, with one zero-area face.
    zv = OCTA_V + [(0.5, 0.5, 0)]
    zf = [(0, 6, 4), (6, 2, 4)] + OCTA_F[1:4] + [(2, 0, 5)] + OCTA_F[5:] + [(0, 2, 6)]
    off(p("zero_area.off"), zv, zf)
    # A vertex duplicated at the same position (zero-length edge), faces keep using both copies.
    off(p("octahedron_duplicate.off"), OCTA_V + [OCTA_V[4]],
        [(0, 2, 4), (2, 1, 6), (1, 3, 6), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)])

    # Point clouds: the vertices of a finer ellipsoid as XYZ (with normals on every other line), as
    # OFF and as PLY without faces.
    cv, _ = ellipsoid(rings=24, segments=48)
    with open(p("ellipsoid_cloud.xyz"), "w") as f:
        f.write("# x y z [nx ny nz]\n")
        for i, v in enumerate(cv):
            f.write("%r %r %r%s\n" % (float(v[0]), float(v[1]), float(v[2]), " 0 0 1" if i % 2 else ""))
    off(p("ellipsoid_cloud.off"), cv, [])
    ply(p("ellipsoid_cloud.ply"), cv, [])
    # Crossing shells: two ellipsoids through each other (a plus sign), one object.
    pv = ev + [(y, x, 0.8 * z) for x, y, z in ev]  # flatter, so that the poles do not touch
    pf = ef + [tuple(i + len(ev) for i in f) for f in ef]
    off(p("plus_shells.off"), pv, pf)
    # A non-manifold edge: a fin triangle on an edge of the octahedron (three faces on that edge).
    off(p("octahedron_fin.off"), OCTA_V + [(1, 1, 1)], OCTA_F + [(0, 2, 6)])

    # Flat: one triangle seen from both sides; closing it gives a surface without interior.
    off(p("flat.off"), TETRA_V[:3], [(0, 1, 2), (0, 2, 1)])

    # Broken files.
    open(p("empty.off"), "w").close()
    with open(p("garbage.off"), "wb") as f:
        f.write(bytes(range(256)) * 4)
    with open(p("garbage_text.off"), "w") as f:
        f.write("this is not a mesh\n")
    with open(p("truncated.off"), "w") as f:
        f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1")
    with open(p("bad_index.off"), "w") as f:
        f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n")
    with open(p("no_faces.off"), "w") as f:
        f.write("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
    off(p("nan.off"), TETRA_V[:2] + [(0, "nan", 0)] + TETRA_V[3:], TETRA_F)
    off(p("inf.off"), TETRA_V[:3] + [(0, 0, "inf")], TETRA_F)
    obj(p("nan.obj"), TETRA_V[:1] + [("nan", 0, 0)] + TETRA_V[2:], TETRA_F)
    stl_binary(p("nan.stl"), TETRA_V[:3] + [(0, 0, float("nan"))], TETRA_F)
    off(p("tetrahedron.dat"), TETRA_V, TETRA_F)
    off(p("tetrahedron_noext"), TETRA_V, TETRA_F)


if __name__ == "__main__":
    main()

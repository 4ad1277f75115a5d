// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Canonical frame: the pipeline runs in coordinates that do not depend on the input's pose
//
// Every step of the method is equivariant in exact arithmetic: rotating, translating or uniformly
// scaling the mesh rotates, translates or scales its skeleton. In floating point it is not: the
// rounding of a rotated copy differs by ~1e-16, and the contraction's late iterations amplify that
// (elephant: 2e-11 of the diagonal after 2 iterations, 1e-4 after 10) until the surgery's greedy
// collapse order takes another path and a terminal branch ends elsewhere (up to 4% of the diagonal
// on CGAL's femur). So the class maps the input into a frame defined by the shape itself, runs every
// step there, and maps the results back:
//   origin  the mean of the vertices;
//   e1      towards the vertex farthest from the origin (scale = that distance);
//   e2      towards the vertex farthest from the line (origin, e1), made orthogonal to e1;
//   e3      e1 x e2 or -(e1 x e2), the one whose canonical coordinates come first (below).
// Canonical coordinates lie in [-1, 1]. They are then rounded to multiples of 2^-26 (1.5e-8 of the
// shape's radius, about the precision of a float): a rotated or rescaled copy lands on the very
// same doubles, except for a coordinate whose rounding differs by the ~1e-15 left by the frame's
// arithmetic and that lies that close to a rounding boundary (about 1e-7 per coordinate), and the
// whole pipeline then gives the same bits. The frame uses vertices, not the vertex order: it is
// computed over the vertices sorted by position, so the order invariance of the canonical mesh
// (Indexed_mesh.h) stays exact.
//
// Near ties: where several vertices are the farthest (or the second axis's) within a relative 1e-12,
// each of them gives a candidate frame, and the candidate whose sorted canonical coordinates come
// first wins (see `canonical_frame()`), so the choice does not depend on rounding.
// What it does not fix: a shape with an exact symmetry (a surface of revolution, a cube) gives the
// same canonical coordinates for its candidates, so the same skeleton up to that symmetry, and a
// skeleton that is not itself symmetric then moves with the pose; so does a shape with more near
// ties than the candidates allowed (a sphere), which keeps the frame of its farthest vertex.
// Mirror images: with e3 = e1 x e2 always, a mirrored copy (x -> -x, its faces reversed to keep them
// facing out) would have canonical coordinates (x, y, -z), another input bit for bit, and its
// skeleton would not be the mirror image of the original's (4.9% of the diagonal apart on the
// femur). The mirrored copy's two candidates are the original's, swapped: (x, y, z) and (x, y, -z),
// on the very same doubles as for a rotated copy (negation is exact, and so is the grid's rounding
// of it). So the frame takes the candidate whose third coordinates, sorted, come first against the
// other's (in practice: whose most negative third coordinate reaches farther than the most
// positive; on a tie, the sorted points, then the canonical faces), both copies get the same
// canonical coordinates, and the canonical mesh of a left-handed frame has its faces reversed, so
// that the two canonical meshes are the same, faces included. The skeleton maps back through the frame:
// the mirrored copy's is the mirror image of the original's.
// Far from the origin (a scan in georeferenced coordinates, 1e3 to 1e6 of its size from zero): a
// plain sum of the coordinates rounds at their magnitude, so the mean would be about 1e-11 of the
// shape's size off, every canonical coordinate would move by that much, and about one in a thousand
// would cross a boundary of the grid (a copy of the femur translated by 1000 diagonals: its skeleton
// 4.9% of the diagonal apart). So the mean is taken in two passes, the second summing the small
// offsets from the first. What remains is the input's own rounding (a coordinate of 1e6 keeps about
// 1e-10 of a shape 1 across), a change made by the file, not by the pipeline.
// The frame is never visible to the user: positions, displacements and radii are mapped back before
// they leave the class.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CANONICAL_FRAME_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CANONICAL_FRAME_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Rigid motion and uniform scaling from input coordinates to canonical ones.
struct Canonical_frame
{
  Eigen::RowVector3d origin = Eigen::RowVector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); // rows e1, e2, e3 (orthonormal)
  double scale = 1.;

  /// Grid of the canonical coordinates (see the file comment).
  static constexpr double grid = 1. / 67108864.; // 2^-26

  Eigen::RowVector3d to_canonical(const Eigen::RowVector3d& p) const
  {
    const Eigen::RowVector3d q = (p - origin) * axes.transpose() / scale;
    return Eigen::RowVector3d(snap(q(0)), snap(q(1)), snap(q(2)));
  }
  Eigen::RowVector3d point_to_input(const Eigen::RowVector3d& q) const { return origin + scale * (q * axes); }
  /// Whether the frame is left-handed (e3 = -(e1 x e2)): the canonical mesh is then a mirror image of
  /// the input, and its faces are reversed to keep their orientation.
  bool is_reflection() const { return axes.determinant() < 0.; }
  Eigen::RowVector3d vector_to_input(const Eigen::RowVector3d& d) const { return scale * (d * axes); }
  double length_to_input(double length) const { return scale * length; }

private:
  static double snap(double x) { return std::nearbyint(x / grid) * grid; }
};

/// The frame with origin `origin`, first axis `e1` (a unit vector), second axis along `off_axis`
/// (orthogonal to `e1`, up to rounding) and scale `scale`.
inline Canonical_frame frame_from_axes(const Eigen::RowVector3d& origin, const Eigen::RowVector3d& e1,
                                       Eigen::RowVector3d off_axis, double scale)
{
  Canonical_frame frame;
  off_axis.normalize();
  off_axis -= off_axis.dot(e1) * e1; // one more Gram-Schmidt pass against cancellation
  off_axis.normalize();
  frame.origin = origin;
  frame.scale = scale;
  frame.axes.row(0) = e1;
  frame.axes.row(1) = off_axis;
  frame.axes.row(2) = e1.cross(off_axis);
  return frame;
}

/// `frame` with its third axis reversed (a left-handed frame, or back).
inline Canonical_frame mirrored(Canonical_frame frame)
{
  frame.axes.row(2) = -frame.axes.row(2);
  return frame;
}

/// The canonical coordinates of the points `p` under `frame`, in the order of `p`.
template <class Points>
std::vector<std::array<double, 3> > canonical_coordinates(const Canonical_frame& frame, const Points& p)
{
  std::vector<std::array<double, 3> > mapped(static_cast<std::size_t>(p.rows()));
  for(Eigen::Index i = 0; i < p.rows(); ++i)
  {
    const Eigen::RowVector3d q = frame.to_canonical(p.row(i));
    mapped[static_cast<std::size_t>(i)] = {{q(0), q(1), q(2)}};
  }
  return mapped;
}

/// The canonical coordinates of the points `p` under `frame`, sorted.
template <class Points>
std::vector<std::array<double, 3> > sorted_canonical_coordinates(const Canonical_frame& frame, const Points& p)
{
  std::vector<std::array<double, 3> > mapped = canonical_coordinates(frame, p);
  std::sort(mapped.begin(), mapped.end());
  return mapped;
}

/// The faces of the canonical mesh that `frame` makes of the points `p` and the faces `faces` (which
/// index `p`), as the class builds it: reversed for a left-handed frame, in canonical order.
template <class Points>
std::vector<Triangle> canonical_faces(const Canonical_frame& frame, const Points& p, std::vector<Triangle> faces)
{
  if(frame.is_reflection())
    for(Triangle& f : faces)
      std::swap(f[1], f[2]);
  return make_canonical_indexed_mesh(canonical_coordinates(frame, p), faces).faces;
}

/// Whether frame `a` makes a canonical mesh that comes before frame `b`'s: by the sorted canonical
/// coordinates (`a_points`, `b_points`), and where those are the same (the shape's vertices are their
/// own image), by the canonical faces, if `faces` are given: a mesh whose vertices are symmetric
/// need not have symmetric triangles (CGAL's pipe.off).
template <class Points>
bool comes_first(const Canonical_frame& a, const std::vector<std::array<double, 3> >& a_points,
                 const Canonical_frame& b, const std::vector<std::array<double, 3> >& b_points, const Points& p,
                 const std::vector<Triangle>* faces)
{
  if(a_points != b_points)
    return a_points < b_points;
  return faces != nullptr && canonical_faces(a, p, *faces) < canonical_faces(b, p, *faces);
}

/// `frame` or its mirror image, whichever makes the canonical mesh that comes first (see the file
/// comment, "Mirror images"): the two have the same first two coordinates and opposite third ones,
/// so the sorted third coordinates {z} and {-z} are compared, from the smallest: almost always the
/// smallest z against minus the largest decides, in one pass. Where the third coordinates are
/// symmetric, `comes_first()` decides; where the canonical meshes are the same too, the shape is its
/// own mirror image and either frame gives the same skeleton.
template <class Points>
Canonical_frame choose_handedness(const Canonical_frame& frame, const Points& p, const std::vector<Triangle>* faces)
{
  const Eigen::Index n = p.rows();
  if(n == 0)
    return frame;
  std::vector<double> z(static_cast<std::size_t>(n));
  for(Eigen::Index i = 0; i < n; ++i)
    z[static_cast<std::size_t>(i)] = frame.to_canonical(p.row(i))(2);
  const auto extremes = std::minmax_element(z.begin(), z.end());
  if(*extremes.first != -*extremes.second)
    return *extremes.first < -*extremes.second ? frame : mirrored(frame);
  std::sort(z.begin(), z.end());
  for(std::size_t k = 0; k < z.size(); ++k)
    if(z[k] != -z[z.size() - 1 - k])
      return z[k] < -z[z.size() - 1 - k] ? frame : mirrored(frame);
  const Canonical_frame other = mirrored(frame);
  return comes_first(other, sorted_canonical_coordinates(other, p), frame, sorted_canonical_coordinates(frame, p), p, faces)
           ? other
           : frame;
}

/// The frame of the file comment for the points `p`, which must be given in an order that does not
/// depend on the input's order (the canonical one). Returns the identity frame for fewer than three
/// points or points that do not span a plane (the caller has already rejected such meshes).
///
/// Near ties: where several vertices are the farthest within a relative 1e-12 of the distance (or of
/// the second axis's distance), rounding would decide which one wins, so a rotated or rescaled copy
/// could pick another and get another frame (CGAL's `pipe.off`: a skeleton 27% of the diagonal
/// apart under rotation). Each of those candidate frames (at most
/// `max_candidates`) then maps the points, and the one whose canonical coordinates, sorted, come
/// first lexicographically wins: that order is a property of the shape, not of its pose. Where the
/// candidates are related by an exact symmetry of the mesh, they give the same canonical coordinates
/// and so the same skeleton, up to that symmetry. With more candidates (a sphere) the frame is the
/// one without the tie rule: the farthest vertex, first in canonical order on an exact tie.
/// Why 1e-12: enough for the ~1e-15 that rotating or rescaling leaves in the distances. A looser
/// tolerance (1e-6) would break ties down to the precision of a float file by this order too, which
/// the first coordinate that differs decides, however little: the float copies of `couplingdown.off`
/// and `sphere.off` would move by about a tenth of the diagonal.
template <class Points>
Canonical_frame canonical_frame(const Points& p, const std::vector<Triangle>* faces = nullptr)
{
  const double tie = 1e-12;
  const Eigen::Index n = p.rows();
  // each candidate costs a mapping and a sort of all points: about 4 million points mapped in all, but
  // always up to 8 candidates
  const std::size_t max_candidates =
    std::min<std::size_t>(256, std::max<std::size_t>(8, 4000000 / static_cast<std::size_t>(std::max<Eigen::Index>(n, 1))));
  if(n < 3)
    return Canonical_frame();
  // the mean in two passes: the first one's rounding grows with the coordinates' distance from zero,
  // the second sums the small offsets from it (see the file comment, "Far from the origin")
  Eigen::RowVector3d origin = Eigen::RowVector3d::Zero(), correction = Eigen::RowVector3d::Zero();
  for(Eigen::Index i = 0; i < n; ++i)
    origin += p.row(i);
  origin /= double(n);
  for(Eigen::Index i = 0; i < n; ++i)
    correction += p.row(i) - origin;
  origin += correction / double(n);

  // farthest vertex; exact ties go to the first in canonical order
  Eigen::Index far_index = 0;
  double far_distance = -1.;
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const double d = (p.row(i) - origin).squaredNorm();
    if(d > far_distance)
      far_distance = d, far_index = i;
  }
  const double scale = std::sqrt(far_distance);
  if(!(scale > 0.) || !std::isfinite(scale))
    return Canonical_frame();

  const auto axis = [&](Eigen::Index f) {
    return Eigen::RowVector3d((p.row(f) - origin) / std::sqrt((p.row(f) - origin).squaredNorm()));
  };
  const auto orthogonal = [&](Eigen::Index i, const Eigen::RowVector3d& e1) {
    const Eigen::RowVector3d d = p.row(i) - origin;
    return Eigen::RowVector3d(d - d.dot(e1) * e1);
  };
  // the vertex farthest from the line (origin, e1), the first in canonical order on an exact tie, or
  // -1 if the points do not span a plane; with `ties`, also every vertex within the tie tolerance
  const auto farthest_from_axis = [&](const Eigen::RowVector3d& e1, std::vector<Eigen::Index>* ties) {
    Eigen::Index best = -1;
    double off_axis = 0.;
    for(Eigen::Index i = 0; i < n; ++i)
    {
      const double o = orthogonal(i, e1).squaredNorm();
      if(o > off_axis)
        off_axis = o, best = i;
    }
    if(!(off_axis > 1e-20 * far_distance))
      return Eigen::Index(-1);
    for(Eigen::Index i = 0; ties && i < n; ++i)
      if(orthogonal(i, e1).squaredNorm() >= (1. - 2. * tie) * off_axis) // squared: twice the tolerance
        ties->push_back(i);
    return best;
  };

  // a candidate per pair (farthest vertex, vertex farthest from its axis) within the tie tolerance
  std::vector<Canonical_frame> candidates;
  for(Eigen::Index f = 0; f < n && candidates.size() <= max_candidates; ++f)
  {
    if(!((p.row(f) - origin).squaredNorm() >= (1. - 2. * tie) * far_distance))
      continue;
    const Eigen::RowVector3d e1 = axis(f);
    std::vector<Eigen::Index> ties;
    if(farthest_from_axis(e1, &ties) < 0)
      continue;
    for(std::size_t t = 0; t < ties.size() && candidates.size() <= max_candidates; ++t)
      candidates.push_back(frame_from_axes(origin, e1, orthogonal(ties[t], e1), scale));
  }
  if(candidates.size() <= 1 || candidates.size() > max_candidates)
  {
    // no tie, or too many: the frame without the tie rule (the single candidate, where there is one)
    const Eigen::RowVector3d e1 = axis(far_index);
    const Eigen::Index second = farthest_from_axis(e1, nullptr);
    return second < 0 ? Canonical_frame() : choose_handedness(frame_from_axes(origin, e1, orthogonal(second, e1), scale), p, faces);
  }

  // the candidate, or its mirror image, whose canonical mesh comes first (`comes_first()`; a mirrored
  // copy's candidates are the mirror images of these); on a complete tie the first one, right-handed
  // ones first
  std::vector<std::array<double, 3> > best;
  Canonical_frame winner;
  const std::size_t count = candidates.size();
  for(std::size_t c = 0; c < 2 * count; ++c)
  {
    const Canonical_frame frame = c < count ? candidates[c] : mirrored(candidates[c - count]);
    std::vector<std::array<double, 3> > mapped = sorted_canonical_coordinates(frame, p);
    if(c == 0 || comes_first(frame, mapped, winner, best, p, faces))
    {
      best.swap(mapped);
      winner = frame;
    }
  }
  return winner;
}

/// The input in its own frame: every step runs there, so that a rotated or rescaled input gives the
/// same skeleton, rotated or rescaled, and a mirror image the mirrored skeleton.
struct Canonical_input
{
  Canonical_frame frame; // input coordinates -> the coordinates of `mesh`
  Indexed_mesh mesh;     // canonical vertex order; `mesh.input_index` maps back to the input's
};

/// The canonical input of a triangle mesh given as positions `xyz` and faces. The frame is computed
/// over the vertices in canonical order (the faces break ties between a frame and its mirror
/// image), then the canonical mesh is built from the new coordinates.
inline Canonical_input make_canonical_input(std::vector<std::array<double, 3> > xyz, std::vector<Triangle> faces)
{
  const std::vector<std::size_t> order = canonical_vertex_order(xyz, faces);
  std::vector<int> position_in_order(xyz.size(), -1);
  for(std::size_t c = 0; c < order.size(); ++c)
    position_in_order[order[c]] = static_cast<int>(c);
  std::vector<Triangle> faces_in_order;
  faces_in_order.reserve(faces.size());
  for(const Triangle& f : faces)
    faces_in_order.push_back({position_in_order[static_cast<std::size_t>(f[0])], position_in_order[static_cast<std::size_t>(f[1])],
                              position_in_order[static_cast<std::size_t>(f[2])]});
  Canonical_input result;
  result.frame = canonical_frame(positions_in_order(xyz, order), &faces_in_order);
  for(std::array<double, 3>& p : xyz)
  {
    const Eigen::RowVector3d q = result.frame.to_canonical(Eigen::RowVector3d(p[0], p[1], p[2]));
    p = {q(0), q(1), q(2)};
  }
  // a left-handed frame mirrors the mesh: reversed faces keep it facing the same way (and give a
  // mirrored copy the very same canonical mesh)
  if(result.frame.is_reflection())
    for(Triangle& f : faces)
      std::swap(f[1], f[2]);
  result.mesh = make_canonical_indexed_mesh(xyz, faces);
  return result;
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CANONICAL_FRAME_H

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
//   e3      e1 x e2 (a right-handed frame, so mirror images stay mirror images).
// Canonical coordinates lie in [-1, 1]. They are then rounded to multiples of 2^-26 (1.5e-8 of the
// shape's radius, about the precision of a float): a rotated or rescaled copy lands on the very
// same doubles, except for a coordinate whose rounding differs by the ~1e-15 left by the frame's
// arithmetic and that lies that close to a rounding boundary (about 1e-7 per coordinate), and the
// whole pipeline then gives the same bits. The frame uses vertices, not the vertex order: it is
// computed over the vertices sorted by position, so the order invariance of the canonical mesh
// (Indexed_mesh.h) stays exact.
//
// What it does not fix: a shape whose farthest vertex (or the second axis's) is not unique, such as
// a surface of revolution or a mesh with a mirror symmetry through its farthest points, has no
// well-defined frame; a rotated copy may pick another vertex and get the usual floating-point
// differences. The frame is never visible to the user: positions, displacements and radii are mapped
// back before they leave the class.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CANONICAL_FRAME_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CANONICAL_FRAME_H

#include <Eigen/Dense>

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
  Eigen::RowVector3d vector_to_input(const Eigen::RowVector3d& d) const { return scale * (d * axes); }
  double length_to_input(double length) const { return scale * length; }

private:
  static double snap(double x) { return std::nearbyint(x / grid) * grid; }
};

/// The frame of the file comment for the points `p`, which must be given in an order that does not
/// depend on the input's order (the canonical one). Returns the identity frame for fewer than three
/// points or points that do not span a plane (the caller has already rejected such meshes).
template <class Points>
Canonical_frame canonical_frame(const Points& p)
{
  Canonical_frame frame;
  const Eigen::Index n = p.rows();
  if(n < 3)
    return frame;
  Eigen::RowVector3d origin = Eigen::RowVector3d::Zero();
  for(Eigen::Index i = 0; i < n; ++i)
    origin += p.row(i);
  origin /= double(n);

  // farthest vertex; ties go to the first in canonical order
  Eigen::Index far = 0;
  double far_distance = -1.;
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const double d = (p.row(i) - origin).squaredNorm();
    if(d > far_distance)
      far_distance = d, far = i;
  }
  const double scale = std::sqrt(far_distance);
  if(!(scale > 0.) || !std::isfinite(scale))
    return frame;
  const Eigen::RowVector3d e1 = (p.row(far) - origin) / scale;

  Eigen::RowVector3d e2 = Eigen::RowVector3d::Zero();
  double off_axis = 0.;
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::RowVector3d d = p.row(i) - origin;
    const Eigen::RowVector3d orthogonal = d - d.dot(e1) * e1;
    const double o = orthogonal.squaredNorm();
    if(o > off_axis)
      off_axis = o, e2 = orthogonal;
  }
  if(!(off_axis > 1e-20 * far_distance))
    return frame;
  e2.normalize();
  e2 -= e2.dot(e1) * e1; // one more Gram-Schmidt pass against cancellation
  e2.normalize();

  frame.origin = origin;
  frame.scale = scale;
  frame.axes.row(0) = e1;
  frame.axes.row(1) = e2;
  frame.axes.row(2) = e1.cross(e2);
  return frame;
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CANONICAL_FRAME_H

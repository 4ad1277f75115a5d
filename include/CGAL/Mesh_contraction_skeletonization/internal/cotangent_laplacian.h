// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Cotangent Laplacian (paper, Section 4, equation 1) and one-ring areas
//
// L is n x n, symmetric, with
//   L_ij = w_ij = cot(alpha_ij) + cot(beta_ij)   for an edge (i, j),
//   L_ii = -sum_k w_ik,                          0 elsewhere,
// so every row sums to zero and (L V)_i = sum_j w_ij (v_j - v_i) points *inward* on a convex surface
// (the paper's delta_i = -4 A_i kappa_i n_i). Cotangents are dimensionless: L does not change when the
// mesh is scaled, and L V scales like a length.
//
// The sparsity pattern is built once (vertices + edges) and every later assembly only rewrites the
// values in place, because the contraction never changes the connectivity.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_COTANGENT_LAPLACIAN_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_COTANGENT_LAPLACIAN_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

typedef Eigen::SparseMatrix<double> Sparse_matrix; // column-major; symmetric matrices only

/// Largest magnitude a cotangent may take. A corner angle below about 1e-4 rad (or above pi - 1e-4)
/// only appears once a face has collapsed during the contraction; its true cotangent tends to
/// infinity and would swamp the system. Clamping keeps the weights finite while still pulling such
/// faces shut; the attraction weights of collapsed vertices are already large, so the exact value
/// does not matter (paper, Section 4: "we check for degenerate faces and avoid ... infinity values").
constexpr double max_cotangent = 1e4;

/// A face whose height is below `degenerate_face_threshold` times its longest edge (twice its area
/// below threshold * longest^2) has collapsed: its cotangents are noise, and clamped values of 1e4 on
/// thousands of such faces make the normal equations indefinite in floating point. Such a face
/// contributes nothing to L, so a fully collapsed region is held by its attraction weights alone and
/// stops moving, which is what the paper's weight update aims at. The test is scale-free. 1e-4 is
/// the largest value with which the contraction converges on every mesh of CGAL's data set (1e-3
/// freezes thin parts too early and leaves the solver unstable on the elephant).
constexpr double degenerate_face_threshold = 1e-4;

/// Cotangent of the angle between `u` and `w`, guarded for degenerate corners (see `max_cotangent`).
/// A corner with a zero-length side has no angle; it gets weight 0.
inline double guarded_cotangent(const Eigen::RowVector3d& u, const Eigen::RowVector3d& w)
{
  const double cos_part = u.dot(w);
  const double sin_part = u.cross(w).norm();
  const double lengths = u.norm() * w.norm();
  if(!(lengths > 0.) || !std::isfinite(lengths))
    return 0.;
  if(sin_part <= std::abs(cos_part) / max_cotangent)
    return cos_part >= 0. ? max_cotangent : -max_cotangent;
  return cos_part / sin_part;
}

/// The cotangent Laplacian with a fixed pattern. `assemble()` refills it from new positions.
class Cotangent_laplacian
{
public:
  Cotangent_laplacian() = default;

  explicit Cotangent_laplacian(const Indexed_mesh& mesh) { build_pattern(mesh); }

  void build_pattern(const Indexed_mesh& mesh)
  {
    faces_ = &mesh.faces;
    const int n = static_cast<int>(mesh.number_of_vertices());
    const std::vector<std::pair<int, int> > edges = unique_edges(mesh.faces);

    std::vector<Eigen::Triplet<double> > entries;
    entries.reserve(2 * edges.size() + static_cast<std::size_t>(n));
    for(int i = 0; i < n; ++i)
      entries.emplace_back(i, i, 1.);
    for(const auto& e : edges)
    {
      entries.emplace_back(e.first, e.second, 1.);
      entries.emplace_back(e.second, e.first, 1.);
    }
    matrix_.resize(n, n);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    matrix_.makeCompressed();

    // For each face corner k: value slots of (a, b), (b, a), (a, a), (b, b) where (a, b) is the
    // edge opposite to corner k.
    slots_.resize(mesh.faces.size());
    for(std::size_t f = 0; f < mesh.faces.size(); ++f)
      for(int k = 0; k < 3; ++k)
      {
        const int a = mesh.faces[f][static_cast<std::size_t>((k + 1) % 3)];
        const int b = mesh.faces[f][static_cast<std::size_t>((k + 2) % 3)];
        slots_[f][static_cast<std::size_t>(k)] = {slot(a, b), slot(b, a), slot(a, a), slot(b, b)};
      }
  }

  /// Recomputes the values of L from positions `p` (equation 1). O(number of faces).
  void assemble(const Positions& p)
  {
    double* values = matrix_.valuePtr();
    std::fill(values, values + matrix_.nonZeros(), 0.);
    const std::vector<Triangle>& faces = *faces_;
    for(std::size_t f = 0; f < faces.size(); ++f)
    {
      const Eigen::RowVector3d p0 = p.row(faces[f][0]), p1 = p.row(faces[f][1]), p2 = p.row(faces[f][2]);
      const double longest = std::max({(p1 - p0).squaredNorm(), (p2 - p1).squaredNorm(), (p0 - p2).squaredNorm()});
      const double twice_area = (p1 - p0).cross(p2 - p0).norm();
      if(!(twice_area > degenerate_face_threshold * longest))
        continue;
      for(int k = 0; k < 3; ++k)
      {
        const int c = faces[f][static_cast<std::size_t>(k)];
        const int a = faces[f][static_cast<std::size_t>((k + 1) % 3)];
        const int b = faces[f][static_cast<std::size_t>((k + 2) % 3)];
        // each edge gets the cotangent of the angle opposite to it from each of its two faces
        const double w = guarded_cotangent(p.row(a) - p.row(c), p.row(b) - p.row(c));
        const std::array<int, 4>& s = slots_[f][static_cast<std::size_t>(k)];
        values[s[0]] += w;
        values[s[1]] += w;
        values[s[2]] -= w;
        values[s[3]] -= w;
      }
    }
  }

  const Sparse_matrix& matrix() const { return matrix_; }

private:
  int slot(int row, int col) const
  {
    // column-major: entries of column `col` are sorted by row
    const int* begin = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
    const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - matrix_.innerIndexPtr());
  }

  const std::vector<Triangle>* faces_ = nullptr;
  Sparse_matrix matrix_;
  std::vector<std::array<std::array<int, 4>, 3> > slots_;
};

/// Area of every face at positions `p`. Units: length^2.
inline void face_areas(const std::vector<Triangle>& faces, const Positions& p, std::vector<double>& areas)
{
  areas.resize(faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Eigen::RowVector3d u = p.row(faces[f][1]) - p.row(faces[f][0]);
    const Eigen::RowVector3d w = p.row(faces[f][2]) - p.row(faces[f][0]);
    areas[f] = 0.5 * u.cross(w).norm();
  }
}

/// One-ring area A_i of every vertex: the sum of the areas of its incident faces (Section 4, the
/// quantity that drives the attraction weights W_H,i).
inline void one_ring_areas(const std::vector<Triangle>& faces, const Positions& p, std::size_t n,
                           std::vector<double>& ring_areas)
{
  ring_areas.assign(n, 0.);
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Eigen::RowVector3d u = p.row(faces[f][1]) - p.row(faces[f][0]);
    const Eigen::RowVector3d w = p.row(faces[f][2]) - p.row(faces[f][0]);
    const double area = 0.5 * u.cross(w).norm();
    for(int v : faces[f])
      ring_areas[static_cast<std::size_t>(v)] += area;
  }
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_COTANGENT_LAPLACIAN_H

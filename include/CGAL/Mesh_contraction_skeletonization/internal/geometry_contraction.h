// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Geometry contraction (paper, Section 4, equations 2 and 3 and the iteration after them)
//
// Each iteration t solves, in the least-squares sense, the over-determined system (2)
//     [ W_L^t L^t ]             [      0      ]
//     [ W_H^t     ] V^{t+1}  =  [ W_H^t V^t   ]
// i.e. minimises the energy (3)  ||W_L L V'||^2 + sum_i W_H,i^2 ||v'_i - v_i||^2, through its normal
// equations
//     (L W_L^2 L + W_H^2) V^{t+1} = W_H^2 V^t             (L is symmetric),
// a symmetric positive definite n x n system (W_H > 0) with one right-hand side per coordinate.
// Then W_L <- s_L W_L, W_H,i <- W_H,i^0 sqrt(A_i^0 / A_i^{t+1}), and L is rebuilt from V^{t+1}.
//
// Units: W_H is dimensionless, L is dimensionless (cotangents), so W_L must be dimensionless too for
// the energy to scale uniformly with the mesh; see `initial_contraction_weight()`.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_GEOMETRY_CONTRACTION_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_GEOMETRY_CONTRACTION_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_options.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/cotangent_laplacian.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// The contraction's parameters: the user's options of Step 1 (documented, with their defaults, in
/// Mesh_contraction_skeletonization_options) and two internal bounds.
struct Contraction_parameters
{
  explicit Contraction_parameters(const Mesh_contraction_skeletonization_options& options = {})
    : attraction_weight(options.attraction_weight), contraction_strength(options.contraction_strength),
      initial_contraction_weight(options.initial_contraction_weight),
      contraction_weight_growth(options.contraction_weight_growth),
      volume_ratio_threshold(options.volume_ratio_threshold), max_iterations(options.max_iterations)
  {}

  double attraction_weight;          // W_H^0
  double contraction_strength;       // kappa in W_L^0 = kappa * (surface area / mean face area)
  double initial_contraction_weight; // if positive, W_L^0 as is
  double contraction_weight_growth;  // s_L
  double volume_ratio_threshold;     // epsilon_vol
  std::size_t max_iterations;
  /// The plateau guard stops when the best volume ratio is below plateau_factor * epsilon_vol and two
  /// iterations did not improve it (see Geometry_contraction::step()).
  double plateau_factor = 100.;
  /// Upper bound on W_H,i / W_H^0, i.e. on sqrt(A_i^0 / A_i^t). A fully collapsed one-ring has zero
  /// area and would get an infinite weight; 1e4 is far above anything the iteration needs (a vertex
  /// whose ring shrank 1e8 times does not move any more) and keeps the system well scaled.
  double max_attraction_ratio = 1e4;
};

/// W_L^0 = kappa * S / A_mean, with S the surface area and A_mean the mean face area.
///
/// Why not the paper's W_L^0 = 1e-3 sqrt(A_mean): with the (dimensionless) cotangent Laplacian,
/// (L V)_i ~ A_i * (mean curvature) ~ h^2 / R for edge length h and feature radius R, while the
/// attraction term is a plain length. A surface detail of wavelength lambda is damped by the first
/// solve when W_L * A_i / lambda^2 is of order one. Making that ratio independent of the mesh's size
/// *and* of its sampling density needs W_L proportional to (a length of the model)^2 / A_mean; we take
/// the surface area as the model's squared length, so W_L^0 = kappa * S / A_mean (dimensionless,
/// unchanged by uniform scaling, and unchanged by subdivision, which divides A_mean and A_i by the
/// same factor). The paper's sqrt(A_mean) has the dimension of a length: the same shape scaled by
/// 1000 would be contracted a million times more strongly in the first iteration.
inline double default_initial_contraction_weight(const std::vector<Triangle>& faces, const Positions& p,
                                                 double kappa)
{
  std::vector<double> areas;
  face_areas(faces, p, areas);
  double total = 0.;
  for(double a : areas)
    total += a;
  if(!(total > 0.))
    return 0.;
  const double mean = total / static_cast<double>(areas.size());
  return kappa * total / mean;
}

/// M = L D L + diag(h) with a fixed sparsity pattern (that of L * L), refilled in place.
class Normal_equation_matrix
{
public:
  void build_pattern(const Sparse_matrix& laplacian)
  {
    // structural pattern of L * L (the 2-ring), kept even where values happen to cancel
    const int n = static_cast<int>(laplacian.cols());
    std::vector<Eigen::Triplet<double> > entries;
    std::vector<int> mark(static_cast<std::size_t>(n), -1);
    for(int j = 0; j < n; ++j)
      for(Sparse_matrix::InnerIterator kit(laplacian, j); kit; ++kit)
        for(Sparse_matrix::InnerIterator iit(laplacian, static_cast<int>(kit.row())); iit; ++iit)
        {
          const int i = static_cast<int>(iit.row());
          if(mark[static_cast<std::size_t>(i)] != j)
          {
            mark[static_cast<std::size_t>(i)] = j;
            entries.emplace_back(i, j, 1.);
          }
        }
    matrix_.resize(n, n);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    matrix_.makeCompressed();
    work_.assign(static_cast<std::size_t>(n), 0.);
  }

  /// M = L diag(d) L + diag(h). L must have the pattern given to `build_pattern()`.
  void assemble(const Sparse_matrix& laplacian, const std::vector<double>& d, const std::vector<double>& h)
  {
    const int n = static_cast<int>(laplacian.cols());
    for(int j = 0; j < n; ++j)
    {
      // column j of L D L = sum_k L(:, k) d_k L(k, j), scattered into work_, gathered into M(:, j)
      for(Sparse_matrix::InnerIterator kit(laplacian, j); kit; ++kit)
      {
        const int k = static_cast<int>(kit.row());
        const double scale = d[static_cast<std::size_t>(k)] * kit.value();
        for(Sparse_matrix::InnerIterator iit(laplacian, k); iit; ++iit)
          work_[static_cast<std::size_t>(iit.row())] += iit.value() * scale;
      }
      for(Sparse_matrix::InnerIterator mit(matrix_, j); mit; ++mit)
      {
        double& w = work_[static_cast<std::size_t>(mit.row())];
        mit.valueRef() = w;
        w = 0.;
      }
      matrix_.coeffRef(j, j) += h[static_cast<std::size_t>(j)];
    }
  }

  const Sparse_matrix& matrix() const { return matrix_; }

private:
  Sparse_matrix matrix_;
  std::vector<double> work_;
};

/// Why a contraction step could not be carried out.
enum class Contraction_status { ok, solver_failed, non_finite };

/// The iterative contraction of Section 4 on an `Indexed_mesh`.
template <class SolverTraits>
class Geometry_contraction
{
public:
  typedef typename SolverTraits::Dense_matrix Dense_matrix;

  Geometry_contraction(const Indexed_mesh& mesh, const Contraction_parameters& parameters)
    : mesh_(mesh), parameters_(parameters), positions_(mesh.points)
  {
    // The solve runs on positions translated to their centroid and divided by the bounding-box
    // diagonal. In exact arithmetic that changes nothing (L is scale invariant and L 1 = 0); in
    // floating point, L t for a translation t is only zero up to rounding, and W_L^2 (up to 1e8 and
    // more) amplifies that rounding: an elephant moved 2.5 diagonals away lost two of its three
    // cycles before this normalisation.
    if(positions_.rows() > 0)
    {
      centre_ = positions_.colwise().mean();
      scale_ = bounding_box_diagonal(positions_);
      if(!(scale_ > 0.))
        scale_ = 1.;
      positions_ = (positions_.rowwise() - centre_) / scale_;
    }
    output_ = mesh.points;
    const std::size_t n = mesh.number_of_vertices();
    laplacian_.build_pattern(mesh);
    one_ring_areas(mesh.faces, positions_, n, original_ring_areas_);
    attraction_.assign(n, parameters_.attraction_weight);
    contraction_weight_ = parameters_.initial_contraction_weight > 0.
                            ? parameters_.initial_contraction_weight
                            : default_initial_contraction_weight(mesh.faces, positions_,
                                                                 parameters_.contraction_strength);
    initial_contraction_weight_ = contraction_weight_;
    original_volume_ = signed_volume(mesh.faces, positions_);
    volume_ratio_ = original_volume_ != 0. ? 1. : 0.;
  }

  /// One iteration (steps 1 to 3 of Section 4). Positions are unchanged if it fails.
  Contraction_status step(SolverTraits& solver)
  {
    const std::size_t n = mesh_.number_of_vertices();
    laplacian_.assemble(positions_); // L^t from V^t (step 3 of the previous iteration)
    if(!pattern_analyzed_)
      normal_matrix_.build_pattern(laplacian_.matrix());

    // A factorization can fail once W_L^2 L^2 swamps W_H^2 in floating point (seen on a noisy
    // elephant after 20 iterations). Each retry halves W_L, which makes the matrix better
    // conditioned; the iteration then goes on with the weight that worked.
    Dense_matrix next;
    Contraction_status status = Contraction_status::solver_failed;
    for(int attempt = 0; attempt < 8 && status != Contraction_status::ok; ++attempt)
    {
      if(attempt > 0)
        contraction_weight_ *= 0.5;
      status = solve(solver, n, next);
    }
    if(status != Contraction_status::ok)
      return status;
    positions_ = next;
    output_ = (positions_ * scale_).rowwise() + centre_;

    // === Step 2: W_L <- s_L W_L,  W_H,i <- W_H,i^0 sqrt(A_i^0 / A_i^{t+1})
    contraction_weight_ *= parameters_.contraction_weight_growth;
    one_ring_areas(mesh_.faces, positions_, n, current_ring_areas_);
    const double max_ratio = parameters_.max_attraction_ratio;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double a0 = original_ring_areas_[i], at = current_ring_areas_[i];
      double ratio = max_ratio;
      if(at > 0. && a0 > 0.)
        ratio = std::min(max_ratio, std::sqrt(a0 / at));
      else if(!(a0 > 0.))
        ratio = 1.; // a vertex whose ring was degenerate from the start keeps its initial weight
      attraction_[i] = parameters_.attraction_weight * ratio;
    }

    ++iterations_;
    volume_ratio_ = original_volume_ != 0. ? std::abs(signed_volume(mesh_.faces, positions_) / original_volume_) : 0.;

    // === Plateau guard (not in the paper)
    // Once the shape is thin, the signed volume is dominated by folds and rounding: on CGAL's cow,
    // bull, femur and triceratops it reaches ~1e-6 after 5 to 8 iterations, then oscillates between
    // 1e-6 and 1e-4 while W_L keeps doubling, until the normal equations break down (bull, femur) or
    // the thin parts are pulled into spikes (cow, triceratops: 72 and 81 terminals). So when the best
    // ratio so far is below `plateau_factor` * epsilon_vol and two iterations in a row did not improve
    // it, the contraction stops and goes back to its thinnest iterate. A ratio that still decreases,
    // however slowly, never triggers it.
    if(volume_ratio_ < best_volume_ratio_)
    {
      best_volume_ratio_ = volume_ratio_;
      best_positions_ = positions_;
      iterations_without_progress_ = 0;
    }
    else if(++iterations_without_progress_ >= 2
            && best_volume_ratio_ < parameters_.plateau_factor * parameters_.volume_ratio_threshold)
    {
      positions_ = best_positions_;
      output_ = (positions_ * scale_).rowwise() + centre_;
      volume_ratio_ = best_volume_ratio_;
      stopped_at_plateau_ = true;
    }
    return Contraction_status::ok;
  }

  // Assembles M = W_L^2 L^2 + W_H^2 and solves M V' = W_H^2 V (normal equations of system (2)).
  Contraction_status solve(SolverTraits& solver, std::size_t n, Dense_matrix& next)
  {
    squared_contraction_.assign(n, contraction_weight_ * contraction_weight_);
    squared_attraction_.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      squared_attraction_[i] = attraction_[i] * attraction_[i];
    normal_matrix_.assemble(laplacian_.matrix(), squared_contraction_, squared_attraction_);

    if(!pattern_analyzed_)
    {
      if(!solver.analyze_pattern(normal_matrix_.matrix()))
        return Contraction_status::solver_failed;
      pattern_analyzed_ = true;
    }
    if(!solver.factorize(normal_matrix_.matrix()))
      return Contraction_status::solver_failed;

    Dense_matrix rhs(static_cast<Eigen::Index>(n), 3);
    for(std::size_t i = 0; i < n; ++i)
      rhs.row(static_cast<Eigen::Index>(i)) = squared_attraction_[i] * positions_.row(static_cast<Eigen::Index>(i));
    next = positions_;
    if(!solver.solve(rhs, next))
      return Contraction_status::solver_failed;
    if(!next.allFinite())
      return Contraction_status::non_finite;
    return Contraction_status::ok;
  }

  /// Volume ratio below epsilon_vol, or stopped on a plateau just above it (see the plateau guard).
  bool is_converged() const { return volume_ratio_ < parameters_.volume_ratio_threshold || stopped_at_plateau_; }
  bool stopped_at_plateau() const { return stopped_at_plateau_; }
  bool reached_iteration_limit() const { return iterations_ >= parameters_.max_iterations; }

  /// Contracted positions, in the input's coordinates.
  const Positions& positions() const { return output_; }
  Contraction_parameters& parameters() { return parameters_; }
  std::size_t iterations() const { return iterations_; }
  double volume_ratio() const { return volume_ratio_; }
  double original_volume() const { return original_volume_; }
  double initial_contraction_weight() const { return initial_contraction_weight_; }

private:
  const Indexed_mesh& mesh_;
  Contraction_parameters parameters_;
  Positions positions_;                 // normalised: (p - centre_) / scale_
  Positions output_;                    // positions_ in the input's coordinates
  Eigen::RowVector3d centre_ = Eigen::RowVector3d::Zero();
  double scale_ = 1.;
  Cotangent_laplacian laplacian_;
  Normal_equation_matrix normal_matrix_;
  bool pattern_analyzed_ = false;
  std::vector<double> original_ring_areas_, current_ring_areas_;
  std::vector<double> attraction_;
  std::vector<double> squared_contraction_, squared_attraction_;
  double contraction_weight_ = 0., initial_contraction_weight_ = 0.;
  double original_volume_ = 0., volume_ratio_ = 1.;
  double best_volume_ratio_ = 2.;
  Positions best_positions_;
  std::size_t iterations_without_progress_ = 0;
  bool stopped_at_plateau_ = false;
  std::size_t iterations_ = 0;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_GEOMETRY_CONTRACTION_H

// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_EIGEN_NORMAL_EQUATION_SOLVER_TRAITS_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_EIGEN_NORMAL_EQUATION_SOLVER_TRAITS_H

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <vector>

namespace CGAL {

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Model of `NormalEquationSolverTraits` built on an Eigen sparse direct solver.
///
/// The contraction solves, once per iteration, the normal equations \f$ M X = B \f$ of the
/// over-determined system of equation (2) of the paper, where \f$ M \f$ is symmetric positive
/// definite and keeps one sparsity pattern through all iterations. This class analyses that pattern
/// (fill-reducing ordering) on the first call of `analyze_pattern()`, factors the values on each call
/// of `factorize()`, and solves the three coordinates with one factor.
///
/// \tparam EigenSparseSolver an Eigen sparse solver for symmetric positive definite matrices
///         with `analyzePattern()`, `factorize()`, `solve()` and `info()`;
///         default: `Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> >`.
///
/// \cgalModels `NormalEquationSolverTraits`
template <class EigenSparseSolver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > >
class Eigen_normal_equation_solver_traits
{
public:
  /// Sparse matrix type (symmetric, column-major, compressed).
  typedef Eigen::SparseMatrix<double> Matrix;
  /// Dense right-hand side / solution type: one column per coordinate.
  typedef Eigen::Matrix<double, Eigen::Dynamic, 3> Dense_matrix;

  /// Computes the fill-reducing ordering and symbolic factorization of the pattern of `m`.
  /// Returns `false` if the solver reports an error.
  bool analyze_pattern(const Matrix& m)
  {
    solver_.analyzePattern(m);
    return solver_.info() == Eigen::Success;
  }

  /// Factors `m`, whose pattern is the one given to the last `analyze_pattern()` call.
  /// Returns `false` if `m` is not numerically positive definite.
  bool factorize(const Matrix& m)
  {
    solver_.factorize(m);
    return solver_.info() == Eigen::Success;
  }

  /// Solves \f$ M X = B \f$ with the last factor. On entry `x` holds the previous positions, which a
  /// direct solver ignores (iterative models use it as a warm start).
  bool solve(const Dense_matrix& b, Dense_matrix& x)
  {
    x = solver_.solve(b);
    return solver_.info() == Eigen::Success && x.allFinite();
  }

private:
  EigenSparseSolver solver_;
};

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_EIGEN_NORMAL_EQUATION_SOLVER_TRAITS_H

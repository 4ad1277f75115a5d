/// \ingroup PkgMeshContractionSkeletonizationConcepts
/// \cgalConcept
///
/// The sparse solver of the geometry contraction (paper, Section 4). Every contraction iteration
/// solves, in the least-squares sense, the over-determined system (2) of the paper through its
/// normal equations
/// \f[ \left(\mathbf{L} \mathbf{W}_L^2 \mathbf{L} + \mathbf{W}_H^2\right) \mathbf{V}^{t+1} = \mathbf{W}_H^2 \mathbf{V}^t, \f]
/// an \f$ n \times n \f$ symmetric positive definite system (\f$ n \f$: number of vertices) with
/// three right-hand sides, the x, y and z coordinates.
///
/// The mesh connectivity never changes during the contraction, so the matrix keeps one sparsity
/// pattern (that of \f$ \mathbf{L}^2 \f$, the 2-rings of the vertices) through all iterations;
/// only its values change. A model can therefore analyse the pattern once (`analyze_pattern()`,
/// e.g. a fill-reducing ordering and a symbolic factorization), factor the values once per iteration
/// (`factorize()`), and solve the three coordinates with that factor (`solve()`).
///
/// The calls come in this order: `analyze_pattern()` once, then for every iteration `factorize()`
/// followed by one `solve()`. When the contraction restarts (after a change of one of its initial
/// weights), the same object gets `analyze_pattern()` again, with the same pattern. A model is
/// default constructible.
///
/// This is the idea of \cgal's `NormalEquationSparseLinearAlgebraTraits_d`, reduced to what the
/// contraction needs and with an explicit pattern-analysis step.
///
/// \cgalHasModel `CGAL::Eigen_normal_equation_solver_traits`
class NormalEquationSolverTraits
{
public:
  /// \name Types
  /// @{

  /// The sparse matrix type: `Eigen::SparseMatrix<double>` (column-major, compressed, both
  /// triangles stored). The contraction assembles its normal-equation matrix in this type.
  typedef unspecified_type Matrix;

  /// The dense right-hand side and solution type: an Eigen dense matrix of doubles with one row
  /// per vertex and three columns (x, y, z), constructible from and convertible to
  /// `Eigen::Matrix<double, Eigen::Dynamic, 3>`, e.g. that type itself.
  typedef unspecified_type Dense_matrix;

  /// @}

  /// \name Operations
  /// @{

  /// Prepares the factorization of matrices with the sparsity pattern of `m` (the values of `m`
  /// may be ignored). Called once per contraction, before the first `factorize()`.
  /// Returns `false` on failure, which stops the contraction with a
  /// `CGAL::Mesh_contraction_skeletonization_error` of kind `SOLVER_FAILURE`.
  bool analyze_pattern(const Matrix& m);

  /// Factors `m`, which has the pattern given to `analyze_pattern()` and new values: symmetric
  /// positive definite in exact arithmetic. Returns `false` if the factorization fails.
  bool factorize(const Matrix& m);

  /// Solves \f$ M X = B \f$ for the three columns of `b` with the matrix \f$ M \f$ of the last
  /// `factorize()`. On entry, `x` holds the current positions \f$ \mathbf{V}^t \f$, a good initial
  /// guess that an iterative solver can use as a warm start (a direct solver ignores it); on exit it
  /// holds the solution. Returns `false` if the solve fails; the contraction also rejects a solution
  /// with a non-finite entry.
  bool solve(const Dense_matrix& b, Dense_matrix& x);

  /// @}
};

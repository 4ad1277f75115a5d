/// \ingroup PkgMeshContractionSkeletonizationConcepts
/// \cgalConcept
///
/// The geometric traits of `CGAL::Mesh_contraction_skeletonization` and
/// `CGAL::extract_mesh_contraction_skeleton()`.
///
/// The package computes in `double` on its own copy of the input positions, so it needs very little
/// from the traits: read the three coordinates of an input point, and build the points and vectors
/// it returns (skeleton node positions, contracted positions, contraction displacements). This page
/// lists exactly what the code uses.
///
/// \cgalHasModel every \cgal kernel, e.g. `CGAL::Exact_predicates_inexact_constructions_kernel` or
/// `CGAL::Simple_cartesian<double>`; the default traits are the kernel of the point type of the
/// vertex point map (`CGAL::Kernel_traits`).
class MeshContractionSkeletonizationTraits
{
public:
  /// \name Types
  /// @{

  /// The point type: the value type of the vertex point map, and the type of the skeleton nodes'
  /// `point`. Default constructible and copyable.
  typedef unspecified_type Point_3;

  /// The vector type returned by `CGAL::Mesh_contraction_skeletonization::contraction_displacement()`.
  typedef unspecified_type Vector_3;

  /// @}

  /// \name Functors
  /// @{

  /// A function object with `operator()(const Point_3& p)` returning the x coordinate of `p`, as a
  /// number type that `CGAL::to_double()` accepts.
  typedef unspecified_type Compute_x_3;

  /// Same as `Compute_x_3` for the y coordinate.
  typedef unspecified_type Compute_y_3;

  /// Same as `Compute_x_3` for the z coordinate.
  typedef unspecified_type Compute_z_3;

  /// A function object with `Point_3 operator()(double x, double y, double z)`, the point of
  /// coordinates (x, y, z).
  typedef unspecified_type Construct_point_3;

  /// A function object with `Vector_3 operator()(double x, double y, double z)`, the vector of
  /// coordinates (x, y, z).
  typedef unspecified_type Construct_vector_3;

  /// @}

  /// \name Operations
  /// @{

  /// Returns a `Compute_x_3`.
  Compute_x_3 compute_x_3_object() const;
  /// Returns a `Compute_y_3`.
  Compute_y_3 compute_y_3_object() const;
  /// Returns a `Compute_z_3`.
  Compute_z_3 compute_z_3_object() const;
  /// Returns a `Construct_point_3`.
  Construct_point_3 construct_point_3_object() const;
  /// Returns a `Construct_vector_3`.
  Construct_vector_3 construct_vector_3_object() const;

  /// @}
};

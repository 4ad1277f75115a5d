// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the geometry contraction (paper, Section 4): the cotangent Laplacian of equation (1),
// convergence of the iteration on CGAL's meshes, invariance under similarity transformations and
// reordering, insensitivity to resolution, robustness to degenerate triangles, both mesh types, and
// the public API (visitor, parameters, errors).

#define BOOST_TEST_MODULE Mesh_contraction_skeletonization contraction
// The other mesh types of the mesh_types suite: Polyhedron_3 and (if CMake found it) OpenMesh. Their
// graph traits may come before or after the package's header (both orders compile).
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#ifdef MCS_TEST_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#endif

#include <boost/test/data/monomorphic.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "mcs_test_compare.h"
#include "mcs_test_shapes.h"
#include "mcs/memory_reuse.h"
#include "mcs/read_triangle_mesh.h"

#include <CGAL/Mesh_contraction_skeletonization.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/cotangent_laplacian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/generators.h>

#ifdef MCS_TEST_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace bdata = boost::unit_test::data;
using namespace mcs_test;
namespace internal = CGAL::Mesh_contraction_internal;

namespace {

// === Helpers

/// Dense copy of the Laplacian in *input* vertex order (undoing the canonical permutation).
std::vector<std::vector<double> > dense_input_order(const internal::Indexed_mesh& m, const internal::Sparse_matrix& L)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<std::vector<double> > D(n, std::vector<double>(n, 0.));
  for(int col = 0; col < L.outerSize(); ++col)
    for(internal::Sparse_matrix::InnerIterator it(L, col); it; ++it)
      D[m.input_index[std::size_t(it.row())]][m.input_index[std::size_t(col)]] = it.value();
  return D;
}

/// Checks the two structural properties of equation (1) on any mesh: every row sums to zero (up to
/// rounding relative to the row's magnitude) and L is exactly symmetric; all values finite.
void check_rows_sum_to_zero_and_symmetric(const internal::Sparse_matrix& L, const std::string& what)
{
  const internal::Sparse_matrix Lt = L.transpose();
  std::vector<double> sum(std::size_t(L.rows()), 0.), magnitude(std::size_t(L.rows()), 0.);
  double asymmetry = 0.;
  bool finite = true;
  for(int col = 0; col < L.outerSize(); ++col)
    for(internal::Sparse_matrix::InnerIterator it(L, col); it; ++it)
    {
      finite = finite && std::isfinite(it.value());
      sum[std::size_t(it.row())] += it.value();
      magnitude[std::size_t(it.row())] += std::abs(it.value());
      asymmetry = std::max(asymmetry, std::abs(it.value() - Lt.coeff(it.row(), col)));
    }
  BOOST_TEST_REQUIRE(finite, what << ": the Laplacian has a non-finite value");
  std::size_t worst = 0;
  double worst_ratio = 0.;
  for(std::size_t i = 0; i < sum.size(); ++i)
  {
    const double ratio = magnitude[i] > 0. ? std::abs(sum[i]) / magnitude[i] : 0.;
    if(ratio > worst_ratio)
    {
      worst_ratio = ratio;
      worst = i;
    }
  }
  // a row sum accumulates ~10 terms: a few ulps of the row's magnitude
  BOOST_TEST(worst_ratio <= 1e-13, what << ": row " << worst << " sums to " << sum[worst] << " (row magnitude "
                                        << magnitude[worst] << ")");
  BOOST_TEST(asymmetry == 0., what << ": L differs from its transpose by " << asymmetry);
}

Mesh right_corner_tetrahedron(double scale)
{
  const std::vector<Point> p = {Point(0, 0, 0), Point(scale, 0, 0), Point(0, scale, 0), Point(0, 0, scale)};
  return mesh_from_arrays(p, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

double max_abs_difference(const std::vector<std::vector<double> >& a, const std::vector<std::vector<double> >& b)
{
  double d = 0.;
  for(std::size_t i = 0; i < a.size(); ++i)
    for(std::size_t j = 0; j < a.size(); ++j)
      d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}

/// Contraction of one mesh with the defaults: contracted positions in the mesh's vertex order.
struct Contraction
{
  std::size_t iterations = 0;
  double volume_ratio = 1.;
  bool converged = false;
  std::vector<Point> contracted;
  std::vector<Vector> displacement;
};

Contraction contract(const Mesh& mesh)
{
  Skeletonization s(mesh);
  s.contract_until_convergence();
  Contraction c;
  c.iterations = s.iterations();
  c.volume_ratio = s.volume_ratio();
  c.converged = s.is_converged();
  for(Vertex v : mesh.vertices())
  {
    c.contracted.push_back(s.contracted_point(v));
    c.displacement.push_back(s.contraction_displacement(v));
  }
  return c;
}

const Mesh& cached_mesh(const std::string& name)
{
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if(it == cache.end())
    it = cache.emplace(name, read_mesh(name)).first;
  return it->second;
}

const Contraction& cached_contraction(const std::string& name)
{
  static std::map<std::string, Contraction> cache;
  auto it = cache.find(name);
  if(it == cache.end())
    it = cache.emplace(name, contract(cached_mesh(name))).first;
  return it->second;
}

bool all_finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }
bool all_finite(const Vector& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

double distance_to_segment(const Point& p, const Point& a, const Point& b)
{
  const Vector ab = b - a;
  const double l = ab.squared_length();
  const double t = l > 0. ? std::clamp((p - a) * ab / l, 0., 1.) : 0.;
  return distance(p, a + t * ab);
}

/// RMS distance of the contracted vertices to the unrefined skeleton (the polyline they are
/// collapsed onto by the surgery): how far the contracted shape is from a curve.
double contracted_thickness(const Mesh& mesh, Skeletonization& s)
{
  Skeleton skeleton;
  s.connectivity_surgery(skeleton);
  double sum = 0.;
  for(Vertex v : mesh.vertices())
  {
    const Point c = s.contracted_point(v);
    double best = std::numeric_limits<double>::infinity();
    for(auto e : CGAL::make_range(boost::edges(skeleton)))
      best = std::min(best, distance_to_segment(c, skeleton[source(e, skeleton)].point, skeleton[target(e, skeleton)].point));
    for(auto n : CGAL::make_range(boost::vertices(skeleton)))
      best = std::min(best, distance(c, skeleton[n].point));
    sum += best * best;
  }
  return std::sqrt(sum / double(mesh.number_of_vertices()));
}

const std::vector<std::string> convergence_meshes = {"elephant.off", "armadillo.off", "camel.off", "man.off", "dino.off"};

} // namespace

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(laplacian)

// Right-angled corner tetrahedron (0, e1, e2, e3), edge length s: three right isosceles faces at the
// origin and one equilateral face. Equation (1), w_ij = cot(alpha_ij) + cot(beta_ij):
//   edge (0, e_k): opposite angles are the 45-degree corners of two right faces: w = 1 + 1 = 2;
//   edge (e_k, e_l): opposite the right angle (cot = 0) and a 60-degree corner: w = 1/sqrt(3);
//   L_ii = -sum_j w_ij: L_00 = -6, L_kk = -(2 + 2/sqrt(3)).
// Cotangents are scale free, so the same values must come out at every scale.
BOOST_DATA_TEST_CASE(corner_tetrahedron_values, bdata::make(std::vector<double>{1., 1e8, 1e-8}), scale)
{
  const Mesh mesh = right_corner_tetrahedron(scale);
  const internal::Indexed_mesh m = indexed_mesh(mesh);
  internal::Cotangent_laplacian laplacian(m);
  laplacian.assemble(m.points);
  const auto L = dense_input_order(m, laplacian.matrix());
  const double w_short = 1. / std::sqrt(3.);
  const double expected[4][4] = {{-6., 2., 2., 2.},
                                 {2., -(2. + 2. * w_short), w_short, w_short},
                                 {2., w_short, -(2. + 2. * w_short), w_short},
                                 {2., w_short, w_short, -(2. + 2. * w_short)}};
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j)
      BOOST_TEST(L[std::size_t(i)][std::size_t(j)] == expected[i][j], boost::test_tools::tolerance(1e-12));
  check_rows_sum_to_zero_and_symmetric(laplacian.matrix(), "corner tetrahedron at scale " + std::to_string(scale));
}

// Regular tetrahedron: every corner is 60 degrees, every edge in two faces: w = 2 cot 60 = 2/sqrt(3),
// L_ii = -3 w = -2 sqrt(3). Checked after a random rotation and a translation (a similarity must not
// change the cotangents).
BOOST_AUTO_TEST_CASE(regular_tetrahedron_values_after_similarity)
{
  const std::vector<Point> p = {Point(1, 1, 1), Point(1, -1, -1), Point(-1, 1, -1), Point(-1, -1, 1)};
  const Similarity t = random_rotation(11);
  Mesh mesh = mesh_from_arrays(p, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
  mesh = transformed(mesh, [&t](const Point& q) { return t(q) + Vector(5., -7., 3.); });
  const internal::Indexed_mesh m = indexed_mesh(mesh);
  internal::Cotangent_laplacian laplacian(m);
  laplacian.assemble(m.points);
  const auto L = dense_input_order(m, laplacian.matrix());
  for(std::size_t i = 0; i < 4; ++i)
    for(std::size_t j = 0; j < 4; ++j)
      BOOST_TEST(L[i][j] == (i == j ? -2. * std::sqrt(3.) : 2. / std::sqrt(3.)), boost::test_tools::tolerance(1e-12));
}

// Rows sum to zero, L symmetric, one structural entry per edge, on real meshes and at extreme scales.
BOOST_DATA_TEST_CASE(rows_sum_to_zero_and_symmetric,
                     bdata::make(std::vector<std::string>{"elephant.off", "knot.off", "eight.off"})
                       * bdata::make(std::vector<double>{1., 1e8, 1e-8}),
                     name, scale)
{
  const Mesh mesh = transformed(cached_mesh(name), [scale](const Point& p) { return CGAL::ORIGIN + scale * (p - CGAL::ORIGIN); });
  const internal::Indexed_mesh m = indexed_mesh(mesh);
  internal::Cotangent_laplacian laplacian(m);
  laplacian.assemble(m.points);
  check_rows_sum_to_zero_and_symmetric(laplacian.matrix(), name + " at scale " + std::to_string(scale));
  // sparsity: the diagonal plus both directions of every edge, nothing else
  BOOST_TEST(std::size_t(laplacian.matrix().nonZeros()) == mesh.number_of_vertices() + 2 * mesh.number_of_edges());

  // scale invariance of the values themselves (cotangents are dimensionless)
  const internal::Indexed_mesh m1 = indexed_mesh(cached_mesh(name));
  internal::Cotangent_laplacian unit(m1);
  unit.assemble(m1.points);
  const internal::Sparse_matrix difference = laplacian.matrix() - unit.matrix();
  double largest = 0.;
  for(int col = 0; col < unit.matrix().outerSize(); ++col)
    for(internal::Sparse_matrix::InnerIterator it(unit.matrix(), col); it; ++it)
      largest = std::max(largest, std::abs(it.value()));
  BOOST_TEST(difference.coeffs().cwiseAbs().maxCoeff() <= 1e-9 * largest,
             name << ": scaling by " << scale << " changes L by " << difference.coeffs().cwiseAbs().maxCoeff());
}

// Sign convention stated in cotangent_laplacian.h: (L V)_i = sum_j w_ij (v_j - v_i) points inward
// on a convex surface (the paper's delta_i = -4 A_i kappa_i n_i); contraction relies on it.
BOOST_AUTO_TEST_CASE(laplacian_points_inward_on_a_sphere)
{
  const Mesh sphere = make_sphere(2., 24, 12);
  const internal::Indexed_mesh m = indexed_mesh(sphere);
  internal::Cotangent_laplacian laplacian(m);
  laplacian.assemble(m.points);
  const internal::Positions LV = laplacian.matrix() * m.points;
  std::size_t outward = 0;
  for(Eigen::Index i = 0; i < m.points.rows(); ++i)
    if(!(LV.row(i).dot(m.points.row(i)) < 0.))
      ++outward;
  BOOST_TEST(outward == 0u, outward << " of " << m.points.rows() << " vertices have L V pointing outward");
}

// Equation (1) on faces of zero area must not produce NaN or infinity (paper: "we check for
// degenerate faces and avoid any possible numerical errors").
BOOST_AUTO_TEST_CASE(finite_on_degenerate_triangles)
{
  const Mesh mesh = with_degenerate_triangles(cached_mesh("elephant.off"), 40);
  const internal::Indexed_mesh m = indexed_mesh(mesh);
  internal::Cotangent_laplacian laplacian(m);
  laplacian.assemble(m.points);
  check_rows_sum_to_zero_and_symmetric(laplacian.matrix(), "elephant with degenerate triangles");
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(convergence)

// Issue 2: volume ratio <= 1e-6 within 20 iterations with the defaults on CGAL's meshes.
BOOST_DATA_TEST_CASE(reaches_volume_threshold_within_20_iterations, bdata::make(convergence_meshes), name)
{
  const Contraction& c = cached_contraction(name);
  BOOST_TEST(c.converged, name << ": not converged after " << c.iterations << " iterations, volume ratio " << c.volume_ratio);
  BOOST_TEST(c.volume_ratio <= 1e-6, name << ": volume ratio " << c.volume_ratio);
  BOOST_TEST(c.iterations <= 20u, name << ": " << c.iterations << " iterations");
  std::size_t bad = 0;
  for(std::size_t i = 0; i < c.contracted.size(); ++i)
    if(!all_finite(c.contracted[i]) || !all_finite(c.displacement[i]))
      ++bad;
  BOOST_TEST(bad == 0u, name << ": " << bad << " vertices with non-finite contracted positions");
}

// Each iteration removes volume: the volume ratio decreases monotonically (a stalled or growing
// volume is what makes other implementations stop early).
BOOST_AUTO_TEST_CASE(volume_decreases_every_iteration)
{
  const Mesh& mesh = cached_mesh("elephant.off");
  Skeletonization s(mesh);
  double previous = s.volume_ratio();
  BOOST_TEST(previous == 1.);
  while(!s.is_converged() && s.iterations() < 30)
  {
    s.contract_geometry();
    BOOST_TEST(s.volume_ratio() < previous, "iteration " << s.iterations() << ": volume ratio " << s.volume_ratio()
                                                          << " after " << previous);
    previous = s.volume_ratio();
  }
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(invariance)

// Issue 2: the contracted shape is the same up to the transform, in the same number of iterations.
// Tolerance: the transformed input differs from the exact image by rounding (~1e-16 relative), which
// the iteration may amplify; the result must stay far below the skeleton-level tolerance of issue 4
// (0.5% of the diagonal) at *every* vertex, and on average below 0.05%.
BOOST_DATA_TEST_CASE(contracted_shape_under_similarity,
                     bdata::make(std::vector<std::string>{"elephant.off", "dino.off"})
                       * bdata::make(std::vector<Similarity>{uniform_scaling(1e-3), uniform_scaling(1e3),
                                                             random_rotation(1), random_rotation(2),
                                                             translation(2.5, -1.5, 4.)}),
                     name, transform)
{
  const Mesh& mesh = cached_mesh(name);
  const Contraction& reference = cached_contraction(name);
  const double diagonal = bbox_diagonal(mesh);
  // translations are given in diagonals of the mesh
  Similarity similarity = transform;
  for(double& c : similarity.translation)
    c *= diagonal;
  const Contraction moved = contract(transformed(mesh, similarity));
  BOOST_TEST(moved.iterations == reference.iterations, name << ", " << transform << ": " << moved.iterations << " iterations instead of "
                                                            << reference.iterations);
  BOOST_TEST(moved.converged);
  double worst = 0., sum = 0.;
  std::size_t worst_vertex = 0;
  for(std::size_t i = 0; i < reference.contracted.size(); ++i)
  {
    const double d = distance(similarity.inverse(moved.contracted[i]), reference.contracted[i]);
    sum += d;
    if(d > worst)
    {
      worst = d;
      worst_vertex = i;
    }
  }
  const double mean = sum / double(reference.contracted.size());
  BOOST_TEST(worst <= 5e-3 * diagonal, name << ", " << transform << ": vertex " << worst_vertex << " contracts to a point "
                                            << 100. * worst / diagonal << "% of the diagonal away from its image "
                                            << "(mean over vertices " << 100. * mean / diagonal << "%)");
  BOOST_TEST(mean <= 5e-4 * diagonal, name << ", " << transform << ": mean deviation " << 100. * mean / diagonal << "% of the diagonal");
}

// The initial contraction weight W_L^0 = kappa S / mean face area is dimensionless (the reason it
// replaces the paper's 1e-3 sqrt(A)): the same for a scaled copy.
BOOST_DATA_TEST_CASE(initial_contraction_weight_is_scale_free, bdata::make(std::vector<double>{1e-3, 1e3}), scale)
{
  const Mesh& mesh = cached_mesh("elephant.off");
  const Mesh scaled = transformed(mesh, uniform_scaling(scale));
  const Skeletonization a(mesh), b(scaled);
  BOOST_TEST(a.initial_contraction_weight() == b.initial_contraction_weight(), boost::test_tools::tolerance(1e-9));
}

// A shuffled vertex and face order gives the *same* contraction, bit for bit (the package sorts
// vertices canonically before anything else).
BOOST_DATA_TEST_CASE(contracted_shape_under_shuffling,
                     bdata::make(std::vector<std::string>{"elephant.off", "knot.off"}) * bdata::make(std::vector<unsigned>{1u, 2u}),
                     name, seed)
{
  const Mesh& mesh = cached_mesh(name);
  const Shuffled_mesh shuffle = shuffled(mesh, seed);
  Skeletonization reference(mesh), s(shuffle.mesh);
  reference.contract_until_convergence();
  s.contract_until_convergence();
  BOOST_TEST(s.iterations() == reference.iterations());
  BOOST_TEST(s.volume_ratio() == reference.volume_ratio());
  std::size_t different = 0;
  for(Vertex v : shuffle.mesh.vertices())
    if(s.contracted_point(v) != reference.contracted_point(shuffle.original_of.at(v)))
      ++different;
  BOOST_TEST(different == 0u, name << " shuffled with seed " << seed << ": " << different << " vertices contract elsewhere");
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(resolution)

// Issue 2: a mesh and its Loop subdivision contract in a similar number of iterations to a shape of
// similar thickness. Measures (lengths relative to the bounding-box diagonal):
//   depth     = mean |contraction displacement| (how far the surface travels: about the local radius);
//   thickness = RMS distance of the contracted vertices to their own unrefined skeleton.
// Tolerances: iterations within +-3 (issue 2). The subdivided mesh samples the same shape, but Loop
// subdivision is approximating and moves the surface by a fraction of a coarse edge length h; so the
// depths may differ by at most h, and both contracted shapes must be thinner than h / 4 (the coarse
// mesh cannot resolve anything below its edge length, so a contraction "to a curve" means well
// below it) and within h / 4 of each other.
BOOST_DATA_TEST_CASE(subdivision_converges_alike,
                     bdata::make(std::vector<std::string>{"elephant.off", "dino.off", "knot.off"}), name)
{
  const Mesh& coarse = cached_mesh(name);
  const Mesh fine = loop_subdivided(coarse, 1);
  const double diagonal = bbox_diagonal(coarse);
  const double h = mean_edge_length(coarse);
  Skeletonization a(coarse), b(fine);
  a.contract_until_convergence();
  b.contract_until_convergence();
  BOOST_TEST(a.is_converged());
  BOOST_TEST(b.is_converged());
  const long difference = long(a.iterations()) - long(b.iterations());
  BOOST_TEST(std::abs(difference) <= 3, name << ": " << a.iterations() << " iterations, subdivided " << b.iterations());

  const auto depth = [](const Mesh& m, const Skeletonization& s) {
    double sum = 0.;
    for(Vertex v : m.vertices())
      sum += std::sqrt(s.contraction_displacement(v).squared_length());
    return sum / double(m.number_of_vertices());
  };
  const double depth_a = depth(coarse, a), depth_b = depth(fine, b);
  BOOST_TEST(std::abs(depth_a - depth_b) <= h, name << ": mean displacement " << depth_a / diagonal << " vs subdivided "
                                                    << depth_b / diagonal << " diagonals; coarse edge length "
                                                    << h / diagonal);
  const double thick_a = contracted_thickness(coarse, a), thick_b = contracted_thickness(fine, b);
  BOOST_TEST(thick_a <= 0.25 * h, name << ": contracted thickness " << thick_a / h << " coarse edge lengths");
  BOOST_TEST(thick_b <= 0.25 * h, name << " subdivided: contracted thickness " << thick_b / h << " coarse edge lengths");
  BOOST_TEST(std::abs(thick_a - thick_b) <= 0.25 * h,
             name << ": thickness " << thick_a / h << " vs " << thick_b / h << " coarse edge lengths");
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(degenerate)

// Zero-area and zero-edge-length triangles (see with_degenerate_triangles()): no NaN or infinity in
// any output of any step, and the contraction still converges.
BOOST_DATA_TEST_CASE(no_nan_anywhere, bdata::make(std::vector<std::string>{"sphere", "elephant.off", "knot.off"}), name)
{
  const Mesh base = name == "sphere" ? make_sphere(1., 24, 12) : cached_mesh(name);
  const Mesh mesh = with_degenerate_triangles(base, 30);
  // the test mesh must really contain zero-area faces
  std::size_t zero_area = 0;
  for(Face f : mesh.faces())
  {
    const auto h = mesh.halfedge(f);
    if(CGAL::collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))))
      ++zero_area;
  }
  BOOST_TEST_REQUIRE(zero_area >= 30u);
  BOOST_TEST_REQUIRE(CGAL::is_closed(mesh));

  Skeletonization s(mesh);
  std::size_t non_finite_ratios = 0;
  s.contract_until_convergence([&non_finite_ratios](std::size_t, double ratio) {
    if(!std::isfinite(ratio))
      ++non_finite_ratios;
    return true;
  });
  BOOST_TEST(non_finite_ratios == 0u);
  BOOST_TEST(s.is_converged(), name << ": volume ratio " << s.volume_ratio() << " after " << s.iterations() << " iterations");
  std::size_t bad = 0;
  for(Vertex v : mesh.vertices())
    if(!all_finite(s.contracted_point(v)) || !all_finite(s.contraction_displacement(v)))
      ++bad;
  BOOST_TEST(bad == 0u, name << ": " << bad << " non-finite contracted positions");

  Skeleton skeleton;
  s.connectivity_surgery(skeleton);
  s.refine_embedding(skeleton);
  std::size_t bad_nodes = 0;
  for(auto n : CGAL::make_range(boost::vertices(skeleton)))
    if(!all_finite(skeleton[n].point) || !std::isfinite(skeleton[n].radius))
      ++bad_nodes;
  BOOST_TEST(bad_nodes == 0u, name << ": " << bad_nodes << " skeleton nodes with non-finite position or radius");
  BOOST_TEST(check_partition(skeleton, mesh) == "");
  BOOST_TEST(invariants(skeleton).cycles == long(total_genus(mesh)));
}

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(mesh_types)

// Runs the package on `other`, another halfedge graph holding the same vertices and faces as the
// Surface_mesh `mesh`, and on `mesh`, and checks that the results are the same bit for bit (the
// package copies positions into its canonical order): iterations, volume ratio, the partition of the
// other graph's vertices, and the skeleton (nodes, edges, regions, radii). `more` gets both
// skeletonizations for checks of its own.
template <class OtherMesh, class MoreChecks>
void check_same_result_as_surface_mesh(const OtherMesh& other, const Mesh& mesh, const std::string& name,
                                       const MoreChecks& more)
{
  typedef CGAL::Mesh_contraction_skeletonization<OtherMesh> Other_skeletonization;
  Other_skeletonization os(other);
  Skeletonization ss(mesh);
  typename Other_skeletonization::Skeleton other_skeleton;
  Skeleton mesh_skeleton;
  os(other_skeleton);
  ss(mesh_skeleton);
  BOOST_TEST(os.iterations() == ss.iterations());
  BOOST_TEST(os.volume_ratio() == ss.volume_ratio());
  BOOST_TEST(check_partition(other_skeleton, other) == "");
  const Canonical_skeleton a = canonical(other_skeleton, other), b = canonical(mesh_skeleton, mesh);
  BOOST_TEST((a == b), name << ": " << first_difference(a, b));
  more(os, ss);
}

// Issue 2: the package works with Surface_mesh and Polyhedron_3, and the two give the same result.
BOOST_DATA_TEST_CASE(polyhedron_and_surface_mesh_agree, bdata::make(std::vector<std::string>{"elephant.off", "eight.off"}), name)
{
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  Polyhedron poly;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(mesh_path(name), poly));
  const Mesh& mesh = cached_mesh(name);
  check_same_result_as_surface_mesh(poly, mesh, name, [&](const auto& ps, const Skeletonization& ss) {
    // contracted positions, matched through the input positions (unique in these meshes)
    std::map<Key, Point> by_position;
    for(Vertex v : mesh.vertices())
      by_position[key(mesh.point(v))] = ss.contracted_point(v);
    std::size_t different = 0;
    for(auto v : vertices(poly))
      if(by_position.at(key(v->point())) != ps.contracted_point(v))
        ++different;
    BOOST_TEST(different == 0u, name << ": " << different << " vertices contract differently in Polyhedron_3");
  });
}

#ifdef MCS_TEST_OPENMESH
// OpenMesh's default traits keep float coordinates (and its OFF reader reads floats whatever the
// traits): a mesh that went through them is another input, rounded to single precision. With double
// coordinates and the same vertices and faces, OpenMesh must give the Surface_mesh result bit for bit.
struct Openmesh_double_traits : public OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
typedef OpenMesh::TriMesh_ArrayKernelT<Openmesh_double_traits> Open_mesh;

BOOST_DATA_TEST_CASE(openmesh_and_surface_mesh_agree, bdata::make(std::vector<std::string>{"elephant.off", "eight.off"}), name)
{
  const Mesh& mesh = cached_mesh(name);
  Open_mesh om;
  std::map<Vertex, Open_mesh::VertexHandle> handle;
  for(Vertex v : mesh.vertices())
    handle[v] = om.add_vertex(Open_mesh::Point(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()));
  for(auto f : mesh.faces())
  {
    std::vector<Open_mesh::VertexHandle> corners;
    for(Vertex v : vertices_around_face(mesh.halfedge(f), mesh))
      corners.push_back(handle.at(v));
    om.add_face(corners);
  }
  BOOST_TEST_REQUIRE(om.n_faces() == mesh.number_of_faces());
  check_same_result_as_surface_mesh(om, mesh, name, [](const auto&, const Skeletonization&) {});
}
#endif

BOOST_AUTO_TEST_SUITE_END()

// =====================================================================================================
BOOST_AUTO_TEST_SUITE(api)

// Most files are clean closed surfaces; the repair then writes the halfedge structure directly
// (add_faces_of_closed_soup) instead of adding face by face. The mesh must be the soup itself: the
// same vertices, every polygon as a face in the file's order with its orientation, a valid
// structure without border.
BOOST_DATA_TEST_CASE(repair_keeps_a_clean_closed_soup, boost::unit_test::data::make(std::vector<std::string>{"elephant.off", "eight.off", "camel.off"}), name)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  CGAL::read_polygon_soup_for_skeletonization(mesh_path(name), points, polygons);
  Mesh mesh;
  CGAL::Triangle_mesh_repair_report report;
  CGAL::repair_triangle_mesh(points, polygons, mesh, report, name);
  BOOST_TEST_REQUIRE(report.notices.empty()); // the file is clean: nothing was repaired
  BOOST_TEST(mesh.is_valid(false));
  BOOST_TEST(CGAL::is_closed(mesh));
  BOOST_TEST_REQUIRE(mesh.number_of_vertices() == points.size());
  BOOST_TEST_REQUIRE(mesh.number_of_faces() == polygons.size());
  std::size_t moved_points = 0, changed_faces = 0, stale_vertex_halfedges = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
    moved_points += mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(report.input_to_mesh[i]))) != points[i];
  for(std::size_t k = 0; k < polygons.size(); ++k)
  {
    std::vector<std::size_t> face;
    for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(k))), mesh))
      face.push_back(report.mesh_to_input[v]);
    const auto start = std::find(face.begin(), face.end(), polygons[k].front());
    if(start != face.end())
      std::rotate(face.begin(), start, face.end());
    changed_faces += face != polygons[k];
  }
  for(Mesh::Vertex_index v : mesh.vertices())
    stale_vertex_halfedges += mesh.target(mesh.halfedge(v)) != v;
  BOOST_TEST(moved_points == 0u);
  BOOST_TEST(changed_faces == 0u);
  BOOST_TEST(stale_vertex_halfedges == 0u);
}

// AddressSanitizer replaces malloc, and its mallopt() accepts nothing: the check is for glibc's own.
#if defined(__SANITIZE_ADDRESS__)
#define MCS_TEST_MALLOC_REPLACED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define MCS_TEST_MALLOC_REPLACED 1
#endif
#endif
#if defined(__GLIBC__) && !defined(MCS_TEST_MALLOC_REPLACED)
// The command-line tool's allocator setting: glibc must accept both values (it refuses an mmap
// threshold above 32 MiB on 64-bit systems, and the call would then change nothing).
BOOST_AUTO_TEST_CASE(allocator_setting_is_accepted)
{
  BOOST_TEST(CGAL::keep_freed_memory_for_reuse());
}
#endif

BOOST_AUTO_TEST_CASE(defaults_are_the_papers)
{
  const Skeletonization s(cached_mesh("eight.off"));
  BOOST_TEST(s.options().attraction_weight == 1.);        // W_H^0
  BOOST_TEST(s.options().contraction_weight_growth == 2.); // s_L
  BOOST_TEST(s.options().volume_ratio_threshold == 1e-6); // epsilon_vol
  BOOST_TEST(s.options().shape_weight == 1.);             // w_a
  BOOST_TEST(s.options().sampling_weight == 0.1);         // w_b
  BOOST_TEST(s.options().junction_merge_ratio == 0.9);    // Section 6
  BOOST_TEST(s.options().max_iterations == 30u);
  BOOST_TEST(s.iterations() == 0u);
  BOOST_TEST(s.volume_ratio() == 1.);
  BOOST_TEST(!s.is_converged());
}

// The visitor sees every iteration once, in order, with the current volume ratio.
BOOST_AUTO_TEST_CASE(visitor_called_once_per_iteration)
{
  Skeletonization s(cached_mesh("elephant.off"));
  std::vector<std::size_t> seen;
  std::vector<double> ratios;
  const std::size_t done = s.contract_until_convergence([&](std::size_t iteration, double ratio) {
    seen.push_back(iteration);
    ratios.push_back(ratio);
    return true;
  });
  BOOST_TEST(done == s.iterations());
  BOOST_TEST_REQUIRE(seen.size() == s.iterations());
  for(std::size_t k = 0; k < seen.size(); ++k)
    BOOST_TEST(seen[k] == k + 1);
  BOOST_TEST(ratios.back() == s.volume_ratio());
  BOOST_TEST(s.is_converged());
}

// Returning false stops the contraction after that iteration; it can be resumed later.
BOOST_AUTO_TEST_CASE(visitor_stops_early)
{
  Skeletonization s(cached_mesh("elephant.off"));
  std::size_t calls = 0;
  s.contract_until_convergence([&calls](std::size_t iteration, double) {
    ++calls;
    return iteration < 2;
  });
  BOOST_TEST(calls == 2u);
  BOOST_TEST(s.iterations() == 2u);
  BOOST_TEST(!s.is_converged());
  BOOST_TEST(s.volume_ratio() < 1.);
  s.contract_until_convergence();
  BOOST_TEST(s.is_converged());
  BOOST_TEST(s.iterations() == cached_contraction("elephant.off").iterations);

  // the free function's visitor named parameter stops it the same way
  std::size_t free_calls = 0;
  Skeleton skeleton;
  CGAL::extract_mesh_contraction_skeleton(cached_mesh("elephant.off"), skeleton,
                                          CGAL::parameters::visitor([&free_calls](std::size_t, double) {
                                            ++free_calls;
                                            return free_calls < 3;
                                          }));
  BOOST_TEST(free_calls == 3u);
  BOOST_TEST(num_vertices(skeleton) > 0u);
}

// max_iterations bounds the loop; reaching it is not an error, is_converged() tells.
BOOST_AUTO_TEST_CASE(iteration_limit)
{
  Skeletonization s(cached_mesh("elephant.off"));
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.max_iterations = 3; });
  BOOST_TEST(s.contract_until_convergence() == 3u);
  BOOST_TEST(s.iterations() == 3u);
  BOOST_TEST(!s.is_converged());
}

// Changing an initial weight restarts the contraction from the input positions.
BOOST_AUTO_TEST_CASE(changing_initial_weights_resets)
{
  const Mesh& mesh = cached_mesh("eight.off");
  Skeletonization s(mesh);
  s.contract_until_convergence();
  BOOST_TEST(s.iterations() > 0u);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.contraction_strength = 4e-3; });
  BOOST_TEST(s.iterations() == 0u);
  for(Vertex v : mesh.vertices())
    BOOST_TEST_REQUIRE(s.contracted_point(v) == mesh.point(v));
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.initial_contraction_weight = 7.; });
  BOOST_TEST(s.initial_contraction_weight() == 7.);
  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.initial_contraction_weight = 0.; });
  BOOST_TEST(s.initial_contraction_weight() == Skeletonization(mesh).initial_contraction_weight() * 2.,
             boost::test_tools::tolerance(1e-12)); // kappa doubled from 2e-3 to 4e-3
}

template <class F>
void expect_error(F f, CGAL::Mesh_contraction_skeletonization_error::Kind kind, const std::string& what)
{
  bool thrown = false;
  try
  {
    f();
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    thrown = true;
    BOOST_TEST(e.kind() == kind, what << ": wrong kind of error (" << e.what() << ")");
    BOOST_TEST(std::string(e.what()).size() > 0u);
  }
  BOOST_TEST(thrown, what << ": no Mesh_contraction_skeletonization_error thrown");
}

BOOST_AUTO_TEST_CASE(invalid_parameters_throw)
{
  typedef CGAL::Mesh_contraction_skeletonization_error E;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Skeletonization s(cached_mesh("eight.off"));
  for(double bad : {0., -1., nan, inf})
  {
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.attraction_weight = bad; }); }, E::INVALID_PARAMETER, "attraction_weight " + std::to_string(bad));
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.contraction_strength = bad; }); }, E::INVALID_PARAMETER, "contraction_strength " + std::to_string(bad));
  }
  for(double bad : {1., 0.5, -2., nan})
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.contraction_weight_growth = bad; }); }, E::INVALID_PARAMETER, "contraction_weight_growth " + std::to_string(bad));
  for(double bad : {0., 1., -1e-6, 2., nan})
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.volume_ratio_threshold = bad; }); }, E::INVALID_PARAMETER, "volume_ratio_threshold " + std::to_string(bad));
  for(double bad : {-1., nan})
  {
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.initial_contraction_weight = bad; }); }, E::INVALID_PARAMETER, "initial_contraction_weight");
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.shape_weight = bad; }); }, E::INVALID_PARAMETER, "shape_weight");
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.sampling_weight = bad; }); }, E::INVALID_PARAMETER, "sampling_weight");
  }
  for(double bad : {-0.1, 1.5, nan})
    expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.junction_merge_ratio = bad; }); }, E::INVALID_PARAMETER, "junction_merge_ratio");
  expect_error([&] { mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.max_iterations = 0; }); }, E::INVALID_PARAMETER, "max_iterations 0");

  // the parameters are unchanged by the refused calls
  BOOST_TEST(s.options().attraction_weight == 1.);
  BOOST_TEST(s.options().volume_ratio_threshold == 1e-6);

  // the same checks behind the free function's named parameters
  Skeleton skeleton;
  expect_error([&] { CGAL::extract_mesh_contraction_skeleton(cached_mesh("eight.off"), skeleton, CGAL::parameters::contraction_weight_growth(0.5)); },
               E::INVALID_PARAMETER, "free function, contraction_weight_growth 0.5");
  expect_error([&] { CGAL::extract_mesh_contraction_skeleton(cached_mesh("eight.off"), skeleton, CGAL::parameters::number_of_iterations(0)); },
               E::INVALID_PARAMETER, "free function, number_of_iterations 0");
}

BOOST_AUTO_TEST_CASE(invalid_input_throws)
{
  typedef CGAL::Mesh_contraction_skeletonization_error E;
  expect_error([] { Skeletonization s{Mesh()}; }, E::EMPTY_MESH, "empty mesh");

  Mesh open = make_sphere(1., 12, 6);
  CGAL::Euler::remove_face(open.halfedge(*open.faces().begin()), open);
  expect_error([&open] { Skeletonization s(open); }, E::OPEN_MESH, "sphere with a hole");

  Mesh cube; // a closed quad mesh
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(0, 1, 1), Point(0, 0, 1),
                        Point(1, 0, 1), Point(1, 1, 1), cube);
  expect_error([&cube] { Skeletonization s(cube); }, E::NOT_TRIANGLE_MESH, "quad mesh");

  Mesh nan_mesh = make_sphere(1., 12, 6);
  nan_mesh.point(*nan_mesh.vertices().begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  expect_error([&nan_mesh] { Skeletonization s(nan_mesh); }, E::NON_FINITE_POINT, "NaN coordinate");

  // coordinates whose squares overflow or underflow: a clear error instead of a crash (at 1e155 a
  // squared distance became infinite and CGAL's exact predicates raised SIGFPE) or of every node on
  // 0 (at 1e-200)
  for(const double scale : {1e155, 1e-160})
  {
    Mesh scaled = make_sphere(1., 12, 6);
    for(auto v : scaled.vertices())
      scaled.point(v) = Point(scaled.point(v).x() * scale, scaled.point(v).y() * scale, scaled.point(v).z() * scale);
    expect_error([&scaled] { Skeletonization s(scaled); }, E::COORDINATE_OUT_OF_RANGE, "sphere scaled by " + std::to_string(scale));
  }

  // (a non-manifold vertex cannot be built in a Surface_mesh through add_face(), which refuses it;
  // so NON_MANIFOLD is not tested here)

  Skeletonization s(cached_mesh("eight.off"));
  Skeleton skeleton;
  expect_error([&] { s.refine_embedding(skeleton); }, E::WRONG_STEP_ORDER, "refinement before surgery");
}

// === The solver concept (NormalEquationSolverTraits), with models other than the default

// Wraps the default model and records what the contraction asks of it; `fail_factorizations` makes
// that many factorizations fail, `non_finite_solves` that many solves return NaN. The contraction
// default-constructs its model, hence the counters of the whole process.
struct Solver_log
{
  std::size_t analyses = 0, factorizations = 0, solves = 0, malformed_solve_arguments = 0;
  std::size_t fail_factorizations = 0, non_finite_solves = 0;
  Eigen::Index rows = 0;
};
Solver_log solver_log;

struct Recording_solver_traits
{
  typedef CGAL::Eigen_normal_equation_solver_traits<>::Matrix Matrix;
  typedef CGAL::Eigen_normal_equation_solver_traits<>::Dense_matrix Dense_matrix;
  bool analyze_pattern(const Matrix& m)
  {
    ++solver_log.analyses;
    solver_log.rows = m.rows();
    return solver_.analyze_pattern(m);
  }
  bool factorize(const Matrix& m)
  {
    ++solver_log.factorizations;
    if(solver_log.fail_factorizations > 0)
    {
      --solver_log.fail_factorizations;
      return false;
    }
    return solver_.factorize(m);
  }
  bool solve(const Dense_matrix& b, Dense_matrix& x)
  {
    ++solver_log.solves;
    // the concept: b has one row per vertex, and on entry x holds the current positions
    if(x.rows() != solver_log.rows || b.rows() != solver_log.rows || !x.allFinite())
      ++solver_log.malformed_solve_arguments;
    const bool ok = solver_.solve(b, x);
    if(solver_log.non_finite_solves > 0)
    {
      --solver_log.non_finite_solves;
      x(0, 0) = std::numeric_limits<double>::quiet_NaN();
    }
    return ok;
  }
  CGAL::Eigen_normal_equation_solver_traits<> solver_;
};

typedef CGAL::Mesh_contraction_skeletonization<Mesh, CGAL::Default, CGAL::Default, Recording_solver_traits>
  Recorded_skeletonization;

// The calls come as the concept says: the pattern analysed once per contraction (again after a
// restart), then one factorization and one solve per iteration, on n x n systems; and a model that
// computes what the default computes gives the default's result, bit for bit.
BOOST_AUTO_TEST_CASE(solver_concept_call_order)
{
  const Mesh& mesh = cached_mesh("elephant.off");
  solver_log = Solver_log();
  Recorded_skeletonization s(mesh);
  s.contract_until_convergence();
  BOOST_TEST(solver_log.analyses == 1u);
  BOOST_TEST(solver_log.factorizations == s.iterations());
  BOOST_TEST(solver_log.solves == s.iterations());
  BOOST_TEST(solver_log.rows == Eigen::Index(mesh.number_of_vertices()));
  BOOST_TEST(solver_log.malformed_solve_arguments == 0u);
  BOOST_TEST(s.iterations() == cached_contraction("elephant.off").iterations);
  Skeletonization reference(mesh);
  reference.contract_until_convergence();
  std::size_t different = 0;
  for(Vertex v : mesh.vertices())
    different += s.contracted_point(v) != reference.contracted_point(v);
  BOOST_TEST(different == 0u);

  mcs_test::change_options(s, [&](CGAL::Mesh_contraction_skeletonization_options& o) { o.contraction_strength = 4e-3; }); // a restart: the pattern is analysed again
  s.contract_geometry();
  BOOST_TEST(solver_log.analyses == 2u);
}

// A failed factorization is retried with W_L halved (the matrix is then better conditioned), and
// the contraction goes on; so is a solution with a non-finite entry.
BOOST_AUTO_TEST_CASE(solver_failures_are_retried)
{
  const Mesh& mesh = cached_mesh("eight.off");
  for(int kind = 0; kind < 2; ++kind)
  {
    solver_log = Solver_log();
    (kind == 0 ? solver_log.fail_factorizations : solver_log.non_finite_solves) = 2;
    Recorded_skeletonization s(mesh);
    s.contract_until_convergence();
    BOOST_TEST(s.is_converged());
    BOOST_TEST(solver_log.factorizations == s.iterations() + 2u);
    Skeleton skeleton;
    s(skeleton);
    const Skeleton_invariants inv = invariants(skeleton);
    BOOST_TEST(inv.cycles == long(total_genus(mesh)), inv.str()); // eight.off: genus 2
    BOOST_TEST(inv.components == 1u);
  }
}

// A solver that keeps failing stops the contraction with SOLVER_FAILURE after the first attempt and
// seven retries, and leaves the contracted positions as they were before that iteration.
BOOST_AUTO_TEST_CASE(persistent_solver_failure_throws)
{
  const Mesh& mesh = cached_mesh("eight.off");
  solver_log = Solver_log();
  Recorded_skeletonization s(mesh);
  s.contract_geometry();
  std::vector<Point> before;
  for(Vertex v : mesh.vertices())
    before.push_back(s.contracted_point(v));
  solver_log.fail_factorizations = std::numeric_limits<std::size_t>::max();
  const std::size_t factorizations = solver_log.factorizations;
  expect_error([&] { s.contract_geometry(); }, CGAL::Mesh_contraction_skeletonization_error::SOLVER_FAILURE,
               "a solver that always fails");
  BOOST_TEST(solver_log.factorizations - factorizations == 8u);
  BOOST_TEST(s.iterations() == 1u);
  std::size_t moved = 0, k = 0;
  for(Vertex v : mesh.vertices())
    moved += s.contracted_point(v) != before[k++];
  BOOST_TEST(moved == 0u);
}

// Other Eigen solvers plug in through Eigen_normal_equation_solver_traits: Eigen's LLT, and CHOLMOD's
// supernodal factorization where the build found it (the manual's "Solver concept" names it; it is
// faster than the default only for direct solves of about 100k vertices and more). Rounding differs
// from the default's, so the skeleton is compared by its topology and mapping.
template <class SolverTraits>
void check_other_solver(const std::string& name)
{
  typedef CGAL::Mesh_contraction_skeletonization<Mesh, CGAL::Default, CGAL::Default, SolverTraits> Solver_skeletonization;
  const Mesh& mesh = cached_mesh(name);
  Solver_skeletonization s(mesh);
  typename Solver_skeletonization::Skeleton skeleton;
  s(skeleton);
  BOOST_TEST(s.is_converged());
  const Skeleton_invariants inv = invariants(skeleton);
  BOOST_TEST(inv.cycles == long(total_genus(mesh)), name << ": " << inv.str());
  BOOST_TEST(inv.components == 1u);
  const std::string partition = check_partition(skeleton, mesh);
  BOOST_TEST(partition.empty(), name << ": " << partition);
}

BOOST_DATA_TEST_CASE(other_eigen_solvers_plug_in, bdata::make(std::vector<std::string>{"elephant.off", "eight.off"}), name)
{
  check_other_solver<CGAL::Eigen_normal_equation_solver_traits<Eigen::SimplicialLLT<Eigen::SparseMatrix<double> > > >(name);
#ifdef MCS_TEST_CHOLMOD
  check_other_solver<CGAL::Eigen_normal_equation_solver_traits<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double> > > >(name);
#endif
}

BOOST_AUTO_TEST_SUITE_END()

// === The documented concepts and the options: a traits class written from
// MeshContractionSkeletonizationTraits alone, the visitor's hooks, the typed named parameters.
BOOST_AUTO_TEST_SUITE(concepts)

// Whether two skeletons are the same bit for bit: positions, radii, regions, edges.
bool same_skeleton(const Skeleton& a, const Skeleton& b)
{
  if(num_vertices(a) != num_vertices(b) || num_edges(a) != num_edges(b))
    return false;
  for(std::size_t k = 0; k < num_vertices(a); ++k)
    if(a[k].point != b[k].point || a[k].radius != b[k].radius || a[k].vertices != b[k].vertices)
      return false;
  for(auto e : CGAL::make_range(edges(a)))
    if(!boost::edge(source(e, a), target(e, a), b).second)
      return false;
  return true;
}

// The value type of a named parameter.
template <class NamedParameter>
struct value_of;
template <class T, class Tag, class Base>
struct value_of<CGAL::Named_function_parameters<T, Tag, Base> >
{
  typedef T type;
};

namespace minimal {
// Exactly what the concept page lists, nothing more: no kernel, no arithmetic on points.
struct Point_3
{
  double xyz[3] = {0., 0., 0.};
};
struct Vector_3
{
  double xyz[3] = {0., 0., 0.};
};
struct Traits
{
  typedef minimal::Point_3 Point_3;
  typedef minimal::Vector_3 Vector_3;
  struct Compute_x_3 { double operator()(const Point_3& p) const { return p.xyz[0]; } };
  struct Compute_y_3 { double operator()(const Point_3& p) const { return p.xyz[1]; } };
  struct Compute_z_3 { double operator()(const Point_3& p) const { return p.xyz[2]; } };
  struct Construct_point_3
  {
    Point_3 operator()(double x, double y, double z) const { return Point_3{{x, y, z}}; }
  };
  struct Construct_vector_3
  {
    Vector_3 operator()(double x, double y, double z) const { return Vector_3{{x, y, z}}; }
  };
  Compute_x_3 compute_x_3_object() const { return Compute_x_3(); }
  Compute_y_3 compute_y_3_object() const { return Compute_y_3(); }
  Compute_z_3 compute_z_3_object() const { return Compute_z_3(); }
  Construct_point_3 construct_point_3_object() const { return Construct_point_3(); }
  Construct_vector_3 construct_vector_3_object() const { return Construct_vector_3(); }
};
// A readable property map from the mesh's vertices to minimal points.
struct Point_map
{
  typedef Vertex key_type;
  typedef Point_3 value_type;
  typedef Point_3 reference;
  typedef boost::readable_property_map_tag category;
  const Mesh* mesh = nullptr;
  friend Point_3 get(const Point_map& map, Vertex v)
  {
    const Point& p = map.mesh->point(v);
    return Point_3{{p.x(), p.y(), p.z()}};
  }
};
} // namespace minimal

BOOST_AUTO_TEST_CASE(traits_written_from_the_concept_alone)
{
  typedef CGAL::Mesh_contraction_skeletonization<Mesh, minimal::Traits, minimal::Point_map> Minimal_skeletonization;
  const Mesh& mesh = cached_mesh("elephant.off");
  Minimal_skeletonization minimal_run(mesh, minimal::Point_map{&mesh});
  Minimal_skeletonization::Skeleton minimal_skeleton;
  minimal_run(minimal_skeleton);
  Skeletonization kernel_run(mesh);
  Skeleton kernel_skeleton;
  kernel_run(kernel_skeleton);
  // the same doubles in, the same skeleton out
  BOOST_TEST_REQUIRE(num_vertices(minimal_skeleton) == num_vertices(kernel_skeleton));
  BOOST_TEST_REQUIRE(num_edges(minimal_skeleton) == num_edges(kernel_skeleton));
  std::size_t different = 0;
  for(std::size_t k = 0; k < num_vertices(kernel_skeleton); ++k)
  {
    const Point& p = kernel_skeleton[k].point;
    const minimal::Point_3& q = minimal_skeleton[k].point;
    different += p.x() != q.xyz[0] || p.y() != q.xyz[1] || p.z() != q.xyz[2]
                 || minimal_skeleton[k].vertices != kernel_skeleton[k].vertices;
  }
  BOOST_TEST(different == 0u);
  // the displacement goes through Construct_vector_3(x, y, z)
  const Vertex v = *mesh.vertices().begin();
  const minimal::Vector_3 d = minimal_run.contraction_displacement(v);
  const K::Vector_3 e = kernel_run.contraction_displacement(v);
  BOOST_TEST(d.xyz[0] == e.x());
  BOOST_TEST(d.xyz[1] == e.y());
  BOOST_TEST(d.xyz[2] == e.z());
  // the free function with the same traits and point map as named parameters
  Minimal_skeletonization::Skeleton from_function;
  CGAL::extract_mesh_contraction_skeleton(
    mesh, from_function, CGAL::parameters::geom_traits(minimal::Traits()).vertex_point_map(minimal::Point_map{&mesh}));
  BOOST_TEST(num_vertices(from_function) == num_vertices(kernel_skeleton));
}

// Records every hook in the order it was called.
struct Recording_visitor : CGAL::Mesh_contraction_skeletonization_visitor
{
  std::vector<std::string> events;
  std::vector<double> surgery_fractions;
  std::size_t iterations = 0, stages = 0;
  bool stages_consecutive = true;
  void start_step(CGAL::Mesh_contraction_step step) { events.push_back(std::string("start ") + CGAL::step_name(step)); }
  void end_step(CGAL::Mesh_contraction_step step) { events.push_back(std::string("end ") + CGAL::step_name(step)); }
  bool contraction_iteration(std::size_t iteration, double)
  {
    stages_consecutive = stages_consecutive && iteration == iterations + 1;
    iterations = iteration;
    return true;
  }
  void surgery_progress(double fraction) { surgery_fractions.push_back(fraction); }
  void refinement_stage(std::size_t stage, std::size_t count, const char* name)
  {
    stages_consecutive = stages_consecutive && stage == stages + 1 && stage <= count && std::string(name).size() > 0;
    stages = stage;
    if(stage == count)
      events.push_back("last stage");
  }
};

BOOST_AUTO_TEST_CASE(the_visitor_hears_every_step)
{
  const Mesh& mesh = cached_mesh("elephant.off"); // 2775 vertices: on a proxy of 1000
  Skeletonization::Options options;
  options.proxy_vertex_count = 1000;
  Skeletonization s(mesh, options);
  Recording_visitor visitor;
  Skeleton with_visitor;
  s(with_visitor, visitor);
  const std::vector<std::string> expected = {"start proxy", "end proxy", "start contraction", "end contraction",
                                             "start surgery", "end surgery", "start refinement", "last stage",
                                             "end refinement"};
  BOOST_TEST(visitor.events == expected, boost::test_tools::per_element());
  BOOST_TEST(visitor.iterations == s.iterations());
  BOOST_TEST(visitor.stages_consecutive);
  BOOST_TEST(visitor.stages >= 3u);
  BOOST_TEST_REQUIRE(visitor.surgery_fractions.size() >= 10u);
  BOOST_TEST(std::is_sorted(visitor.surgery_fractions.begin(), visitor.surgery_fractions.end()));
  BOOST_TEST(visitor.surgery_fractions.back() == 1.);
  // the statistics of the run
  const Skeletonization::Statistics& statistics = s.statistics();
  BOOST_TEST(statistics.input_vertices == mesh.number_of_vertices());
  BOOST_TEST(statistics.input_faces == mesh.number_of_faces());
  BOOST_TEST(statistics.proxy_vertices > 0u);
  BOOST_TEST(statistics.proxy_vertices < mesh.number_of_vertices());
  BOOST_TEST(statistics.iterations == s.iterations());
  BOOST_TEST(statistics.converged == s.is_converged());
  BOOST_TEST(statistics.tunnels == s.number_of_tunnels());
  BOOST_TEST(statistics.contraction_seconds > 0.);
  BOOST_TEST(statistics.refinement_seconds > 0.);
  // listening changes nothing
  Skeletonization quiet(mesh, options);
  Skeleton without_visitor;
  quiet(without_visitor);
  BOOST_TEST(same_skeleton(with_visitor, without_visitor));
  // the free function's visitor, kept by reference
  Recording_visitor from_function;
  Skeleton function_skeleton;
  CGAL::extract_mesh_contraction_skeleton(
    mesh, function_skeleton,
    CGAL::parameters::proxy_vertex_count(std::size_t(1000), CGAL::parameters::visitor(std::ref(from_function))));
  BOOST_TEST(from_function.events == expected, boost::test_tools::per_element());
  BOOST_TEST(same_skeleton(function_skeleton, with_visitor));
  // a refinement stage that is switched off is not announced
  Recording_visitor fewer;
  mcs_test::change_options(quiet, [](Skeletonization::Options& o) { o.merge_round_ends = false; });
  quiet.refine_embedding(without_visitor, fewer);
  BOOST_TEST(fewer.stages + 1 == visitor.stages);
}

BOOST_AUTO_TEST_CASE(every_option_is_a_typed_named_parameter)
{
  namespace np = CGAL::parameters;
  // every option away from its default, through its own named parameter
  const CGAL::Mesh_contraction_skeletonization_options given = internal::options_from_named_parameters(
    np::attraction_weight(2., np::contraction_strength(3e-3, np::initial_contraction_weight(5.,
    np::contraction_weight_growth(3., np::volume_ratio_threshold(1e-5, np::max_iterations(std::size_t(12),
    np::proxy_vertex_count(std::size_t(12345), np::proxy_adapts_to_thickness(false, np::contract_at_full_resolution(true,
    np::shape_weight(0.5, np::sampling_weight(0.2, np::junction_merge_ratio(0.7, np::centre_at_boundary_loops(false,
    np::split_edges_leaving_the_mesh(false, np::slice_long_regions(false, np::node_spacing(1.5,
    np::merge_small_terminal_nodes(false, np::centre_terminal_nodes(false, np::centre_nodes_on_medial_axis(false,
    np::merge_branches_inside_junction_balls(false, np::merge_flush_branches(false, np::merge_round_ends(false,
    np::collapse_round_components(false, np::parallel(false)))))))))))))))))))))))));
  CGAL::Mesh_contraction_skeletonization_options expected;
  expected.attraction_weight = 2.;
  expected.contraction_strength = 3e-3;
  expected.initial_contraction_weight = 5.;
  expected.contraction_weight_growth = 3.;
  expected.volume_ratio_threshold = 1e-5;
  expected.max_iterations = 12;
  expected.proxy_vertex_count = 12345;
  expected.proxy_adapts_to_thickness = false;
  expected.contract_at_full_resolution = true;
  expected.shape_weight = 0.5;
  expected.sampling_weight = 0.2;
  expected.junction_merge_ratio = 0.7;
  expected.node_spacing = 1.5;
  expected.centre_at_boundary_loops = expected.split_edges_leaving_the_mesh = expected.slice_long_regions =
    expected.merge_small_terminal_nodes = expected.centre_terminal_nodes = expected.centre_nodes_on_medial_axis =
      expected.merge_branches_inside_junction_balls = expected.merge_flush_branches = expected.merge_round_ends =
        expected.collapse_round_components = expected.parallel = false;
  BOOST_TEST(given.same_contraction(expected));
  BOOST_TEST(given.volume_ratio_threshold == expected.volume_ratio_threshold);
  BOOST_TEST(given.max_iterations == expected.max_iterations);
  BOOST_TEST(given.shape_weight == expected.shape_weight);
  BOOST_TEST(given.sampling_weight == expected.sampling_weight);
  BOOST_TEST(given.junction_merge_ratio == expected.junction_merge_ratio);
  BOOST_TEST(given.node_spacing == expected.node_spacing);
  const bool flags_given[] = {given.centre_at_boundary_loops, given.split_edges_leaving_the_mesh, given.slice_long_regions,
                              given.merge_small_terminal_nodes, given.centre_terminal_nodes, given.centre_nodes_on_medial_axis,
                              given.merge_branches_inside_junction_balls, given.merge_flush_branches, given.merge_round_ends,
                              given.collapse_round_components, given.parallel};
  for(bool flag : flags_given)
    BOOST_TEST(!flag);
  // typed: a count is a count and a flag a flag (no double in between)
  static_assert(std::is_same<value_of<decltype(np::max_iterations(std::size_t(1)))>::type, std::size_t>::value,
                "max_iterations is a count");
  static_assert(std::is_same<value_of<decltype(np::merge_round_ends(true))>::type, bool>::value, "merge_round_ends is a flag");
  static_assert(std::is_same<value_of<decltype(np::node_spacing(1.))>::type, double>::value, "node_spacing is a length");
  // the whole struct, a member overridden by its own parameter; CGAL's number_of_iterations too
  CGAL::Mesh_contraction_skeletonization_options base;
  base.node_spacing = 2.;
  const auto both = internal::options_from_named_parameters(np::skeletonization_options(base, np::merge_round_ends(false)).number_of_iterations(7));
  BOOST_TEST(both.node_spacing == 2.);
  BOOST_TEST(!both.merge_round_ends);
  BOOST_TEST(both.max_iterations == 7u);
  // the free function applies them as the class does
  const Mesh& mesh = cached_mesh("elephant.off");
  Skeleton from_function, from_class;
  CGAL::extract_mesh_contraction_skeleton(mesh, from_function, np::skeletonization_options(base, np::merge_round_ends(false)));
  Skeletonization::Options options = base;
  options.merge_round_ends = false;
  Skeletonization s(mesh, options);
  s(from_class);
  BOOST_TEST(same_skeleton(from_function, from_class));
  // an option out of range is refused by the constructor too
  options.node_spacing = -1.;
  bool thrown = false;
  try
  {
    Skeletonization refused(mesh, options);
  }
  catch(const CGAL::Mesh_contraction_skeletonization_error& e)
  {
    thrown = e.kind() == CGAL::Mesh_contraction_skeletonization_error::INVALID_PARAMETER;
  }
  BOOST_TEST(thrown);
}

BOOST_AUTO_TEST_SUITE_END()

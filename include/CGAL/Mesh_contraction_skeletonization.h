// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Curve-skeleton extraction by mesh contraction: Au, Tai, Chu, Cohen-Or and Lee, "Skeleton Extraction
// by Mesh Contraction", ACM SIGGRAPH 2008. The three steps of the paper live in one header each:
//   internal/geometry_contraction.h   Section 4, equations (1)-(3)
//   internal/connectivity_surgery.h   Section 5, equations (4)-(8)
//   internal/embedding_refinement.h   Section 6, equation (9), and the thickness of Section 8.1;
//                                     our additions to Section 6 in branch_merging.h,
//                                     region_slicing.h and node_placement.h (the order of all the
//                                     refinement's steps: embedding_refinement.h)
// This file holds the public class that runs them on a user's halfedge graph, and the free function.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_H

#include <CGAL/Mesh_contraction_skeletonization/Eigen_normal_equation_solver_traits.h>
#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Canonical_frame.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Index_skeleton.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Inside_oracle.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/branch_merging.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/connectivity_surgery.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/embedding_refinement.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/geometry_contraction.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/input_validation.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/node_placement.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/proxy_simplification.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/region_slicing.h>

#include <CGAL/Default.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/functional/hash.hpp>

#include <cstddef>
#include <future>
#include <memory>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Property of a skeleton node. Same members as the node of CGAL's
/// `Mean_curvature_flow_skeletonization::Skeleton` (`point`, `vertices`), plus `radius`, so that code
/// written for CGAL's skeleton compiles against ours.
/// \tparam Point_ the point type
/// \tparam VertexDescriptor the vertex descriptor of the input mesh
template <class Point_, class VertexDescriptor>
struct Mesh_contraction_skeleton_vertex
{
  /// Position of the node.
  Point_ point;
  /// The input vertices collapsed into this node (the region \f$ \Pi_k \f$ of the paper). Every
  /// input vertex that a face references is in exactly one node.
  std::vector<VertexDescriptor> vertices;
  /// Local thickness: mean distance from `point` to the input positions of `vertices`
  /// (paper, Section 8.1). Same unit as the input coordinates.
  double radius = 0.;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Extracts the curve skeleton of a closed triangle mesh by the mesh contraction of Au et al. 2008,
/// one step at a time: `contract_geometry()` / `contract_until_convergence()` (Section 4),
/// `connectivity_surgery()` (Section 5), `refine_embedding()` (Section 6); `operator()` runs all.
///
/// The input mesh is never modified: its vertex positions are copied once, and the skeleton refers
/// to the input vertices by their descriptors.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` (`Surface_mesh`,
///         `Polyhedron_3`, OpenMesh, ...), closed, 2-manifold, with triangle faces only.
/// \tparam Traits a model of `MeshContractionSkeletonizationTraits`;
///         default: the kernel of the point type of `VertexPointMap` (`Kernel_traits`).
/// \tparam VertexPointMap a model of `ReadablePropertyMap` from
///         `boost::graph_traits<TriangleMesh>::vertex_descriptor` to `Traits::Point_3`;
///         default: `boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type`.
/// \tparam SolverTraits a model of `NormalEquationSolverTraits`;
///         default: `Eigen_normal_equation_solver_traits<>`.
template <class TriangleMesh,
          class Traits_ = Default,
          class VertexPointMap_ = Default,
          class SolverTraits_ = Default>
class Mesh_contraction_skeletonization
{
public:
  /// \name Types
  /// @{

  /// The vertex point map type.
  typedef typename Default::Get<VertexPointMap_,
                                typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type
    Vertex_point_map;
  /// The geometric traits type.
  typedef typename Default::Get<Traits_,
                                typename Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type
    Traits;
  /// The sparse solver type.
  typedef typename Default::Get<SolverTraits_, Eigen_normal_equation_solver_traits<> >::type Solver_traits;
  /// Point type.
  typedef typename Traits::Point_3 Point;
  /// Vector type.
  typedef typename Traits::Vector_3 Vector;
  /// Vertex descriptor of the input mesh.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  /// Property of a skeleton node: `point`, `vertices` (as in CGAL's
  /// `Mean_curvature_flow_skeletonization::Skeleton`) and `radius`.
  typedef Mesh_contraction_skeleton_vertex<Point, vertex_descriptor> Skeleton_vertex;

  /// The curve skeleton: an undirected graph without self-loops or parallel edges.
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Skeleton_vertex> Skeleton;

  /// One half-edge collapse of the connectivity surgery: `source` was merged into `target`.
  /// Both are vertices of the input mesh (the contracted mesh has the same vertices).
  struct Edge_collapse
  {
    vertex_descriptor source; ///< the vertex that disappears
    vertex_descriptor target; ///< the vertex that stays, at its contracted position
  };

  /// @}

  /// \name Creation
  /// @{

  /// Prepares the skeletonization of `tmesh`. `tmesh` must outlive this object and must not be
  /// modified while it is used.
  ///
  /// \pre `tmesh` is a closed 2-manifold triangle mesh with finite coordinates and at least one face;
  ///      checked: a `Mesh_contraction_skeletonization_error` names the first violation.
  Mesh_contraction_skeletonization(const TriangleMesh& tmesh, Vertex_point_map vpm, const Traits& traits = Traits())
    : tmesh_(tmesh), vpm_(vpm), traits_(traits)
  {
    initialize();
  }

  /// Same as above with `get(CGAL::vertex_point, tmesh)` as vertex point map.
  explicit Mesh_contraction_skeletonization(const TriangleMesh& tmesh)
    : tmesh_(tmesh), vpm_(get(CGAL::vertex_point, tmesh)), traits_()
  {
    initialize();
  }

  /// @}

  /// \name Parameters
  /// Defaults are the paper's where it gives one. Changing one of the *initial* weights resets the
  /// contraction (the next contraction step starts from the input positions again).
  /// @{

  /// \f$ W_H^0 \f$, the initial attraction weight of every vertex (dimensionless, > 0). Default: 1.
  double attraction_weight() const { return parameters_.attraction_weight; }
  /// Sets \f$ W_H^0 \f$; resets the contraction.
  void set_attraction_weight(double w) { check_positive(w, "attraction_weight"); parameters_.attraction_weight = w; reset_contraction(); }

  /// \f$ \kappa \f$ in the initial contraction weight \f$ W_L^0 = \kappa\, S / \bar{A} \f$
  /// (\f$ S \f$: surface area, \f$ \bar{A} \f$: mean face area), dimensionless, > 0.
  /// Default: 2e-3. Larger values remove more detail in the first iteration; see the user manual for
  /// why this replaces the paper's \f$ 10^{-3}\sqrt{\bar{A}} \f$ (which is not scale invariant).
  double contraction_strength() const { return parameters_.contraction_strength; }
  /// Sets \f$ \kappa \f$; resets the contraction.
  void set_contraction_strength(double k) { check_positive(k, "contraction_strength"); parameters_.contraction_strength = k; reset_contraction(); }

  /// The initial contraction weight \f$ W_L^0 \f$ in effect: the one set by
  /// `set_initial_contraction_weight()`, else \f$ \kappa\, S / \bar{A} \f$.
  double initial_contraction_weight() const
  {
    if(parameters_.initial_contraction_weight > 0.)
      return parameters_.initial_contraction_weight;
    return Mesh_contraction_internal::default_initial_contraction_weight(mesh_.faces, mesh_.points,
                                                                         parameters_.contraction_strength);
  }
  /// Sets \f$ W_L^0 \f$ directly (dimensionless, > 0), overriding the value derived from
  /// `contraction_strength()`; 0 restores the derived value. Resets the contraction.
  void set_initial_contraction_weight(double w)
  {
    if(!(w >= 0.))
      throw_invalid("initial_contraction_weight must be >= 0");
    parameters_.initial_contraction_weight = w;
    reset_contraction();
  }

  /// \f$ s_L \f$, the factor applied to \f$ W_L \f$ after each iteration (> 1). Default: 2.
  double contraction_weight_growth() const { return parameters_.contraction_weight_growth; }
  /// Sets \f$ s_L \f$; resets the contraction.
  void set_contraction_weight_growth(double s)
  {
    if(!(s > 1.))
      throw_invalid("contraction_weight_growth must be > 1");
    parameters_.contraction_weight_growth = s;
    reset_contraction();
  }

  /// \f$ \epsilon_{vol} \f$: the contraction has converged when the enclosed volume divided by the
  /// original volume is below it (in (0, 1)). Default: 1e-6.
  double volume_ratio_threshold() const { return parameters_.volume_ratio_threshold; }
  /// Sets \f$ \epsilon_{vol} \f$.
  void set_volume_ratio_threshold(double e)
  {
    if(!(e > 0. && e < 1.))
      throw_invalid("volume_ratio_threshold must be in (0, 1)");
    parameters_.volume_ratio_threshold = e;
    if(contraction_)
      contraction_->parameters().volume_ratio_threshold = e;
  }

  /// Maximum number of contraction iterations of `contract_until_convergence()` (>= 1). Default: 30.
  std::size_t max_iterations() const { return parameters_.max_iterations; }
  /// Sets the maximum number of contraction iterations.
  void set_max_iterations(std::size_t n)
  {
    if(n == 0)
      throw_invalid("max_iterations must be >= 1");
    parameters_.max_iterations = n;
    if(contraction_)
      contraction_->parameters().max_iterations = n;
  }

  /// \f$ w_a \f$, the weight of the shape cost in the surgery's cost (8) (>= 0). Default: 1.
  double shape_weight() const { return surgery_parameters_.shape_weight; }
  /// Sets \f$ w_a \f$.
  void set_shape_weight(double w) { check_non_negative(w, "shape_weight"); surgery_parameters_.shape_weight = w; }

  /// \f$ w_b \f$, the weight of the sampling cost in the surgery's cost (8) (>= 0). Default: 0.1.
  double sampling_weight() const { return surgery_parameters_.sampling_weight; }
  /// Sets \f$ w_b \f$.
  void set_sampling_weight(double w) { check_non_negative(w, "sampling_weight"); surgery_parameters_.sampling_weight = w; }

  /// The junction-merging ratio of Section 6: a junction is merged with a neighbour when the
  /// merged node's centredness \f$ \sigma' \f$ is below this ratio times its own (in [0, 1]).
  /// Default: 0.9. 0 disables merging.
  double junction_merge_ratio() const { return merge_ratio_; }
  /// Sets the junction-merging ratio.
  void set_junction_merge_ratio(double r)
  {
    if(!(r >= 0. && r <= 1.))
      throw_invalid("junction_merge_ratio must be in [0, 1]");
    merge_ratio_ = r;
  }

  /// Whether `refine_embedding()` measures a boundary loop's displacement from the loop's centre, so
  /// that a regular node goes to the mean of its two boundary loops' centres and a junction to the
  /// loop-length weighted mean of its loops' centres (our change to equation 9, see the user manual,
  /// "Embedding refinement"). Default: true. With false, the paper's equation 9: the mean
  /// displacement of the loops' contracted vertices.
  bool centres_at_boundary_loops() const { return centre_at_loops_; }
  /// Sets whether nodes are centred at their boundary loops' centres (true) or by equation 9 (false).
  void set_centre_at_boundary_loops(bool at_loops) { centre_at_loops_ = at_loops; }

  /// Whether `refine_embedding()` splits an edge that leaves the mesh at a point inside (our addition
  /// to Section 6, see the user manual, "Edges outside the mesh"). Default: true. With false, the
  /// refined skeleton has the unrefined one's nodes less the junction merges, as in the paper
  /// (if `slices_long_regions()` is false too).
  bool splits_edges_leaving_the_mesh() const { return split_edges_; }
  /// Sets whether edges that leave the mesh are split.
  void set_split_edges_leaving_the_mesh(bool split) { split_edges_ = split; }

  /// Whether `refine_embedding()` joins each chain of regular nodes into one region and cuts the
  /// regions of terminal and regular nodes that are long for their width into slices, one node each
  /// (our addition to Section 6, see the user manual, "Long regions"). So a branch reaches the end of
  /// its limb instead of stopping at the region's mean, and gets a node every `node_spacing()` local
  /// radii whatever the resolution the surgery ran at (the proxy of a large mesh or the full mesh).
  /// Default: true. With false, the surgery's nodes are kept (less the merges).
  bool slices_long_regions() const { return slice_regions_; }
  /// Sets whether chains are joined and long regions cut into slices.
  void set_slice_long_regions(bool slice) { slice_regions_ = slice; }

  /// The length of a slice along its branch, in local radii (the mean distance from a region's
  /// boundary vertices to their centre), when `slices_long_regions()` is true. Default: 0.75. Larger
  /// values give sparser skeletons (2: about one node per limb diameter); smaller ones denser, up to
  /// what the input mesh's resolution allows.
  double node_spacing() const { return node_spacing_; }
  /// Sets `node_spacing()`.
  /// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) unless `spacing` is
  /// finite and positive.
  void set_node_spacing(double spacing)
  {
    check_positive(spacing, "node_spacing");
    node_spacing_ = spacing;
  }

  /// Whether `refine_embedding()` first merges each terminal node whose region has fewer than 4 input
  /// vertices into its neighbour (repeatedly): such a node is a vertex the surgery left dangling, not
  /// the end of a protrusion, and the refinement would put it on the surface (our addition to
  /// Section 6, see the user manual, "Spurs"). Default: true.
  bool merges_small_terminal_nodes() const { return merge_small_terminals_; }
  /// Sets whether terminal nodes of fewer than 4 vertices are merged into their neighbour.
  void set_merge_small_terminal_nodes(bool merge) { merge_small_terminals_ = merge; }

  /// Whether `refine_embedding()` moves each terminal node from its region's mean towards its
  /// neighbour, to the centre of the largest inside ball that touches the limb's end (one limb radius
  /// in from a flat end, the cap's centre of a round one; our addition to Section 6, see the user
  /// manual, "Terminal nodes"). Default: true.
  bool centres_terminal_nodes() const { return centre_terminals_; }
  /// Sets whether terminal nodes are moved to the centre of the ball at their limb's end.
  void set_centre_terminal_nodes(bool centre) { centre_terminals_ = centre; }

  /// Whether `refine_embedding()` moves each regular node and junction towards the medial axis of the
  /// shape, uphill on the distance to the surface: a regular node in the plane orthogonal to its
  /// branch, a junction towards the centre of the largest ball around it (our addition to Section 6,
  /// see the user manual, "Medial centring"). Default: true.
  bool centres_nodes_on_medial_axis() const { return medial_centring_; }
  /// Sets whether regular nodes and junctions are moved towards the medial axis.
  void set_centre_nodes_on_medial_axis(bool centre) { medial_centring_ = centre; }

  /// Whether `refine_embedding()` merges each terminal branch (the nodes from a terminal to the first
  /// junction) that stays inside the largest ball centred at its junction that fits in the shape
  /// into that junction: a protrusion leaves that ball, a nub of the surgery does not (our addition
  /// to Section 6, see the user manual, "Spurs"). Default: true.
  bool merges_branches_inside_junction_balls() const { return merge_inside_branches_; }
  /// Sets whether terminal branches inside their junction's ball are merged into the junction.
  void set_merge_branches_inside_junction_balls(bool merge) { merge_inside_branches_ = merge; }

  /// Whether `refine_embedding()` merges each terminal branch that leaves its junction's ball but
  /// whose surface is flush with the surface around it (it stands out by less than 0.035 of that
  /// ball's radius) into the junction: a protrusion's surface stands out, the few faces' worth of
  /// surface that a nub of the surgery maps to does not; such nubs multiply with the resolution (our
  /// addition to Section 6, see the user manual, "Spurs"). Default: true.
  bool merges_flush_branches() const { return merge_flush_branches_; }
  /// Sets whether terminal branches flush with the surface around them are merged into their junction.
  void set_merge_flush_branches(bool merge) { merge_flush_branches_ = merge; }

  /// Whether `refine_embedding()` merges the end of a terminal branch into a node further in when the
  /// surface the end maps to lies within that node's largest inside ball (10% tolerance): the end of
  /// a round part, such as the poles of a sphere, whose skeleton would otherwise run from pole to
  /// pole (our addition to Section 6, see the user manual, "Spurs"). Default: true.
  bool merges_round_ends() const { return merge_round_ends_; }
  /// Sets whether round ends inside an inner node's ball are merged into that node.
  void set_merge_round_ends(bool merge) { merge_round_ends_ = merge; }

  /// Whether `refine_embedding()` reduces a component of the skeleton that is a tree and whose surface
  /// is round (its vertices within 5% of their best-fit sphere's radius from it, once averaged over
  /// two one-rings, which removes per-vertex noise) to one node at that sphere's centre: the medial
  /// axis of a ball is its centre, where the contraction would leave a line in a direction that the
  /// triangulation or the noise decides (our addition to Section 6, see the user manual, "Spurs").
  /// Default: true.
  bool collapses_round_components() const { return collapse_round_components_; }
  /// Sets whether round components are reduced to one node.
  void set_collapse_round_components(bool collapse) { collapse_round_components_ = collapse; }

  /// Size of the coarse level for large meshes (Section 7, "Implementation Details", our version of
  /// its mesh hierarchy): a mesh with more than twice this many vertices is simplified, preserving
  /// its topology, to about this many vertices; contraction and surgery run on that proxy (the
  /// contraction on the full mesh with `set_contract_at_full_resolution()`) and every input vertex
  /// follows the proxy vertex it was collapsed into, while the refinement uses every input vertex.
  /// 0 disables the proxy. Default: 20000 (every mesh of CGAL's data set used in our quality
  /// evaluation is below the 40000-vertex threshold and is contracted at full resolution).
  std::size_t proxy_vertex_count() const { return proxy_vertex_count_; }
  /// Sets the proxy size; resets the contraction.
  void set_proxy_vertex_count(std::size_t n)
  {
    if(n != 0 && n < 100)
      throw_invalid("proxy_vertex_count must be 0 or >= 100");
    proxy_vertex_count_ = n;
    proxy_.reset();
    reset_contraction();
  }

  /// Whether the proxy (see `proxy_vertex_count()`) keeps thin parts finer: the simplification first
  /// runs to 4 times the proxy size (shortest edges first relative to the input's spacing, so that
  /// the proxy keeps the input's sampling density), measures the local diameter there by ray
  /// casting, and then keeps about 12 edges around the circumference of every part thinner than 4
  /// edge lengths of a uniform proxy (fingers, tails), taking the vertices from the rest (see the
  /// user manual, "Thin parts on the proxy").
  /// false: the first stage's order all the way, where a part a few edges thick may lose its branch.
  /// Default: true.
  bool proxy_adapts_to_thickness() const { return proxy_adapts_to_thickness_; }
  /// Sets whether the proxy keeps thin parts finer; resets the contraction.
  void set_proxy_adapts_to_thickness(bool adapt)
  {
    proxy_adapts_to_thickness_ = adapt;
    proxy_.reset();
    reset_contraction();
  }

  /// Whether the contraction runs on the full mesh when the surgery runs on a proxy (see
  /// `proxy_vertex_count()`): the direct solve of every input vertex, and then the surgery on the
  /// proxy's connectivity, each proxy vertex at the contracted position of the input vertex it is.
  /// The proxy then sets only the resolution of the surgery, whose result depends on it: the direct
  /// solve with the surgery at full resolution gives 127, 172 and 221 nodes for CGAL's armadillo at
  /// 26k, 104k and 416k vertices (the same shape), and 29 terminals at 416k where the shape has 18
  /// limb ends; under the proxy's surgery 143 and 154 nodes at 104k and 416k, 18 and 19 terminals.
  /// With the surgery on the proxy, the direct solve and the default (the contraction on the proxy)
  /// give the same figures within noise (benchmark/RESULTS.md, "Fast path vs direct solve"), at the
  /// direct solve's cost: 8.9-9.4 s instead of 1.5 s at 104k vertices. For users who want the
  /// contraction of every vertex (`contracted_point()`), or to check the fast path.
  /// Default: false.
  bool contracts_at_full_resolution() const { return full_resolution_contraction_; }
  /// Sets whether the contraction runs on the full mesh under a proxy surgery; resets the contraction.
  void set_contract_at_full_resolution(bool full)
  {
    full_resolution_contraction_ = full;
    reset_contraction();
  }

  /// Whether a second thread builds the refinement's inside test (a search tree over the input's
  /// faces) while the contraction runs. The result is the same either way, bit for bit; only the time
  /// differs (about 1 s saved at 832k faces). Default: true.
  bool is_parallel() const { return parallel_; }
  /// Sets whether a second thread may be used (see `is_parallel()`).
  void set_parallel(bool parallel) { parallel_ = parallel; }

  /// Whether the surgery runs on a simplified proxy (see `proxy_vertex_count()`), and with it the
  /// contraction unless `contracts_at_full_resolution()`.
  bool uses_proxy() const { return proxy_vertex_count_ > 0 && mesh_.number_of_vertices() > 2 * proxy_vertex_count_; }

  /// @}

  /// \name Step 1: geometry contraction (Section 4)
  /// @{

  /// Runs one contraction iteration: solves system (2) for new positions, then updates the weights.
  /// \throws Mesh_contraction_skeletonization_error if the solver fails.
  void contract_geometry()
  {
    ensure_contraction();
    const Mesh_contraction_internal::Contraction_status status = contraction_->step(solver_);
    if(contracts_on_proxy())
      prolongate_contracted_positions();
    if(status != Mesh_contraction_internal::Contraction_status::ok)
      throw Mesh_contraction_skeletonization_error(
        Mesh_contraction_skeletonization_error::SOLVER_FAILURE,
        "the sparse solver failed in contraction iteration " + std::to_string(contraction_->iterations() + 1)
          + (status == Mesh_contraction_internal::Contraction_status::non_finite ? " (non-finite solution)" : ""));
  }

  /// Iterates `contract_geometry()` until the volume ratio is below `volume_ratio_threshold()` or
  /// `max_iterations()` iterations have run, and returns the number of iterations done by this call.
  /// Check `is_converged()` afterwards: the iteration limit is not an error.
  std::size_t contract_until_convergence()
  {
    return contract_until_convergence([](std::size_t, double) { return true; });
  }

  /// Same as above, calling `visitor(iteration, volume_ratio)` after every iteration; the contraction
  /// stops early when `visitor` returns `false`.
  /// \tparam Visitor callable as `bool(std::size_t, double)`.
  template <class Visitor>
  std::size_t contract_until_convergence(Visitor visitor)
  {
    ensure_contraction();
    std::size_t done = 0;
    while(!contraction_->is_converged() && !contraction_->reached_iteration_limit())
    {
      contract_geometry();
      ++done;
      if(!visitor(contraction_->iterations(), contraction_->volume_ratio()))
        break;
    }
    return done;
  }

  /// Number of contraction iterations done so far.
  std::size_t iterations() const { return contraction_ ? contraction_->iterations() : 0; }
  /// Current volume divided by the original volume (1 before the first iteration).
  double volume_ratio() const { return contraction_ ? contraction_->volume_ratio() : 1.; }
  /// Whether the contraction has converged: the volume ratio is below `volume_ratio_threshold()`, or
  /// it stopped on a plateau: the best ratio was below 100 times the threshold and two iterations in a
  /// row did not improve it, in which case the thinnest iterate is kept. (Beyond that point the signed
  /// volume of the collapsed shape is noise, and more iterations only let \f$ W_L \f$ grow until the
  /// system breaks down; see the user manual.)
  bool is_converged() const { return contraction_ && contraction_->is_converged(); }
  /// Whether the contraction stopped on such a plateau.
  bool stopped_at_plateau() const { return contraction_ && contraction_->stopped_at_plateau(); }

  /// Contracted position of input vertex `v` (its input position before the first iteration).
  /// \pre `v` is a vertex of the input mesh referenced by at least one face.
  Point contracted_point(vertex_descriptor v) const
  {
    const Eigen::Index i = canonical_index(v);
    if(iterations() == 0 && !contracts_on_proxy())
      return get(vpm_, v); // exactly the input, not its image through the canonical frame and back
    return make_point(contracted_positions().row(i));
  }

  /// Contraction displacement of `v`: contracted position minus input position.
  /// \pre same as `contracted_point()`.
  Vector contraction_displacement(vertex_descriptor v) const
  {
    return traits_.construct_vector_3_object()(get(vpm_, v), contracted_point(v));
  }

  /// @}

  /// \name Step 2: connectivity surgery (Section 5)
  /// @{

  /// Collapses the contracted mesh into a 1D graph and writes it to `skeleton` (cleared first): one
  /// node per surviving vertex at its contracted position, with the input vertices collapsed into it
  /// and a radius computed from that position. Runs the contraction to convergence first if no
  /// contraction iteration has been done.
  void connectivity_surgery(Skeleton& skeleton)
  {
    if(iterations() == 0)
      contract_until_convergence();
    // the surgery's mesh: the proxy where there is one, with the contracted positions of its vertices
    // (taken from the full mesh's contraction when that ran at full resolution)
    const bool proxy_from_full_contraction = proxy_ && !contracts_on_proxy();
    Mesh_contraction_internal::Positions proxy_positions;
    if(proxy_from_full_contraction)
    {
      proxy_positions.resize(static_cast<Eigen::Index>(proxy_->input_of_proxy.size()), 3);
      for(std::size_t p = 0; p < proxy_->input_of_proxy.size(); ++p)
        proxy_positions.row(static_cast<Eigen::Index>(p)) =
          contraction_->positions().row(static_cast<Eigen::Index>(proxy_->input_of_proxy[p]));
    }
    const Mesh_contraction_internal::Positions& positions =
      proxy_from_full_contraction ? proxy_positions : contraction_->positions();
    Mesh_contraction_internal::Connectivity_surgery surgery(proxy_ ? proxy_->mesh.faces : mesh_.faces, positions,
                                                            surgery_parameters_);
    surgery_ = surgery.run();
    unrefined_ = Mesh_contraction_internal::skeleton_from_surgery(surgery_, positions);
    if(proxy_)
    {
      // regions hold proxy vertices: replace each by the input vertices collapsed into it
      std::vector<int> node_of_proxy(proxy_->input_of_proxy.size(), -1);
      for(std::size_t k = 0; k < unrefined_.regions.size(); ++k)
      {
        for(int p : unrefined_.regions[k])
          node_of_proxy[static_cast<std::size_t>(p)] = static_cast<int>(k);
        unrefined_.regions[k].clear();
      }
      for(std::size_t i = 0; i < proxy_->proxy_of_vertex.size(); ++i)
        unrefined_.regions[static_cast<std::size_t>(node_of_proxy[static_cast<std::size_t>(proxy_->proxy_of_vertex[i])])]
          .push_back(static_cast<int>(i));
    }
    Mesh_contraction_internal::compute_radii(unrefined_, mesh_.points);
    has_surgery_ = true;
    to_skeleton(unrefined_, skeleton);
  }

  /// The half-edge collapses of the last `connectivity_surgery()`, in the order they were done.
  std::vector<Edge_collapse> edge_collapses() const
  {
    std::vector<Edge_collapse> result;
    if(!has_surgery_)
      return result;
    if(proxy_)
    {
      // the proxy's simplification collapses come first: they are half-edge collapses too
      result.reserve(proxy_->collapses.size() + surgery_.collapses.size());
      for(const auto& c : proxy_->collapses)
        result.push_back(Edge_collapse{input_vertex(c.first), input_vertex(c.second)});
      for(const auto& c : surgery_.collapses)
        result.push_back(Edge_collapse{input_vertex(proxy_->input_of_proxy[static_cast<std::size_t>(c.first)]),
                                       input_vertex(proxy_->input_of_proxy[static_cast<std::size_t>(c.second)])});
      return result;
    }
    result.reserve(surgery_.collapses.size());
    for(const auto& c : surgery_.collapses)
      result.push_back(Edge_collapse{input_vertex(c.first), input_vertex(c.second)});
    return result;
  }

  /// Number of tunnels of the input: the sum over its connected components of their genus. The
  /// skeleton of the last `connectivity_surgery()` has exactly this many independent cycles (compare
  /// with `CGAL::number_of_independent_cycles(skeleton)`), unless `number_of_forced_collapses()` is
  /// not 0: see the user manual's section on topology.
  std::size_t number_of_tunnels() const
  {
    return Mesh_contraction_internal::total_genus(mesh_.faces, mesh_.number_of_vertices());
  }

  /// Number of collapses of the last surgery that the paper's local tunnel rule allowed but that were
  /// refused because they would have left a component with fewer cycles than its genus (0 on organic
  /// shapes; CAD parts with holes through thick walls need it).
  std::size_t number_of_collapses_refused_to_keep_tunnels() const { return surgery_.count_refusals; }

  /// Number of faces the last surgery removed without a collapse, because every collapse left would
  /// have closed a tunnel (each such removal keeps the cycles: see `Connectivity_surgery::peel_one_face()`).
  std::size_t number_of_peeled_faces() const { return surgery_.peeled_faces; }

  /// Number of collapses of the last surgery that had to break the tunnel rule because neither an
  /// allowed collapse nor a face that can be removed safely was left (0 on every mesh we know of,
  /// including random vertex positions; then the skeleton's cycles equal the genus).
  std::size_t number_of_forced_collapses() const { return surgery_.forced_collapses; }

  /// @}

  /// \name Step 3: embedding refinement (Section 6)
  /// @{

  /// Recentres the skeleton of the last `connectivity_surgery()` (equation 9), merges junctions,
  /// joins chains of regular nodes and cuts long regions into slices, moves nodes that lie outside
  /// the input mesh back inside, moves regular nodes and junctions towards the medial axis, moves
  /// terminal nodes to the centre of the ball at their limb's end, merges terminal branches that stay
  /// inside their junction's ball or are flush with the surface around them into the junction and
  /// round ends into the node whose ball holds
  /// their surface, reduces round components to one node, splits edges that leave the mesh, computes the
  /// radii, and writes the result to `skeleton` (cleared first).
  /// \throws Mesh_contraction_skeletonization_error if no surgery was done before.
  void refine_embedding(Skeleton& skeleton)
  {
    if(!has_surgery_)
      throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::WRONG_STEP_ORDER,
                                                   "refine_embedding() needs connectivity_surgery() first");
    Mesh_contraction_internal::Index_skeleton refined = unrefined_;
    number_of_merged_terminals_ = merge_small_terminals_ ? Mesh_contraction_internal::merge_small_terminals(refined) : 0;
    // the mesh's edges at each vertex, for the boundary loops of the centring and the slices
    const Mesh_contraction_internal::Vertex_adjacency adjacency(mesh_.faces, mesh_.number_of_vertices());
    Mesh_contraction_internal::centre_nodes(refined, mesh_, adjacency, contracted_positions(), centre_at_loops_);
    number_of_merges_ = merge_ratio_ > 0. ? Mesh_contraction_internal::merge_junctions(refined, mesh_.points, merge_ratio_) : 0;
    number_of_joined_chain_nodes_ = slice_regions_ ? Mesh_contraction_internal::join_regular_chains(refined, adjacency) : 0;
    number_of_region_slices_ =
      slice_regions_ ? Mesh_contraction_internal::slice_long_regions(refined, mesh_, adjacency, node_spacing_) : 0;
    if(!oracle_)
      oracle_ = pending_oracle_.valid() ? pending_oracle_.get()
                                        : std::make_unique<Mesh_contraction_internal::Inside_oracle>(mesh_);
    number_moved_inside_ = Mesh_contraction_internal::move_nodes_inside(refined, *oracle_, mesh_.points);
    number_of_medially_centred_nodes_ =
      medial_centring_ ? Mesh_contraction_internal::centre_nodes_on_medial_axis(refined, *oracle_, mesh_.points) : 0;
    number_of_centred_terminals_ = centre_terminals_ ? Mesh_contraction_internal::centre_terminal_nodes(refined, mesh_, adjacency, *oracle_) : 0;
    number_of_merged_branch_nodes_ = 0;
    number_of_merged_branches_ = merge_inside_branches_ ? Mesh_contraction_internal::merge_branches_inside_junction_balls(
                                                            refined, *oracle_, number_of_merged_branch_nodes_)
                                                        : 0;
    if(merge_flush_branches_)
      number_of_merged_branches_ += Mesh_contraction_internal::merge_flush_branches(
        refined, *oracle_, mesh_.points, adjacency, Mesh_contraction_internal::flush_branch_height,
        number_of_merged_branch_nodes_);
    if(merge_round_ends_)
      number_of_merged_branches_ += Mesh_contraction_internal::merge_ends_inside_inner_balls(
        refined, *oracle_, mesh_.points, Mesh_contraction_internal::round_end_tolerance, number_of_merged_branch_nodes_);
    if(collapse_round_components_)
      number_of_merged_branches_ += Mesh_contraction_internal::collapse_round_components(
        refined, mesh_.points, mesh_.faces, adjacency, *oracle_, Mesh_contraction_internal::round_component_spread,
        number_of_merged_branch_nodes_);
    number_of_edge_splits_ = split_edges_ ? Mesh_contraction_internal::split_edges_leaving_the_mesh(refined, *oracle_, mesh_.points) : 0;
    Mesh_contraction_internal::compute_radii(refined, mesh_.points);
    to_skeleton(refined, skeleton);
  }

  /// Terminal nodes that the last `refine_embedding()` merged into their neighbour because their region
  /// had fewer than 4 input vertices (see `set_merge_small_terminal_nodes()`).
  std::size_t number_of_merged_terminal_nodes() const { return number_of_merged_terminals_; }
  /// Terminal branches that the last `refine_embedding()` merged into their junction because they
  /// stayed inside its ball (see `set_merge_branches_inside_junction_balls()`) or were flush with the
  /// surface around them (see `set_merge_flush_branches()`), round ends merged
  /// into a node further in (see `set_merge_round_ends()`) and round components reduced to one node
  /// (see `set_collapse_round_components()`).
  std::size_t number_of_merged_branches() const { return number_of_merged_branches_; }
  /// The nodes those branches and ends had.
  std::size_t number_of_merged_branch_nodes() const { return number_of_merged_branch_nodes_; }
  /// Junction merges done by the last `refine_embedding()`.
  std::size_t number_of_junction_merges() const { return number_of_merges_; }
  /// Nodes that the last `refine_embedding()` found outside the mesh and moved inside.
  std::size_t number_of_nodes_moved_inside() const { return number_moved_inside_; }
  /// Edges that the last `refine_embedding()` found leaving the mesh and split at a point inside (a
  /// new node of degree 2 each; see the user manual, "Nodes outside the mesh").
  std::size_t number_of_edge_splits() const { return number_of_edge_splits_; }
  /// Nodes that the last `refine_embedding()` added by cutting long regions into slices (see
  /// `set_slice_long_regions()`).
  std::size_t number_of_region_slices() const { return number_of_region_slices_; }
  /// Regular nodes that the last `refine_embedding()` removed by joining chains of regular nodes into
  /// one region before the slicing (see `set_slice_long_regions()`).
  std::size_t number_of_joined_chain_nodes() const { return number_of_joined_chain_nodes_; }
  /// Regular nodes and junctions that the last `refine_embedding()` moved towards the medial axis (see
  /// `set_centre_nodes_on_medial_axis()`).
  std::size_t number_of_medially_centred_nodes() const { return number_of_medially_centred_nodes_; }
  /// Terminal nodes that the last `refine_embedding()` moved to the centre of the ball at their limb's
  /// end (see `set_centre_terminal_nodes()`).
  std::size_t number_of_centred_terminal_nodes() const { return number_of_centred_terminals_; }

  /// The skeleton as the last `connectivity_surgery()` left it (before refinement).
  void unrefined_skeleton(Skeleton& skeleton) const { to_skeleton(unrefined_, skeleton); }

  /// @}

  /// \name All steps
  /// @{

  /// Contracts until convergence (or the iteration limit), then surgery and refinement.
  void operator()(Skeleton& skeleton)
  {
    contract_until_convergence();
    connectivity_surgery(skeleton);
    refine_embedding(skeleton);
  }

  /// @}

  /// \name Access
  /// @{

  /// The input mesh.
  const TriangleMesh& triangle_mesh() const { return tmesh_; }
  /// The solver (e.g. to read statistics of an iterative one).
  Solver_traits& solver() { return solver_; }
  /// The traits.
  const Traits& traits() const { return traits_; }

  /// @}

private:
  void initialize()
  {
    std::vector<std::array<double, 3> > xyz;
    std::vector<Mesh_contraction_internal::Triangle> faces;
    Mesh_contraction_internal::extract_and_validate(tmesh_, vpm_, traits_, input_vertices_, xyz, faces);
    // Every step runs in the shape's own frame, so that a rotated or rescaled input gives the same
    // skeleton, rotated or rescaled, and a mirror image the mirrored skeleton (internal/Canonical_frame.h).
    // The frame is computed over the vertices in canonical order (the faces break ties between a
    // frame and its mirror image), then the canonical mesh is built from the new coordinates.
    const std::vector<std::size_t> order = Mesh_contraction_internal::canonical_vertex_order(xyz, faces);
    std::vector<int> position_in_order(xyz.size(), -1);
    for(std::size_t c = 0; c < order.size(); ++c)
      position_in_order[order[c]] = static_cast<int>(c);
    std::vector<Mesh_contraction_internal::Triangle> faces_in_order;
    faces_in_order.reserve(faces.size());
    for(const Mesh_contraction_internal::Triangle& f : faces)
      faces_in_order.push_back({position_in_order[static_cast<std::size_t>(f[0])], position_in_order[static_cast<std::size_t>(f[1])],
                                position_in_order[static_cast<std::size_t>(f[2])]});
    frame_ = Mesh_contraction_internal::canonical_frame(Mesh_contraction_internal::positions_in_order(xyz, order), &faces_in_order);
    for(std::array<double, 3>& p : xyz)
    {
      const Eigen::RowVector3d q = frame_.to_canonical(Eigen::RowVector3d(p[0], p[1], p[2]));
      p = {q(0), q(1), q(2)};
    }
    // a left-handed frame mirrors the mesh: reversed faces keep it facing the same way (and give a
    // mirrored copy the very same canonical mesh)
    if(frame_.is_reflection())
      for(Mesh_contraction_internal::Triangle& f : faces)
        std::swap(f[1], f[2]);
    mesh_ = Mesh_contraction_internal::make_canonical_indexed_mesh(xyz, faces);
    canonical_of_vertex_.reserve(mesh_.number_of_vertices());
    for(std::size_t c = 0; c < mesh_.input_index.size(); ++c)
      canonical_of_vertex_.add(input_vertices_[mesh_.input_index[c]], static_cast<int>(c));
  }

  void check_positive(double w, const char* name) const
  {
    if(!(w > 0.) || !std::isfinite(w))
      throw_invalid(std::string(name) + " must be a finite number > 0");
  }
  void check_non_negative(double w, const char* name) const
  {
    if(!(w >= 0.) || !std::isfinite(w))
      throw_invalid(std::string(name) + " must be a finite number >= 0");
  }
  [[noreturn]] static void throw_invalid(const std::string& message)
  {
    throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER, message);
  }

  void reset_contraction()
  {
    contraction_.reset();
    has_surgery_ = false;
  }

  void ensure_contraction()
  {
    if(contraction_)
      return;
    start_building_inside_oracle();
    if(uses_proxy() && !proxy_)
    {
      Mesh_contraction_internal::Proxy_simplification simplification(mesh_, proxy_vertex_count_, proxy_adapts_to_thickness_);
      proxy_ = std::make_unique<Mesh_contraction_internal::Proxy_mesh>(simplification.run());
    }
    contraction_ = std::make_unique<Mesh_contraction_internal::Geometry_contraction<Solver_traits> >(
      contracts_on_proxy() ? proxy_->mesh : mesh_, parameters_);
    if(contracts_on_proxy())
      prolongate_contracted_positions();
  }

  // The refinement's inside test needs a search tree over the input's faces (1 s at 832k faces). It
  // depends on the input alone, so a second thread builds it while the contraction runs; the result
  // is the same with one thread or two. The thread works on its own copy of the mesh (the object
  // may be moved meanwhile). If no thread can be started, refine_embedding() builds it.
  void start_building_inside_oracle()
  {
    if(!parallel_ || oracle_ || pending_oracle_.valid())
      return;
    try
    {
      pending_oracle_ = std::async(std::launch::async, [mesh = mesh_]() {
        return std::make_unique<Mesh_contraction_internal::Inside_oracle>(mesh);
      });
    }
    catch(const std::system_error&)
    {
    }
  }

  bool contracts_on_proxy() const { return proxy_ && !full_resolution_contraction_; }

  // every input vertex takes the contracted position of the proxy vertex it was collapsed into
  void prolongate_contracted_positions()
  {
    const Mesh_contraction_internal::Positions& coarse = contraction_->positions();
    fine_contracted_.resize(mesh_.points.rows(), 3);
    for(std::size_t i = 0; i < proxy_->proxy_of_vertex.size(); ++i)
      fine_contracted_.row(static_cast<Eigen::Index>(i)) = coarse.row(proxy_->proxy_of_vertex[i]);
  }

  const Mesh_contraction_internal::Positions& contracted_positions() const
  {
    if(!contraction_)
      return mesh_.points;
    return contracts_on_proxy() ? fine_contracted_ : contraction_->positions();
  }

  Eigen::Index canonical_index(vertex_descriptor v) const
  {
    const int c = canonical_of_vertex_.find(v);
    CGAL_precondition(c >= 0);
    return static_cast<Eigen::Index>(c);
  }

  vertex_descriptor input_vertex(int canonical) const
  {
    return input_vertices_[mesh_.input_index[static_cast<std::size_t>(canonical)]];
  }

  // a point of the canonical frame, in the input's coordinates
  Point make_point(const Eigen::RowVector3d& canonical) const
  {
    const Eigen::RowVector3d p = frame_.point_to_input(canonical);
    return traits_.construct_point_3_object()(p(0), p(1), p(2));
  }

  void to_skeleton(const Mesh_contraction_internal::Index_skeleton& in, Skeleton& skeleton) const
  {
    skeleton.clear();
    for(std::size_t k = 0; k < in.number_of_nodes(); ++k)
    {
      const auto node = boost::add_vertex(skeleton);
      skeleton[node].point = make_point(in.positions.row(static_cast<Eigen::Index>(k)));
      skeleton[node].vertices.reserve(in.regions[k].size());
      for(int v : in.regions[k])
        skeleton[node].vertices.push_back(input_vertex(v));
      skeleton[node].radius = in.radii.empty() ? 0. : frame_.length_to_input(in.radii[k]);
    }
    for(const auto& e : in.edges)
      boost::add_edge(static_cast<std::size_t>(e.first), static_cast<std::size_t>(e.second), skeleton);
  }

  const TriangleMesh& tmesh_;
  Vertex_point_map vpm_;
  Traits traits_;
  std::vector<vertex_descriptor> input_vertices_;
  Mesh_contraction_internal::Canonical_frame frame_; // input coordinates -> the coordinates of mesh_
  Mesh_contraction_internal::Indexed_mesh mesh_;
  Mesh_contraction_internal::Contraction_parameters parameters_;
  Mesh_contraction_internal::Surgery_parameters surgery_parameters_;
  double merge_ratio_ = 0.9;
  bool split_edges_ = true;
  bool slice_regions_ = true;
  double node_spacing_ = 0.75;
  bool medial_centring_ = true;
  bool centre_terminals_ = true;
  bool merge_small_terminals_ = true;
  bool merge_inside_branches_ = true;
  bool merge_flush_branches_ = true;
  bool merge_round_ends_ = true;
  bool collapse_round_components_ = true;
  bool centre_at_loops_ = true;
  Solver_traits solver_;
  std::unique_ptr<Mesh_contraction_internal::Geometry_contraction<Solver_traits> > contraction_;
  Mesh_contraction_internal::Surgery_result surgery_;
  Mesh_contraction_internal::Index_skeleton unrefined_;
  bool has_surgery_ = false;
  std::unique_ptr<Mesh_contraction_internal::Inside_oracle> oracle_;
  std::future<std::unique_ptr<Mesh_contraction_internal::Inside_oracle> > pending_oracle_;
  std::size_t proxy_vertex_count_ = 20000;
  bool proxy_adapts_to_thickness_ = true;
  bool full_resolution_contraction_ = false;
  bool parallel_ = true;
  std::unique_ptr<Mesh_contraction_internal::Proxy_mesh> proxy_;
  Mesh_contraction_internal::Positions fine_contracted_;
  std::size_t number_of_merges_ = 0, number_moved_inside_ = 0, number_of_edge_splits_ = 0, number_of_region_slices_ = 0,
              number_of_joined_chain_nodes_ = 0,
              number_of_centred_terminals_ = 0, number_of_merged_terminals_ = 0, number_of_merged_branches_ = 0,
              number_of_merged_branch_nodes_ = 0, number_of_medially_centred_nodes_ = 0;
  Mesh_contraction_internal::Vertex_numbering<vertex_descriptor> canonical_of_vertex_; // vertices that faces use
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Number of independent cycles of an undirected graph without self-loops: edges - vertices +
/// connected components. For a skeleton homotopic to its mesh it equals
/// `Mesh_contraction_skeletonization::number_of_tunnels()`.
///
/// \tparam Graph a `boost::adjacency_list` with `vecS` vertex storage, such as
///         `Mesh_contraction_skeletonization::Skeleton` or CGAL MCF's `Skeleton`
template <class Graph>
std::size_t number_of_independent_cycles(const Graph& graph)
{
  const std::size_t n = boost::num_vertices(graph);
  std::vector<int> parent(n);
  for(std::size_t i = 0; i < n; ++i)
    parent[i] = static_cast<int>(i);
  std::size_t components = n, edges = 0;
  for(auto e : CGAL::make_range(boost::edges(graph)))
  {
    ++edges;
    const int a = Mesh_contraction_internal::collapse_root(parent, static_cast<int>(boost::source(e, graph)));
    const int b = Mesh_contraction_internal::collapse_root(parent, static_cast<int>(boost::target(e, graph)));
    if(a != b)
    {
      parent[static_cast<std::size_t>(a)] = b;
      --components;
    }
  }
  return edges + components - n;
}

// === Named parameters of extract_mesh_contraction_skeleton()
//
// CGAL's Named_function_parameters gets its member functions from a fixed list, so the parameters
// that only this package knows are free functions in CGAL::parameters that take the rest of the chain
// as an optional second argument:
//   CGAL::parameters::contraction_strength(3e-3, CGAL::parameters::attraction_weight(2.))
//   CGAL::parameters::sampling_weight(0.2).vertex_point_map(vpm)
namespace internal_np {
enum mcs_attraction_weight_t { mcs_attraction_weight };
enum mcs_contraction_strength_t { mcs_contraction_strength };
enum mcs_initial_contraction_weight_t { mcs_initial_contraction_weight };
enum mcs_contraction_weight_growth_t { mcs_contraction_weight_growth };
enum mcs_volume_ratio_threshold_t { mcs_volume_ratio_threshold };
enum mcs_shape_weight_t { mcs_shape_weight };
enum mcs_sampling_weight_t { mcs_sampling_weight };
enum mcs_junction_merge_ratio_t { mcs_junction_merge_ratio };
enum mcs_proxy_vertex_count_t { mcs_proxy_vertex_count };
enum mcs_node_spacing_t { mcs_node_spacing };
enum mcs_contract_at_full_resolution_t { mcs_contract_at_full_resolution };
} // namespace internal_np

namespace parameters {

#define CGAL_MCS_NAMED_PARAMETER(NAME)                                                                     \
  template <class T = bool, class Tag = internal_np::all_default_t, class Base = internal_np::No_property> \
  Named_function_parameters<double, internal_np::mcs_##NAME##_t, Named_function_parameters<T, Tag, Base> > \
  NAME(double value, const Named_function_parameters<T, Tag, Base>& rest = Named_function_parameters<T, Tag, Base>()) \
  {                                                                                                        \
    return Named_function_parameters<double, internal_np::mcs_##NAME##_t,                                  \
                                     Named_function_parameters<T, Tag, Base> >(value, rest);               \
  }

/// \ingroup PkgMeshContractionSkeletonizationRef
/// \name Named parameters of this package
/// @{
CGAL_MCS_NAMED_PARAMETER(attraction_weight)
CGAL_MCS_NAMED_PARAMETER(contraction_strength)
CGAL_MCS_NAMED_PARAMETER(initial_contraction_weight)
CGAL_MCS_NAMED_PARAMETER(contraction_weight_growth)
CGAL_MCS_NAMED_PARAMETER(volume_ratio_threshold)
CGAL_MCS_NAMED_PARAMETER(shape_weight)
CGAL_MCS_NAMED_PARAMETER(sampling_weight)
CGAL_MCS_NAMED_PARAMETER(junction_merge_ratio)
CGAL_MCS_NAMED_PARAMETER(proxy_vertex_count)
CGAL_MCS_NAMED_PARAMETER(node_spacing)
CGAL_MCS_NAMED_PARAMETER(contract_at_full_resolution)
/// @}
#undef CGAL_MCS_NAMED_PARAMETER

} // namespace parameters

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Extracts the curve skeleton of `tmesh` with all three steps of `Mesh_contraction_skeletonization`
/// (contraction until convergence or the iteration limit, surgery, refinement).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam Skeleton `Mesh_contraction_skeletonization<TriangleMesh, GT, VPM>::Skeleton` where `GT` and
///         `VPM` are the types of the named parameters `geom_traits` and `vertex_point_map`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tmesh a closed 2-manifold triangle mesh (checked; see the class's constructor)
/// \param skeleton receives the skeleton (cleared first)
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tmesh`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{a model of `MeshContractionSkeletonizationTraits`}
///     \cgalParamDefault{the kernel of the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{maximum number of contraction iterations}
///     \cgalParamDefault{30}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{callable `bool(std::size_t iteration, double volume_ratio)` run after each
///       contraction iteration; returning `false` stops the contraction}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{attraction_weight}
///     \cgalParamDescription{\f$ W_H^0 \f$, see `Mesh_contraction_skeletonization::set_attraction_weight()`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{contraction_strength}
///     \cgalParamDescription{\f$ \kappa \f$, see `Mesh_contraction_skeletonization::set_contraction_strength()`}
///     \cgalParamDefault{2e-3}
///   \cgalParamNEnd
///   \cgalParamNBegin{initial_contraction_weight}
///     \cgalParamDescription{\f$ W_L^0 \f$ given directly; 0 derives it from `contraction_strength`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{contraction_weight_growth}
///     \cgalParamDescription{\f$ s_L \f$}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{volume_ratio_threshold}
///     \cgalParamDescription{\f$ \epsilon_{vol} \f$}
///     \cgalParamDefault{1e-6}
///   \cgalParamNEnd
///   \cgalParamNBegin{shape_weight}
///     \cgalParamDescription{\f$ w_a \f$ of the surgery cost (8)}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{sampling_weight}
///     \cgalParamDescription{\f$ w_b \f$ of the surgery cost (8)}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{junction_merge_ratio}
///     \cgalParamDescription{ratio of the junction merging of Section 6; 0 disables it}
///     \cgalParamDefault{0.9}
///   \cgalParamNEnd
///   \cgalParamNBegin{proxy_vertex_count}
///     \cgalParamDescription{size of the coarse level for meshes above twice that many vertices, see
///       `Mesh_contraction_skeletonization::set_proxy_vertex_count()`; 0 contracts at full resolution}
///     \cgalParamDefault{20000}
///   \cgalParamNEnd
///   \cgalParamNBegin{node_spacing}
///     \cgalParamDescription{length of a skeleton node's slice along its branch, in local radii, see
///       `Mesh_contraction_skeletonization::set_node_spacing()`}
///     \cgalParamDefault{0.75}
///   \cgalParamNEnd
///   \cgalParamNBegin{contract_at_full_resolution}
///     \cgalParamDescription{`true` (or any non-zero number): where the surgery runs on a proxy, the
///       contraction still runs on the full mesh, see
///       `Mesh_contraction_skeletonization::set_contract_at_full_resolution()`}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Mesh_contraction_skeletonization_error for invalid input or parameters, or a solver failure.
template <class TriangleMesh, class Skeleton, class NamedParameters = parameters::Default_named_parameters>
void extract_mesh_contraction_skeleton(const TriangleMesh& tmesh, Skeleton& skeleton,
                                       const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Gt;
  typedef Mesh_contraction_skeletonization<TriangleMesh, Gt, Vpm> Skeletonization;
  static_assert(std::is_same<Skeleton, typename Skeletonization::Skeleton>::value,
                "the skeleton must be Mesh_contraction_skeletonization<TriangleMesh, GT, VPM>::Skeleton");

  Skeletonization skeletonization(tmesh,
                                  choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, tmesh)),
                                  choose_parameter<Gt>(get_parameter(np, internal_np::geom_traits)));
  skeletonization.set_attraction_weight(choose_parameter(get_parameter(np, internal_np::mcs_attraction_weight), 1.));
  skeletonization.set_contraction_strength(choose_parameter(get_parameter(np, internal_np::mcs_contraction_strength), 2e-3));
  skeletonization.set_initial_contraction_weight(choose_parameter(get_parameter(np, internal_np::mcs_initial_contraction_weight), 0.));
  skeletonization.set_contraction_weight_growth(choose_parameter(get_parameter(np, internal_np::mcs_contraction_weight_growth), 2.));
  skeletonization.set_volume_ratio_threshold(choose_parameter(get_parameter(np, internal_np::mcs_volume_ratio_threshold), 1e-6));
  skeletonization.set_max_iterations(choose_parameter(get_parameter(np, internal_np::number_of_iterations), std::size_t(30)));
  skeletonization.set_shape_weight(choose_parameter(get_parameter(np, internal_np::mcs_shape_weight), 1.));
  skeletonization.set_sampling_weight(choose_parameter(get_parameter(np, internal_np::mcs_sampling_weight), 0.1));
  skeletonization.set_junction_merge_ratio(choose_parameter(get_parameter(np, internal_np::mcs_junction_merge_ratio), 0.9));
  skeletonization.set_node_spacing(choose_parameter(get_parameter(np, internal_np::mcs_node_spacing), 0.75));
  skeletonization.set_contract_at_full_resolution(
    choose_parameter(get_parameter(np, internal_np::mcs_contract_at_full_resolution), 0.) != 0.);
  skeletonization.set_proxy_vertex_count(
    static_cast<std::size_t>(choose_parameter(get_parameter(np, internal_np::mcs_proxy_vertex_count), 20000.)));

  const auto visitor = choose_parameter(get_parameter(np, internal_np::visitor),
                                        [](std::size_t, double) { return true; });
  skeletonization.contract_until_convergence(visitor);
  skeletonization.connectivity_surgery(skeleton);
  skeletonization.refine_embedding(skeleton);
}

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_H

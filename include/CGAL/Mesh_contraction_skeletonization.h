// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Curve-skeleton extraction by mesh contraction: Au, Tai, Chu, Cohen-Or and Lee, "Skeleton Extraction
// by Mesh Contraction", ACM SIGGRAPH 2008. The three steps of the paper live in one header each:
//   internal/geometry_contraction.h   Section 4, equations (1)-(3)
//   internal/connectivity_surgery.h   Section 5, equations (4)-(8)
//   internal/embedding_refinement.h   Section 6, equation (9), and the thickness of Section 8.1;
//                                     our additions to Section 6 in branch_merging.h,
//                                     region_slicing.h and node_placement.h; the order of all the
//                                     refinement's stages in internal/refinement.h
// The options, the statistics and the visitor are in Mesh_contraction_skeletonization_options.h.
// This file holds the public class that runs the steps on a user's halfedge graph (in the shape's
// canonical frame, on a proxy for large meshes), and the free function.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_H

#include <CGAL/Mesh_contraction_skeletonization/Eigen_normal_equation_solver_traits.h>
#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_options.h>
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
#include <CGAL/Mesh_contraction_skeletonization/internal/refinement.h>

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

#include <chrono>
#include <cstddef>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {

namespace Mesh_contraction_internal {

// A visitor from what a user passed: a model of MeshContractionSkeletonizationVisitor as it is, a
// callable bool(std::size_t, double) as the hook of the contraction's iterations.
template <class Callback>
struct Iteration_callback_visitor : Mesh_contraction_skeletonization_visitor
{
  Callback& callback;
  explicit Iteration_callback_visitor(Callback& c) : callback(c) {}
  bool contraction_iteration(std::size_t iteration, double volume_ratio) { return callback(iteration, volume_ratio); }
};

template <class T>
struct is_reference_wrapper : std::false_type {};
template <class T>
struct is_reference_wrapper<std::reference_wrapper<T> > : std::true_type {};

// (A visitor given as std::ref(v) to the free function keeps its state in `v`.)
template <class Visitor>
decltype(auto) as_visitor(Visitor& visitor)
{
  if constexpr(std::is_invocable_r<bool, Visitor&, std::size_t, double>::value)
    return Iteration_callback_visitor<Visitor>(visitor);
  else if constexpr(is_reference_wrapper<Visitor>::value)
    return (visitor.get());
  else
    return (visitor);
}

} // namespace Mesh_contraction_internal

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

  /// The options (`Mesh_contraction_skeletonization_options`).
  typedef Mesh_contraction_skeletonization_options Options;
  /// What the steps did (`Mesh_contraction_skeletonization_statistics`).
  typedef Mesh_contraction_skeletonization_statistics Statistics;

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
  ///      checked: a `Mesh_contraction_skeletonization_error` names the first violation (and the
  ///      first option outside its range).
  Mesh_contraction_skeletonization(const TriangleMesh& tmesh, Vertex_point_map vpm, const Traits& traits = Traits(),
                                   const Options& options = Options())
    : tmesh_(tmesh), vpm_(vpm), traits_(traits), options_(options)
  {
    initialize();
  }

  /// Same as above with `get(CGAL::vertex_point, tmesh)` as vertex point map.
  explicit Mesh_contraction_skeletonization(const TriangleMesh& tmesh, const Options& options = Options())
    : tmesh_(tmesh), vpm_(get(CGAL::vertex_point, tmesh)), traits_(), options_(options)
  {
    initialize();
  }

  /// @}

  /// \name Options
  /// Every option, its unit, default and effect: `Mesh_contraction_skeletonization_options`.
  /// @{

  /// The options in effect.
  const Options& options() const { return options_; }

  /// Replaces the options (checked first: a `Mesh_contraction_skeletonization_error` of kind
  /// `INVALID_PARAMETER` names the first option outside its range, and nothing changes). A change of
  /// an option of the contraction or of the large meshes' group resets the contraction: the next
  /// step starts from the input positions again.
  void set_options(const Options& options)
  {
    options.check();
    const bool same_proxy = options.proxy_vertex_count == options_.proxy_vertex_count
                            && options.proxy_adapts_to_thickness == options_.proxy_adapts_to_thickness;
    const bool same_contraction = options.same_contraction(options_);
    options_ = options;
    if(!same_proxy)
      proxy_.reset();
    if(!same_contraction)
      reset_contraction();
    else if(contraction_)
    {
      contraction_->parameters().volume_ratio_threshold = options_.volume_ratio_threshold;
      contraction_->parameters().max_iterations = options_.max_iterations;
    }
  }

  /// The initial contraction weight \f$ W_L^0 \f$ in effect: `Options::initial_contraction_weight`
  /// if it is positive, else \f$ \kappa\, S / \bar{A} \f$ (see `Options::contraction_strength`).
  double initial_contraction_weight() const
  {
    if(options_.initial_contraction_weight > 0.)
      return options_.initial_contraction_weight;
    return Mesh_contraction_internal::default_initial_contraction_weight(mesh_.faces, mesh_.points,
                                                                         options_.contraction_strength);
  }

  /// Whether the surgery runs on a simplified proxy (see `Options::proxy_vertex_count`), and with it
  /// the contraction unless `Options::contract_at_full_resolution`.
  bool uses_proxy() const
  {
    return options_.proxy_vertex_count > 0 && mesh_.number_of_vertices() > 2 * options_.proxy_vertex_count;
  }

  /// What the steps run so far did.
  const Statistics& statistics() const { return statistics_; }

  /// @}

  /// \name Step 1: geometry contraction (Section 4)
  /// @{

  /// Runs one contraction iteration: solves system (2) for new positions, then updates the weights.
  /// \throws Mesh_contraction_skeletonization_error if the solver fails.
  void contract_geometry()
  {
    Mesh_contraction_skeletonization_visitor visitor;
    contract_geometry(visitor);
  }

  /// Same as above, reporting the proxy's construction (the first time it is needed) to `visitor`,
  /// a model of `MeshContractionSkeletonizationVisitor`.
  template <class Visitor>
  void contract_geometry(Visitor& visitor)
  {
    ensure_contraction(visitor);
    const Timer timer;
    const Mesh_contraction_internal::Contraction_status status = contraction_->step(solver_);
    if(contracts_on_proxy())
      prolongate_contracted_positions();
    statistics_.contraction_seconds += timer.seconds();
    record_contraction();
    if(status != Mesh_contraction_internal::Contraction_status::ok)
      throw Mesh_contraction_skeletonization_error(
        Mesh_contraction_skeletonization_error::SOLVER_FAILURE,
        "the sparse solver failed in contraction iteration " + std::to_string(contraction_->iterations() + 1)
          + (status == Mesh_contraction_internal::Contraction_status::non_finite ? " (non-finite solution)" : ""));
  }

  /// Iterates `contract_geometry()` until the volume ratio is below `Options::volume_ratio_threshold`
  /// or `Options::max_iterations` iterations have run, and returns the number of iterations done by
  /// this call. Check `is_converged()` afterwards: the iteration limit is not an error.
  std::size_t contract_until_convergence()
  {
    Mesh_contraction_skeletonization_visitor visitor;
    return contract_until_convergence(visitor);
  }

  /// Same as above, reporting to `visitor`: a model of `MeshContractionSkeletonizationVisitor`, or a
  /// callable `bool(std::size_t iteration, double volume_ratio)` (its `contraction_iteration()`
  /// hook). The contraction stops early when the hook returns `false`.
  template <class Visitor>
  std::size_t contract_until_convergence(Visitor&& visitor)
  {
    auto&& v = Mesh_contraction_internal::as_visitor(visitor);
    ensure_contraction(v);
    v.start_step(Mesh_contraction_step::CONTRACTION);
    std::size_t done = 0;
    while(!contraction_->is_converged() && !contraction_->reached_iteration_limit())
    {
      contract_geometry(v);
      ++done;
      if(!v.contraction_iteration(contraction_->iterations(), contraction_->volume_ratio()))
        break;
    }
    v.end_step(Mesh_contraction_step::CONTRACTION);
    return done;
  }

  /// Number of contraction iterations done so far.
  std::size_t iterations() const { return contraction_ ? contraction_->iterations() : 0; }
  /// Current volume divided by the original volume (1 before the first iteration).
  double volume_ratio() const { return contraction_ ? contraction_->volume_ratio() : 1.; }
  /// Whether the contraction has converged: the volume ratio is below `Options::volume_ratio_threshold`, or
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
    // through the coordinates: the traits concept asks only for Construct_vector_3(x, y, z)
    const Point p = get(vpm_, v), q = contracted_point(v);
    return traits_.construct_vector_3_object()(
      CGAL::to_double(traits_.compute_x_3_object()(q)) - CGAL::to_double(traits_.compute_x_3_object()(p)),
      CGAL::to_double(traits_.compute_y_3_object()(q)) - CGAL::to_double(traits_.compute_y_3_object()(p)),
      CGAL::to_double(traits_.compute_z_3_object()(q)) - CGAL::to_double(traits_.compute_z_3_object()(p)));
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
    Mesh_contraction_skeletonization_visitor visitor;
    connectivity_surgery(skeleton, visitor);
  }

  /// Same as above, reporting to `visitor` (a model of `MeshContractionSkeletonizationVisitor`).
  template <class Visitor>
  void connectivity_surgery(Skeleton& skeleton, Visitor& visitor)
  {
    if(iterations() == 0)
      contract_until_convergence(visitor);
    visitor.start_step(Mesh_contraction_step::SURGERY);
    const Timer timer;
    // the surgery's mesh: the proxy where there is one, with the contracted positions of its vertices
    // (taken from the full mesh's contraction when that ran at full resolution)
    const bool proxy_from_full_contraction = proxy_ && !contracts_on_proxy();
    const Mesh_contraction_internal::Positions proxy_positions =
      proxy_from_full_contraction ? Mesh_contraction_internal::proxy_positions(*proxy_, contraction_->positions())
                                  : Mesh_contraction_internal::Positions();
    const Mesh_contraction_internal::Positions& positions =
      proxy_from_full_contraction ? proxy_positions : contraction_->positions();
    Mesh_contraction_internal::Connectivity_surgery surgery(proxy_ ? proxy_->mesh.faces : mesh_.faces, positions,
                                                            Mesh_contraction_internal::Surgery_parameters(options_));
    surgery_ = surgery.run([&visitor](double fraction) { visitor.surgery_progress(fraction); });
    unrefined_ = Mesh_contraction_internal::skeleton_from_surgery(surgery_, positions);
    if(proxy_)
      Mesh_contraction_internal::regions_to_input_vertices(*proxy_, unrefined_.regions);
    Mesh_contraction_internal::compute_radii(unrefined_, mesh_.points);
    has_surgery_ = true;
    statistics_.tunnels = number_of_tunnels();
    statistics_.collapses_refused_to_keep_tunnels = surgery_.count_refusals;
    statistics_.peeled_faces = surgery_.peeled_faces;
    statistics_.forced_collapses = surgery_.forced_collapses;
    to_skeleton(unrefined_, skeleton);
    statistics_.surgery_seconds = timer.seconds();
    visitor.end_step(Mesh_contraction_step::SURGERY);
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
  /// with `CGAL::number_of_independent_cycles(skeleton)`), unless `statistics().forced_collapses` is
  /// not 0: see the user manual's section on topology.
  std::size_t number_of_tunnels() const
  {
    return Mesh_contraction_internal::total_genus(mesh_.faces, mesh_.number_of_vertices());
  }

  /// @}

  /// \name Step 3: embedding refinement (Section 6)
  /// @{

  /// Recentres the skeleton of the last `connectivity_surgery()` (equation 9), merges junctions, and
  /// runs our additions to Section 6 that `options()` enables, in the order written in
  /// `internal/refinement.h`: chains joined and long regions sliced, nodes outside the mesh moved
  /// inside, nodes moved towards the medial axis and terminals to the centre of their limb's end
  /// ball, spurs, round ends and round components merged, edges that leave the mesh split; then the
  /// radii (Section 8.1). Writes the result to `skeleton` (cleared first); `statistics()` counts what
  /// each stage did.
  /// \throws Mesh_contraction_skeletonization_error if no surgery was done before.
  void refine_embedding(Skeleton& skeleton)
  {
    Mesh_contraction_skeletonization_visitor visitor;
    refine_embedding(skeleton, visitor);
  }

  /// Same as above, reporting each stage to `visitor` (a model of `MeshContractionSkeletonizationVisitor`).
  template <class Visitor>
  void refine_embedding(Skeleton& skeleton, Visitor& visitor)
  {
    if(!has_surgery_)
      throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::WRONG_STEP_ORDER,
                                                   "refine_embedding() needs connectivity_surgery() first");
    visitor.start_step(Mesh_contraction_step::REFINEMENT);
    const Timer timer;
    Mesh_contraction_internal::Index_skeleton refined = unrefined_;
    const auto inside_oracle = [this]() -> const Mesh_contraction_internal::Inside_oracle& { return oracle_.get(mesh_); };
    Mesh_contraction_internal::refine_skeleton(
      refined, mesh_, contracted_positions(), options_, inside_oracle, statistics_,
      [&visitor](std::size_t stage, std::size_t stages, const char* name) { visitor.refinement_stage(stage, stages, name); });
    to_skeleton(refined, skeleton);
    statistics_.refinement_seconds = timer.seconds();
    visitor.end_step(Mesh_contraction_step::REFINEMENT);
  }

  /// The skeleton as the last `connectivity_surgery()` left it (before refinement).
  void unrefined_skeleton(Skeleton& skeleton) const { to_skeleton(unrefined_, skeleton); }

  /// @}

  /// \name All steps
  /// @{

  /// Contracts until convergence (or the iteration limit), then surgery and refinement.
  void operator()(Skeleton& skeleton)
  {
    Mesh_contraction_skeletonization_visitor visitor;
    (*this)(skeleton, visitor);
  }

  /// Same as above, reporting every step to `visitor`: a model of
  /// `MeshContractionSkeletonizationVisitor`, or a callable `bool(std::size_t iteration, double
  /// volume_ratio)` that hears of the contraction's iterations only.
  template <class Visitor>
  void operator()(Skeleton& skeleton, Visitor&& visitor)
  {
    auto&& v = Mesh_contraction_internal::as_visitor(visitor);
    contract_until_convergence(v);
    connectivity_surgery(skeleton, v);
    refine_embedding(skeleton, v);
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
  // wall-clock seconds since construction, for the statistics
  struct Timer
  {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  };

  void initialize()
  {
    options_.check();
    const Timer timer;
    std::vector<std::array<double, 3> > xyz;
    std::vector<Mesh_contraction_internal::Triangle> faces;
    Mesh_contraction_internal::extract_and_validate(tmesh_, vpm_, traits_, input_vertices_, xyz, faces);
    // every step runs in the shape's own frame (internal/Canonical_frame.h)
    Mesh_contraction_internal::Canonical_input canonical =
      Mesh_contraction_internal::make_canonical_input(std::move(xyz), std::move(faces));
    frame_ = canonical.frame;
    mesh_ = std::move(canonical.mesh);
    canonical_of_vertex_.reserve(mesh_.number_of_vertices());
    for(std::size_t c = 0; c < mesh_.input_index.size(); ++c)
      canonical_of_vertex_.add(input_vertices_[mesh_.input_index[c]], static_cast<int>(c));
    statistics_.input_vertices = mesh_.number_of_vertices();
    statistics_.input_faces = mesh_.faces.size();
    statistics_.preparation_seconds = timer.seconds();
  }

  void reset_contraction()
  {
    contraction_.reset();
    has_surgery_ = false;
    statistics_.contraction_seconds = 0.;
    record_contraction();
  }

  void record_contraction()
  {
    statistics_.iterations = iterations();
    statistics_.volume_ratio = volume_ratio();
    statistics_.converged = is_converged();
    statistics_.stopped_at_plateau = stopped_at_plateau();
  }

  template <class Visitor>
  void ensure_contraction(Visitor& visitor)
  {
    if(contraction_)
      return;
    if(options_.parallel)
      oracle_.start(mesh_); // while the contraction runs
    if(uses_proxy() && !proxy_)
    {
      visitor.start_step(Mesh_contraction_step::PROXY);
      const Timer timer;
      Mesh_contraction_internal::Proxy_simplification simplification(mesh_, options_.proxy_vertex_count,
                                                                     options_.proxy_adapts_to_thickness);
      proxy_ = std::make_unique<Mesh_contraction_internal::Proxy_mesh>(simplification.run());
      statistics_.preparation_seconds += timer.seconds();
      visitor.end_step(Mesh_contraction_step::PROXY);
    }
    statistics_.proxy_vertices = proxy_ ? proxy_->input_of_proxy.size() : 0;
    contraction_ = std::make_unique<Mesh_contraction_internal::Geometry_contraction<Solver_traits> >(
      contracts_on_proxy() ? proxy_->mesh : mesh_, Mesh_contraction_internal::Contraction_parameters(options_));
    if(contracts_on_proxy())
      prolongate_contracted_positions();
  }

  bool contracts_on_proxy() const { return proxy_ && !options_.contract_at_full_resolution; }

  void prolongate_contracted_positions()
  {
    Mesh_contraction_internal::prolongate_positions(*proxy_, contraction_->positions(), fine_contracted_);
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
  Options options_;
  Statistics statistics_;
  Solver_traits solver_;
  std::unique_ptr<Mesh_contraction_internal::Geometry_contraction<Solver_traits> > contraction_;
  Mesh_contraction_internal::Surgery_result surgery_;
  Mesh_contraction_internal::Index_skeleton unrefined_;
  bool has_surgery_ = false;
  Mesh_contraction_internal::Inside_oracle_builder oracle_;
  std::unique_ptr<Mesh_contraction_internal::Proxy_mesh> proxy_;
  Mesh_contraction_internal::Positions fine_contracted_;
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

// === Named parameters: one per member of Mesh_contraction_skeletonization_options, of its type
//
// CGAL's Named_function_parameters gets its member functions from a fixed list, so the parameters
// that only this package knows are free functions in CGAL::parameters that take the rest of the chain
// as an optional second argument:
//   CGAL::parameters::contraction_strength(3e-3, CGAL::parameters::merge_round_ends(false))
//   CGAL::parameters::sampling_weight(0.2).vertex_point_map(vpm)
#define CGAL_MCS_FOR_EACH_OPTION(X)                                                                            \
  X(attraction_weight, double) X(contraction_strength, double) X(initial_contraction_weight, double)          \
  X(contraction_weight_growth, double) X(volume_ratio_threshold, double) X(max_iterations, std::size_t)       \
  X(proxy_vertex_count, std::size_t) X(proxy_adapts_to_thickness, bool) X(contract_at_full_resolution, bool)  \
  X(shape_weight, double) X(sampling_weight, double) X(junction_merge_ratio, double)                          \
  X(centre_at_boundary_loops, bool) X(split_edges_leaving_the_mesh, bool) X(slice_long_regions, bool)        \
  X(node_spacing, double) X(merge_small_terminal_nodes, bool) X(centre_terminal_nodes, bool)                 \
  X(centre_nodes_on_medial_axis, bool) X(merge_branches_inside_junction_balls, bool)                         \
  X(merge_flush_branches, bool) X(merge_round_ends, bool) X(collapse_round_components, bool) X(parallel, bool)

namespace internal_np {
#define CGAL_MCS_OPTION_TAG(NAME, TYPE) enum mcs_##NAME##_t { mcs_##NAME };
CGAL_MCS_FOR_EACH_OPTION(CGAL_MCS_OPTION_TAG)
CGAL_MCS_OPTION_TAG(skeletonization_options, void)
#undef CGAL_MCS_OPTION_TAG
} // namespace internal_np

namespace parameters {

#define CGAL_MCS_NAMED_PARAMETER(NAME, TYPE)                                                                \
  template <class T = bool, class Tag = internal_np::all_default_t, class Base = internal_np::No_property> \
  Named_function_parameters<TYPE, internal_np::mcs_##NAME##_t, Named_function_parameters<T, Tag, Base> >   \
  NAME(TYPE value, const Named_function_parameters<T, Tag, Base>& rest = Named_function_parameters<T, Tag, Base>()) \
  {                                                                                                        \
    return Named_function_parameters<TYPE, internal_np::mcs_##NAME##_t,                                    \
                                     Named_function_parameters<T, Tag, Base> >(value, rest);               \
  }

/// \ingroup PkgMeshContractionSkeletonizationRef
/// \name Named parameters of this package
/// One per member of `Mesh_contraction_skeletonization_options`, of the member's type, and
/// `skeletonization_options()` for all of them at once.
/// @{
CGAL_MCS_FOR_EACH_OPTION(CGAL_MCS_NAMED_PARAMETER)
CGAL_MCS_NAMED_PARAMETER(skeletonization_options, Mesh_contraction_skeletonization_options)
/// @}
#undef CGAL_MCS_NAMED_PARAMETER

} // namespace parameters

namespace Mesh_contraction_internal {

// The options that the named parameters `np` give: `skeletonization_options` first (else the
// defaults), CGAL's `number_of_iterations` for max_iterations, then each option's own parameter.
template <class NamedParameters>
Mesh_contraction_skeletonization_options options_from_named_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Mesh_contraction_skeletonization_options options =
    choose_parameter(get_parameter(np, internal_np::mcs_skeletonization_options), Mesh_contraction_skeletonization_options());
  options.max_iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations), options.max_iterations);
#define CGAL_MCS_SET_OPTION(NAME, TYPE) \
  options.NAME = static_cast<TYPE>(choose_parameter(get_parameter(np, internal_np::mcs_##NAME), options.NAME));
  CGAL_MCS_FOR_EACH_OPTION(CGAL_MCS_SET_OPTION)
#undef CGAL_MCS_SET_OPTION
  return options;
}

} // namespace Mesh_contraction_internal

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
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{a model of `MeshContractionSkeletonizationVisitor`, or a callable
///       `bool(std::size_t iteration, double volume_ratio)` run after each contraction iteration;
///       returning `false` stops the contraction. It is copied: pass `std::ref(visitor)` to keep
///       what it records in `visitor`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{skeletonization_options}
///     \cgalParamDescription{all options at once, a `Mesh_contraction_skeletonization_options`;
///       the named parameters below override its members}
///     \cgalParamDefault{`Mesh_contraction_skeletonization_options()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{same as `max_iterations`}
///     \cgalParamDefault{that of `max_iterations`}
///   \cgalParamNEnd
///   \cgalParamNBegin{attraction_weight}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::attraction_weight`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{contraction_strength}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::contraction_strength`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{initial_contraction_weight}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::initial_contraction_weight`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{contraction_weight_growth}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::contraction_weight_growth`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{volume_ratio_threshold}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::volume_ratio_threshold`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_iterations}
///     \cgalParamDescription{`std::size_t`, see `Mesh_contraction_skeletonization_options::max_iterations`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{proxy_vertex_count}
///     \cgalParamDescription{`std::size_t`, see `Mesh_contraction_skeletonization_options::proxy_vertex_count`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{proxy_adapts_to_thickness}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::proxy_adapts_to_thickness`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{contract_at_full_resolution}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::contract_at_full_resolution`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{shape_weight}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::shape_weight`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{sampling_weight}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::sampling_weight`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{junction_merge_ratio}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::junction_merge_ratio`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{centre_at_boundary_loops}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::centre_at_boundary_loops`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{split_edges_leaving_the_mesh}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::split_edges_leaving_the_mesh`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{slice_long_regions}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::slice_long_regions`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{node_spacing}
///     \cgalParamDescription{`double`, see `Mesh_contraction_skeletonization_options::node_spacing`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{merge_small_terminal_nodes}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::merge_small_terminal_nodes`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{centre_terminal_nodes}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::centre_terminal_nodes`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{centre_nodes_on_medial_axis}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::centre_nodes_on_medial_axis`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{merge_branches_inside_junction_balls}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::merge_branches_inside_junction_balls`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{merge_flush_branches}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::merge_flush_branches`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{merge_round_ends}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::merge_round_ends`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{collapse_round_components}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::collapse_round_components`}
///     \cgalParamDefault{the member's}
///   \cgalParamNEnd
///   \cgalParamNBegin{parallel}
///     \cgalParamDescription{`bool`, see `Mesh_contraction_skeletonization_options::parallel`}
///     \cgalParamDefault{the member's}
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
                                  choose_parameter<Gt>(get_parameter(np, internal_np::geom_traits)),
                                  Mesh_contraction_internal::options_from_named_parameters(np));
  auto visitor = choose_parameter(get_parameter(np, internal_np::visitor), Mesh_contraction_skeletonization_visitor());
  skeletonization(skeleton, visitor);
}

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_H

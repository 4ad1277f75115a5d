// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The options of `Mesh_contraction_skeletonization` in one place (each default is written here and
// nowhere else), the statistics of a run, and the visitor that reports progress of every step.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_OPTIONS_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_OPTIONS_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace CGAL {

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Every option of `Mesh_contraction_skeletonization` and `extract_mesh_contraction_skeleton()`.
/// Each member is also a named parameter of the same name (`CGAL::parameters::node_spacing(2.)`).
/// Defaults are the paper's where it gives one. Lengths are relative (to the mesh's own scale), so
/// that the defaults suit a mesh of any size: none needs changing on ordinary data.
struct Mesh_contraction_skeletonization_options
{
  /// \name Step 1: geometry contraction (Section 4)
  /// Changing one of these resets the contraction (the next step starts from the input positions).
  /// @{

  /// \f$ W_H^0 \f$, the initial attraction weight of every vertex (dimensionless, > 0).
  double attraction_weight = 1.;
  /// \f$ \kappa \f$ in the initial contraction weight \f$ W_L^0 = \kappa\, S / \bar{A} \f$
  /// (\f$ S \f$: surface area, \f$ \bar{A} \f$: mean face area), dimensionless, > 0. Larger values
  /// remove more detail in the first iteration. It replaces the paper's \f$ 10^{-3}\sqrt{\bar{A}} \f$,
  /// which is not scale invariant (see the user manual).
  double contraction_strength = 2e-3;
  /// \f$ W_L^0 \f$ given directly (dimensionless, >= 0); 0 derives it from `contraction_strength`.
  double initial_contraction_weight = 0.;
  /// \f$ s_L \f$, the factor applied to \f$ W_L \f$ after each iteration (> 1).
  double contraction_weight_growth = 2.;
  /// \f$ \epsilon_{vol} \f$: the contraction has converged when the enclosed volume divided by the
  /// original volume is below it (in (0, 1)). Changing it does not reset the contraction.
  double volume_ratio_threshold = 1e-6;
  /// The most contraction iterations (>= 1; the paper gives no limit). Changing it does not reset
  /// the contraction.
  std::size_t max_iterations = 30;

  /// @}

  /// \name Large meshes (Section 7, "Implementation Details")
  /// Changing one of these resets the contraction.
  /// @{

  /// Size of the coarse level: a mesh with more than twice this many vertices is simplified,
  /// preserving its topology, to about this many vertices; contraction and surgery run on that
  /// proxy, the refinement on every input vertex. 0 (no proxy) or >= 100.
  std::size_t proxy_vertex_count = 20000;
  /// Whether the proxy keeps thin parts (fingers, tails) finer than the rest, so that a part a few
  /// edges thick keeps its branch.
  bool proxy_adapts_to_thickness = true;
  /// Whether, where the surgery runs on a proxy, the contraction still runs on every input vertex
  /// (the direct solve: several times slower, for users who need `contracted_point()` of every
  /// vertex).
  bool contract_at_full_resolution = false;

  /// @}

  /// \name Step 2: connectivity surgery (Section 5)
  /// @{

  /// \f$ w_a \f$, the weight of the shape cost in the surgery's cost (8) (>= 0).
  double shape_weight = 1.;
  /// \f$ w_b \f$, the weight of the sampling cost in the surgery's cost (8) (>= 0).
  double sampling_weight = 0.1;

  /// @}

  /// \name Step 3: embedding refinement (Section 6) and our additions to it
  /// @{

  /// A junction is merged with a neighbour when the merged node's centredness is below this ratio
  /// times its own (Section 6; in [0, 1], 0 disables merging).
  double junction_merge_ratio = 0.9;
  /// Whether a node is centred at its boundary loops' centres (true) or by the paper's equation 9,
  /// the mean displacement of the loops' contracted vertices (false).
  bool centre_at_boundary_loops = true;
  /// Whether an edge that leaves the mesh is split at a point inside.
  bool split_edges_leaving_the_mesh = true;
  /// Whether chains of regular nodes are joined and regions long for their width are cut into
  /// slices, one node each, so that a branch reaches the end of its limb and gets a node every
  /// `node_spacing` local radii whatever the mesh's resolution.
  bool slice_long_regions = true;
  /// Length of a slice along its branch, in local radii (> 0). Larger values give sparser skeletons
  /// (2: about one node per limb diameter).
  double node_spacing = 0.75;
  /// Whether a terminal node of fewer than 4 input vertices (a vertex the surgery left dangling) is
  /// merged into its neighbour.
  bool merge_small_terminal_nodes = true;
  /// Whether a terminal node moves to the centre of the largest inside ball that touches its limb's
  /// end.
  bool centre_terminal_nodes = true;
  /// Whether regular nodes and junctions move towards the medial axis.
  bool centre_nodes_on_medial_axis = true;
  /// Whether a terminal branch that stays inside the largest ball of its junction is merged into the
  /// junction (a nub of the surgery, not a protrusion).
  bool merge_branches_inside_junction_balls = true;
  /// Whether a terminal branch whose surface is flush with the surface around it is merged into its
  /// junction.
  bool merge_flush_branches = true;
  /// Whether the end of a terminal branch whose surface lies within an inner node's ball (the poles
  /// of a sphere) is merged into that node.
  bool merge_round_ends = true;
  /// Whether a tree component whose surface is round is reduced to one node at its sphere's centre.
  bool collapse_round_components = true;

  /// @}

  /// \name Execution
  /// @{

  /// Whether a second thread builds the refinement's inside test while the contraction runs. The
  /// result is the same bit for bit; only the time differs.
  bool parallel = true;

  /// @}

  /// Throws `Mesh_contraction_skeletonization_error` (`INVALID_PARAMETER`) naming the first option
  /// outside its range.
  void check() const
  {
    require(std::isfinite(attraction_weight) && attraction_weight > 0., "attraction_weight must be a finite number > 0");
    require(std::isfinite(contraction_strength) && contraction_strength > 0., "contraction_strength must be a finite number > 0");
    require(std::isfinite(initial_contraction_weight) && initial_contraction_weight >= 0.,
            "initial_contraction_weight must be >= 0");
    require(std::isfinite(contraction_weight_growth) && contraction_weight_growth > 1.,
            "contraction_weight_growth must be > 1");
    require(volume_ratio_threshold > 0. && volume_ratio_threshold < 1., "volume_ratio_threshold must be in (0, 1)");
    require(max_iterations >= 1, "max_iterations must be >= 1");
    require(proxy_vertex_count == 0 || proxy_vertex_count >= 100, "proxy_vertex_count must be 0 or >= 100");
    require(std::isfinite(shape_weight) && shape_weight >= 0., "shape_weight must be a finite number >= 0");
    require(std::isfinite(sampling_weight) && sampling_weight >= 0., "sampling_weight must be a finite number >= 0");
    require(junction_merge_ratio >= 0. && junction_merge_ratio <= 1., "junction_merge_ratio must be in [0, 1]");
    require(std::isfinite(node_spacing) && node_spacing > 0., "node_spacing must be a finite number > 0");
  }

  /// Whether the two option sets give the same contraction (every option of Step 1 and of the
  /// large meshes' group but the two that do not reset it).
  bool same_contraction(const Mesh_contraction_skeletonization_options& o) const
  {
    return attraction_weight == o.attraction_weight && contraction_strength == o.contraction_strength
           && initial_contraction_weight == o.initial_contraction_weight
           && contraction_weight_growth == o.contraction_weight_growth
           && proxy_vertex_count == o.proxy_vertex_count && proxy_adapts_to_thickness == o.proxy_adapts_to_thickness
           && contract_at_full_resolution == o.contract_at_full_resolution;
  }

private:
  static void require(bool ok, const char* message)
  {
    if(!ok)
      throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER, message);
  }
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// What the last run of each step of `Mesh_contraction_skeletonization` did (its
/// `statistics()`). Counts of a step are 0 until that step has run.
struct Mesh_contraction_skeletonization_statistics
{
  /// \name Preparation and large meshes
  /// @{
  std::size_t input_vertices = 0;      ///< vertices of the input that faces use
  std::size_t input_faces = 0;         ///< faces of the input
  std::size_t proxy_vertices = 0;      ///< vertices of the proxy (0 when the mesh is contracted as it is)
  /// @}

  /// \name Step 1: geometry contraction
  /// @{
  std::size_t iterations = 0;          ///< contraction iterations done
  double volume_ratio = 1.;            ///< enclosed volume over the original volume
  bool converged = false;              ///< the volume ratio fell below the threshold, or a plateau
  bool stopped_at_plateau = false;     ///< it stopped on a plateau (see `is_converged()`)
  /// @}

  /// \name Step 2: connectivity surgery
  /// @{
  std::size_t tunnels = 0;                            ///< the input's genus, summed over components
  std::size_t collapses_refused_to_keep_tunnels = 0;  ///< refused by the global tunnel check
  std::size_t peeled_faces = 0;                       ///< faces removed without a collapse
  std::size_t forced_collapses = 0;                   ///< collapses that broke the tunnel rule (0 on every mesh we know of)
  /// @}

  /// \name Step 3: embedding refinement
  /// @{
  std::size_t merged_terminal_nodes = 0;     ///< terminal nodes of fewer than 4 vertices merged
  std::size_t junction_merges = 0;           ///< junction merges (Section 6)
  std::size_t joined_chain_nodes = 0;        ///< regular nodes removed by joining chains
  std::size_t region_slices = 0;             ///< nodes added by slicing long regions
  std::size_t nodes_moved_inside = 0;        ///< nodes found outside the mesh and moved inside
  std::size_t medially_centred_nodes = 0;    ///< nodes moved towards the medial axis
  std::size_t centred_terminal_nodes = 0;    ///< terminal nodes moved to their end ball's centre
  std::size_t merged_branches = 0;           ///< terminal branches, round ends and round components merged
  std::size_t merged_branch_nodes = 0;       ///< the nodes those had
  std::size_t edge_splits = 0;               ///< edges leaving the mesh, split inside
  /// @}

  /// \name Time (seconds of wall-clock time)
  /// @{
  double preparation_seconds = 0.;   ///< validation, canonical frame, the proxy
  double contraction_seconds = 0.;   ///< all contraction iterations
  double surgery_seconds = 0.;       ///< the surgery
  double refinement_seconds = 0.;    ///< the refinement
  /// @}
};

/// \ingroup PkgMeshContractionSkeletonizationRef
/// The steps that a visitor hears about.
enum class Mesh_contraction_step {
  PROXY,        ///< simplification of a large mesh to its proxy (Section 7)
  CONTRACTION,  ///< geometry contraction (Section 4)
  SURGERY,      ///< connectivity surgery (Section 5)
  REFINEMENT    ///< embedding refinement (Section 6)
};

/// \ingroup PkgMeshContractionSkeletonizationRef
/// The name of a step ("proxy", "contraction", "surgery", "refinement").
inline const char* step_name(Mesh_contraction_step step)
{
  switch(step)
  {
    case Mesh_contraction_step::PROXY: return "proxy";
    case Mesh_contraction_step::CONTRACTION: return "contraction";
    case Mesh_contraction_step::SURGERY: return "surgery";
    default: return "refinement";
  }
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The visitor that `Mesh_contraction_skeletonization` calls during every step: a model of
/// `MeshContractionSkeletonizationVisitor` that does nothing. Derive from it and hide the hooks you
/// need; the others stay no-ops.
struct Mesh_contraction_skeletonization_visitor
{
  /// A step starts.
  void start_step(Mesh_contraction_step) {}
  /// A step ends.
  void end_step(Mesh_contraction_step) {}
  /// A contraction iteration ended (`iteration` counts from 1); return `false` to stop the contraction.
  bool contraction_iteration(std::size_t /* iteration */, double /* volume_ratio */) { return true; }
  /// The surgery has done `fraction` (in [0, 1]) of its collapses; called about a hundred times per run.
  void surgery_progress(double /* fraction */) {}
  /// Refinement stage `stage` (from 1) of `stages` starts; `name` says what it does.
  void refinement_stage(std::size_t /* stage */, std::size_t /* stages */, const char* /* name */) {}
};

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_OPTIONS_H

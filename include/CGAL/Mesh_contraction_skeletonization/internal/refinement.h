// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === The embedding refinement (paper, Section 6) in order: the only place where the order is written.
//
//   stage                                what for                               where
//   `merge_small_terminals()`            spurs the surgery left dangling        branch_merging.h
//   `centre_nodes()`                     equation (9)                           embedding_refinement.h
//   `merge_junctions()`                  junction merging (Section 6)           embedding_refinement.h
//   `join_regular_chains()`,             a node every few local radii           region_slicing.h
//   `slice_long_regions()`
//   `move_nodes_inside()`                no node outside the mesh               node_placement.h
//   `centre_nodes_on_medial_axis()`      regular nodes and junctions centred    node_placement.h
//   `centre_terminal_nodes()`            terminals at their limb's end ball     node_placement.h
//   `merge_branches_inside_junction_balls()`  nubs inside a junction            branch_merging.h
//   `merge_flush_branches()`             nubs flush with the surface            branch_merging.h
//   `merge_ends_inside_inner_balls()`    round ends inside an inner node's ball branch_merging.h
//   `collapse_round_components()`        a round component becomes one node     branch_merging.h
//   `split_edges_leaving_the_mesh()`     no edge outside the mesh               node_placement.h
//   `compute_radii()`                    local thickness (Section 8.1)          embedding_refinement.h
// All but equation (9), the junction merging and the radii are our additions: the paper leaves
// nodes outside the mesh where a cross-section is C-shaped (Section 6, last paragraph), and the
// surgery leaves short spurs. The merges come after the centring because they judge a branch by the
// inside balls of centred nodes; the splits come last because every move before them may create an
// edge that leaves the mesh.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_REFINEMENT_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_REFINEMENT_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_options.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Index_skeleton.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Inside_oracle.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/branch_merging.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/embedding_refinement.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/node_placement.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/region_slicing.h>

#include <cstddef>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Refines `skeleton` (the surgery's, regions in canonical vertex indices of `mesh`) in place with
/// the stages that `options` enables, counting what they do in `statistics`.
/// \param contracted the contracted position of every vertex of `mesh`
/// \param inside_oracle callable returning the `const Inside_oracle&` of `mesh` (built on demand:
///        the stages before the first that needs it do not wait for it)
/// \param stage_started called as `stage_started(stage, stages, name)` before each stage
template <class InsideOracleGetter, class StageStarted>
void refine_skeleton(Index_skeleton& skeleton, const Indexed_mesh& mesh, const Positions& contracted,
                     const Mesh_contraction_skeletonization_options& options, InsideOracleGetter inside_oracle,
                     Mesh_contraction_skeletonization_statistics& statistics, StageStarted stage_started)
{
  const Mesh_contraction_skeletonization_options& o = options;
  const bool enabled[] = {o.merge_small_terminal_nodes, true, o.junction_merge_ratio > 0., o.slice_long_regions,
                          true, o.centre_nodes_on_medial_axis, o.centre_terminal_nodes,
                          o.merge_branches_inside_junction_balls, o.merge_flush_branches, o.merge_round_ends,
                          o.collapse_round_components, o.split_edges_leaving_the_mesh, true};
  std::size_t stages = 0;
  for(bool e : enabled)
    stages += e ? 1 : 0;
  std::size_t stage = 0;
  const auto start = [&](const char* name) { stage_started(++stage, stages, name); };

  Mesh_contraction_skeletonization_statistics& s = statistics;
  s.merged_terminal_nodes = s.junction_merges = s.joined_chain_nodes = s.region_slices = s.nodes_moved_inside =
    s.medially_centred_nodes = s.centred_terminal_nodes = s.merged_branches = s.merged_branch_nodes = s.edge_splits = 0;

  if(o.merge_small_terminal_nodes)
  {
    start("merge small terminal nodes");
    s.merged_terminal_nodes = merge_small_terminals(skeleton);
  }
  // the mesh's edges at each vertex, for the boundary loops of the centring and the slices
  const Vertex_adjacency adjacency(mesh.faces, mesh.number_of_vertices());
  start("centre nodes (equation 9)");
  centre_nodes(skeleton, mesh, adjacency, contracted, o.centre_at_boundary_loops);
  if(o.junction_merge_ratio > 0.)
  {
    start("merge junctions");
    s.junction_merges = merge_junctions(skeleton, mesh.points, o.junction_merge_ratio);
  }
  if(o.slice_long_regions)
  {
    start("slice long regions");
    s.joined_chain_nodes = join_regular_chains(skeleton, adjacency);
    s.region_slices = slice_long_regions(skeleton, mesh, adjacency, o.node_spacing);
  }
  start("move nodes inside");
  const Inside_oracle& oracle = inside_oracle();
  s.nodes_moved_inside = move_nodes_inside(skeleton, oracle, mesh.points);
  if(o.centre_nodes_on_medial_axis)
  {
    start("centre nodes on the medial axis");
    s.medially_centred_nodes = centre_nodes_on_medial_axis(skeleton, oracle, mesh.points);
  }
  if(o.centre_terminal_nodes)
  {
    start("centre terminal nodes");
    s.centred_terminal_nodes = centre_terminal_nodes(skeleton, mesh, adjacency, oracle);
  }
  if(o.merge_branches_inside_junction_balls)
  {
    start("merge branches inside junction balls");
    s.merged_branches += merge_branches_inside_junction_balls(skeleton, oracle, s.merged_branch_nodes);
  }
  if(o.merge_flush_branches)
  {
    start("merge flush branches");
    s.merged_branches += merge_flush_branches(skeleton, oracle, mesh.points, adjacency, flush_branch_height,
                                              s.merged_branch_nodes);
  }
  if(o.merge_round_ends)
  {
    start("merge round ends");
    s.merged_branches += merge_ends_inside_inner_balls(skeleton, oracle, mesh.points, round_end_tolerance,
                                                       s.merged_branch_nodes);
  }
  if(o.collapse_round_components)
  {
    start("collapse round components");
    s.merged_branches += collapse_round_components(skeleton, mesh.points, mesh.faces, adjacency, oracle,
                                                   round_component_spread, s.merged_branch_nodes);
  }
  if(o.split_edges_leaving_the_mesh)
  {
    start("split edges leaving the mesh");
    s.edge_splits = split_edges_leaving_the_mesh(skeleton, oracle, mesh.points);
  }
  start("radii (Section 8.1)");
  compute_radii(skeleton, mesh.points);
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_REFINEMENT_H

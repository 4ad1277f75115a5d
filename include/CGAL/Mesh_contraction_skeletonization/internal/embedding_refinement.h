// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Embedding refinement (paper, Section 6, equation 9) and local thickness (Section 8.1)
//
// Each skeleton node k owns the region Pi_k of input vertices collapsed into it. The region's
// boundaries are the loops of its vertices that have a mesh edge into a neighbouring region; the
// weighted mean contraction displacement of a loop (9)
//     d_j = sum_{i in S_j} l_{j,i} (v~_i - v_i) / sum_{i in S_j} l_{j,i}
// tells how far the contraction moved that part of the surface off centre, and the node is moved back:
//     regular node (2 boundaries)   u <- u - (d_1 + d_2) / 2
//     junction (3 or more)          u <- u - sum_j L_j d_j / sum_j L_j   (L_j: loop length)
//     terminal or isolated node     u <- u - mean_{i in Pi_k} (v~_i - v_i)
// l_{j,i} is the length of the loop edges at vertex i: the mesh edges from i to other vertices of
// the same loop S_j (two for a clean loop).
//
// Then junction merging: a junction k is merged with the neighbour m that gives the smallest
// sigma' (standard deviation of the distances from the merged node to the vertices of
// Pi_k U Pi_m) if sigma' < 0.9 sigma_k; repeated until no merge applies. The merged node sits at the
// neighbour's position (that is the candidate whose centredness was measured). We refuse a merge of
// two nodes with a common neighbour: it would fold two edges into one and lose a cycle of the
// skeleton, i.e. change its topology.
//
// Local thickness (Section 8.1): r_k, the mean distance from node k to the vertices of Pi_k
// (`compute_radii()`).
//
// The order of the whole refinement, with our additions, is written in refinement.h.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_EMBEDDING_REFINEMENT_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_EMBEDDING_REFINEMENT_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Index_skeleton.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Moves every node to the centre of its region (equation 9 and the rules after it).
///
/// With `at_boundary_loops` (our default), a loop's displacement is measured from the loop's own
/// centre instead of from its contracted vertices: d_j = u - c_j, where c_j is the loop's centre
/// (its vertices' input positions weighted by the lengths l_{j,i}, as in equation 9) and u the
/// node's position. The rules after equation 9 then put a regular node at (c_1 + c_2) / 2 and a
/// junction at the loop-length weighted mean of its loops' centres. Why: equation 9 moves the node
/// by the loops' mean displacement, which puts it at the loops' centre only if the loops' contracted
/// vertices sit where the node is. They sit at the borders with the neighbouring nodes, and where the
/// contraction left a sheet or a thick part (the coarse proxy of a large mesh, a flat torso) the
/// difference is carried into the node's position; the loops' own centres give a more central
/// skeleton on every mesh of the quality table. Terminals follow the paper either way. With `at_boundary_loops` false, the paper's equation 9 as written.
inline void centre_nodes(Index_skeleton& skeleton, const Indexed_mesh& mesh, const Vertex_adjacency& adjacency,
                         const Positions& contracted, bool at_boundary_loops = true)
{
  const std::size_t m = skeleton.number_of_nodes();
  const std::vector<int> node = node_of_each_vertex(skeleton, mesh.number_of_vertices());
  // `adjacency`: the mesh's edges at each vertex (the mesh is closed and consistently oriented: each
  // neighbour is listed once), which is five times faster than sorting the unique edges
  const std::size_t n = mesh.number_of_vertices();
  const Positions displacement = contracted - mesh.points; // v~_i - v_i

  // boundary loop S_j of node k towards neighbour node m: (k, m, vertex) triples, sorted, so that
  // each loop is a run of equal (k, m) with its vertices increasing (flat arrays: at 416k vertices
  // a map of vectors and per-vertex edge lists took half of the refinement's time)
  std::vector<std::array<int, 3> > loop_vertices;
  for(int a = 0; a < static_cast<int>(n); ++a)
    for(const int* it = adjacency.neighbours_begin(a); it != adjacency.neighbours_end(a); ++it)
    {
      const int b = *it;
      const int ka = node[static_cast<std::size_t>(a)], kb = node[static_cast<std::size_t>(b)];
      if(a > b || ka == kb)
        continue;
      loop_vertices.push_back({ka, kb, a});
      loop_vertices.push_back({kb, ka, b});
    }
  std::sort(loop_vertices.begin(), loop_vertices.end());
  loop_vertices.erase(std::unique(loop_vertices.begin(), loop_vertices.end()), loop_vertices.end());

  std::vector<int> in_loop(n, -1);

  // per node: sum of d_j, sum of L_j d_j, sum of L_j, number of loops
  std::vector<Eigen::RowVector3d> plain_sum(m, Eigen::RowVector3d::Zero()), weighted_sum(m, Eigen::RowVector3d::Zero());
  std::vector<double> weight(m, 0.);
  std::vector<int> loop_count(m, 0);
  int loop_id = 0;
  std::vector<int> s;
  for(std::size_t begin = 0; begin < loop_vertices.size(); ++loop_id)
  {
    std::size_t end = begin;
    s.clear();
    while(end < loop_vertices.size() && loop_vertices[end][0] == loop_vertices[begin][0]
          && loop_vertices[end][1] == loop_vertices[begin][1])
      s.push_back(loop_vertices[end++][2]);
    const std::size_t k = static_cast<std::size_t>(loop_vertices[begin][0]);
    begin = end;
    for(int v : s)
      in_loop[static_cast<std::size_t>(v)] = loop_id;
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero(), centre_sum = Eigen::RowVector3d::Zero();
    double total = 0.;
    for(int v : s)
    {
      double l = 0.; // l_{j,i}: lengths of the loop edges at v
      for(const int* w = adjacency.neighbours_begin(v); w != adjacency.neighbours_end(v); ++w)
        if(in_loop[static_cast<std::size_t>(*w)] == loop_id)
          l += (mesh.points.row(v) - mesh.points.row(*w)).norm();
      sum += l * displacement.row(v);
      centre_sum += l * mesh.points.row(v);
      total += l;
    }
    Eigen::RowVector3d mean_displacement = Eigen::RowVector3d::Zero(), centre = Eigen::RowVector3d::Zero();
    if(total > 0.)
    {
      mean_displacement = sum / total;
      centre = centre_sum / total;
    }
    else
    {
      // no two vertices of the loop share an edge (a loop of one vertex): plain means
      for(int v : s)
      {
        mean_displacement += displacement.row(v);
        centre += mesh.points.row(v);
      }
      mean_displacement /= static_cast<double>(s.size());
      centre /= static_cast<double>(s.size());
    }
    const Eigen::RowVector3d d = at_boundary_loops ? Eigen::RowVector3d(skeleton.positions.row(static_cast<Eigen::Index>(k)) - centre) // u - c_j
                                                   : mean_displacement; // equation (9)
    const double loop_length = total > 0. ? 0.5 * total : 1.; // each loop edge counted at both ends
    ++loop_count[k];
    plain_sum[k] += d;
    weighted_sum[k] += loop_length * d;
    weight[k] += loop_length;
  }

  for(std::size_t k = 0; k < m; ++k)
  {
    Eigen::RowVector3d shift = Eigen::RowVector3d::Zero();
    if(loop_count[k] >= 3)
      shift = weighted_sum[k] / weight[k]; // junction: loops weighted by their lengths
    else if(loop_count[k] == 2)
      shift = plain_sum[k] / 2.;           // regular node: (d_1 + d_2) / 2
    else
    {
      for(int v : skeleton.regions[k])     // terminal or isolated node: mean over the region
        shift += displacement.row(v);
      shift /= static_cast<double>(skeleton.regions[k].size());
    }
    skeleton.positions.row(static_cast<Eigen::Index>(k)) -= shift;
  }
}

/// Standard deviation of the distances from `p` to the points of `regions` (the centredness sigma).
inline double centredness(const Eigen::RowVector3d& p, const Positions& points,
                          const std::vector<int>& a, const std::vector<int>* b = nullptr)
{
  double sum = 0., sum2 = 0.;
  std::size_t count = 0;
  auto add = [&](const std::vector<int>& region) {
    for(int v : region)
    {
      const double d = (points.row(v) - p).norm();
      sum += d;
      sum2 += d * d;
      ++count;
    }
  };
  add(a);
  if(b)
    add(*b);
  if(count == 0)
    return 0.;
  const double mean = sum / static_cast<double>(count);
  return std::sqrt(std::max(0., sum2 / static_cast<double>(count) - mean * mean));
}

/// Junction merging of Section 6 with ratio `merge_ratio` (paper: 0.9). Returns the number of merges.
inline std::size_t merge_junctions(Index_skeleton& skeleton, const Positions& points, double merge_ratio)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > adjacency = node_neighbors(skeleton);
  for(auto& a : adjacency)
    std::sort(a.begin(), a.end());
  std::vector<char> alive(m, 1);
  std::size_t merges = 0;

  bool merged_any = true;
  while(merged_any)
  {
    merged_any = false;
    for(std::size_t k = 0; k < m; ++k)
    {
      if(!alive[k] || adjacency[k].size() < 3)
        continue;
      const double sigma = centredness(skeleton.positions.row(static_cast<Eigen::Index>(k)), points, skeleton.regions[k]);
      int best = -1;
      double best_sigma = merge_ratio * sigma;
      for(int nb : adjacency[k])
      {
        // a common neighbour would turn two edges into one: the skeleton would lose a cycle
        const std::vector<int>& an = adjacency[static_cast<std::size_t>(nb)];
        bool common = false;
        for(int x : an)
          if(x != static_cast<int>(k) && std::binary_search(adjacency[k].begin(), adjacency[k].end(), x))
          {
            common = true;
            break;
          }
        if(common)
          continue;
        const double merged = centredness(skeleton.positions.row(nb), points, skeleton.regions[k],
                                          &skeleton.regions[static_cast<std::size_t>(nb)]);
        if(merged < best_sigma)
        {
          best_sigma = merged;
          best = nb;
        }
      }
      if(best < 0)
        continue;

      // the merged node keeps index k (so this sweep re-examines it) and takes the neighbour's position
      const std::size_t b = static_cast<std::size_t>(best);
      skeleton.positions.row(static_cast<Eigen::Index>(k)) = skeleton.positions.row(best);
      skeleton.anchors.row(static_cast<Eigen::Index>(k)) = skeleton.anchors.row(best);
      std::vector<int>& region = skeleton.regions[k];
      region.insert(region.end(), skeleton.regions[b].begin(), skeleton.regions[b].end());
      std::sort(region.begin(), region.end());
      skeleton.regions[b].clear();
      for(int x : adjacency[b])
      {
        if(x == static_cast<int>(k))
          continue;
        std::vector<int>& ax = adjacency[static_cast<std::size_t>(x)];
        ax.erase(std::find(ax.begin(), ax.end(), best));
        ax.insert(std::lower_bound(ax.begin(), ax.end(), static_cast<int>(k)), static_cast<int>(k));
        adjacency[k].insert(std::lower_bound(adjacency[k].begin(), adjacency[k].end(), x), x);
      }
      adjacency[k].erase(std::find(adjacency[k].begin(), adjacency[k].end(), best));
      adjacency[b].clear();
      alive[b] = 0;
      ++merges;
      merged_any = true;
    }
  }

  if(merges > 0)
    remove_dead_nodes(skeleton, alive, adjacency);
  return merges;
}

/// r_k: mean distance from node k to the input positions of the vertices of Pi_k (Section 8.1).
inline void compute_radii(Index_skeleton& skeleton, const Positions& points)
{
  skeleton.radii.assign(skeleton.number_of_nodes(), 0.);
  for(std::size_t k = 0; k < skeleton.number_of_nodes(); ++k)
    skeleton.radii[k] = node_thickness(skeleton, k, points);
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_EMBEDDING_REFINEMENT_H

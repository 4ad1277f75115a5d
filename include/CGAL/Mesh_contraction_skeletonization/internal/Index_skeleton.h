// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === The skeleton while it is refined (Section 6): nodes, their regions and their edges
//
// The connectivity surgery leaves a 1D graph whose nodes are surviving vertices of the contracted
// mesh; `skeleton_from_surgery()` turns it into an `Index_skeleton`, which every step of the
// refinement edits (embedding_refinement.h, branch_merging.h, region_slicing.h, node_placement.h):
// node k has a position, its contracted position (the anchor), and the region Pi_k of input vertices
// collapsed into it, in canonical vertex indices (Indexed_mesh.h). Every input vertex is in exactly
// one region, and the steps keep it so. The helpers below read the regions on the mesh: the node of
// each vertex, the boundary of a region, the width of a loop, the thickness of a node (Section 8.1).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INDEX_SKELETON_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INDEX_SKELETON_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/connectivity_surgery.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// A skeleton in canonical vertex indices: node k has position row k, region `regions[k]`.
struct Index_skeleton
{
  Positions positions;                      // m x 3
  Positions anchors;                        // m x 3: the node's contracted position (surgery's output)
  std::vector<std::vector<int> > regions;   // Pi_k, increasing vertex indices
  std::vector<std::pair<int, int> > edges;  // (a < b), sorted, no duplicates
  std::vector<double> radii;                // r_k; empty until computed

  std::size_t number_of_nodes() const { return regions.size(); }

  /// Appends a node at `p` (its anchor too, where the anchors are kept) and returns its index.
  int add_node(const Eigen::RowVector3d& p, std::vector<int> region)
  {
    const int c = static_cast<int>(regions.size());
    regions.push_back(std::move(region));
    positions.conservativeResize(c + 1, 3);
    positions.row(c) = p;
    if(anchors.rows() == c)
    {
      anchors.conservativeResize(c + 1, 3);
      anchors.row(c) = p;
    }
    return c;
  }
};

/// The 1D graph left by the surgery: one node per survivor at its contracted position.
inline Index_skeleton skeleton_from_surgery(const Surgery_result& surgery, const Positions& contracted)
{
  Index_skeleton skeleton;
  const std::size_t m = surgery.survivors.size();
  std::vector<int> node_of_survivor(surgery.node_of_vertex.size(), -1);
  skeleton.positions.resize(static_cast<Eigen::Index>(m), 3);
  skeleton.regions.resize(m);
  for(std::size_t k = 0; k < m; ++k)
  {
    node_of_survivor[static_cast<std::size_t>(surgery.survivors[k])] = static_cast<int>(k);
    skeleton.positions.row(static_cast<Eigen::Index>(k)) = contracted.row(surgery.survivors[k]);
  }
  for(std::size_t i = 0; i < surgery.node_of_vertex.size(); ++i)
    skeleton.regions[static_cast<std::size_t>(node_of_survivor[static_cast<std::size_t>(surgery.node_of_vertex[i])])]
      .push_back(static_cast<int>(i));
  skeleton.anchors = skeleton.positions;
  for(const auto& e : surgery.edges)
  {
    const int a = node_of_survivor[static_cast<std::size_t>(e.first)];
    const int b = node_of_survivor[static_cast<std::size_t>(e.second)];
    skeleton.edges.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(skeleton.edges.begin(), skeleton.edges.end());
  return skeleton;
}

/// Node of every vertex, from the regions.
inline std::vector<int> node_of_each_vertex(const Index_skeleton& skeleton, std::size_t n)
{
  std::vector<int> node(n, -1);
  for(std::size_t k = 0; k < skeleton.regions.size(); ++k)
    for(int v : skeleton.regions[k])
      node[static_cast<std::size_t>(v)] = static_cast<int>(k);
  return node;
}

inline std::vector<std::vector<int> > node_neighbors(const Index_skeleton& skeleton)
{
  std::vector<std::vector<int> > adjacency(skeleton.number_of_nodes());
  for(const auto& e : skeleton.edges)
  {
    adjacency[static_cast<std::size_t>(e.first)].push_back(e.second);
    adjacency[static_cast<std::size_t>(e.second)].push_back(e.first);
  }
  return adjacency;
}

/// Walks from node `from` to its neighbour `next` and on through nodes of degree 2, appending each of
/// them to `passed`, and returns the first node of another degree, or `from` if the walk comes back to
/// it (a cycle of nodes of degree 2). `adjacency`: `node_neighbors()`.
inline int follow_regular_nodes(const std::vector<std::vector<int> >& adjacency, int from, int next,
                                std::vector<int>& passed)
{
  int previous = from, current = next;
  while(adjacency[static_cast<std::size_t>(current)].size() == 2 && current != from)
  {
    passed.push_back(current);
    const std::vector<int>& a = adjacency[static_cast<std::size_t>(current)];
    const int after = a[0] == previous ? a[1] : a[0];
    previous = current;
    current = after;
  }
  return current;
}

/// Drops the nodes that are not `alive`, keeping the order of the others; the edges are rebuilt from
/// `adjacency` (node neighbours, already updated for the merges).
inline void remove_dead_nodes(Index_skeleton& skeleton, const std::vector<char>& alive,
                              const std::vector<std::vector<int> >& adjacency)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<int> new_index(m, -1);
  int next = 0;
  for(std::size_t k = 0; k < m; ++k)
    if(alive[k])
      new_index[k] = next++;
  Index_skeleton compact;
  compact.positions.resize(next, 3);
  compact.anchors.resize(next, 3);
  compact.regions.resize(static_cast<std::size_t>(next));
  for(std::size_t k = 0; k < m; ++k)
    if(alive[k])
    {
      compact.positions.row(new_index[k]) = skeleton.positions.row(static_cast<Eigen::Index>(k));
      compact.anchors.row(new_index[k]) = skeleton.anchors.row(static_cast<Eigen::Index>(k));
      compact.regions[static_cast<std::size_t>(new_index[k])] = std::move(skeleton.regions[k]);
      for(int x : adjacency[k])
        if(static_cast<int>(k) < x)
          compact.edges.emplace_back(new_index[k], new_index[static_cast<std::size_t>(x)]);
    }
  std::sort(compact.edges.begin(), compact.edges.end());
  skeleton = std::move(compact);
}

/// The vertices of `region` (node k's) that have a mesh edge into node `other`'s region, or into
/// any other region if `other` is -1; in the order of `region`. `node`: `node_of_each_vertex()`.
inline std::vector<int> region_boundary(const std::vector<int>& region, int k, int other, const std::vector<int>& node,
                                        const Vertex_adjacency& adjacency)
{
  std::vector<int> boundary;
  for(int v : region)
    for(const int* it = adjacency.neighbours_begin(v); it != adjacency.neighbours_end(v); ++it)
    {
      const int owner = node[static_cast<std::size_t>(*it)];
      if(owner != k && (other < 0 || owner == other))
      {
        boundary.push_back(v);
        break;
      }
    }
  return boundary;
}

/// Width of a loop of vertices (a tube's radius where the loop goes round it): the mean distance from
/// the loop's vertices to their mean. `loop` must not be empty.
inline double loop_width(const Positions& points, const std::vector<int>& loop)
{
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  for(int v : loop)
    centre += points.row(v);
  centre /= static_cast<double>(loop.size());
  double w = 0.;
  for(int v : loop)
    w += (points.row(v) - centre).norm();
  return w / static_cast<double>(loop.size());
}

/// r_k for node k at its current position: the mean distance to the input positions of the vertices
/// of Pi_k (0 for an empty region).
inline double node_thickness(const Index_skeleton& skeleton, std::size_t k, const Positions& points)
{
  const std::vector<int>& region = skeleton.regions[k];
  double sum = 0.;
  for(int v : region)
    sum += (points.row(v) - skeleton.positions.row(static_cast<Eigen::Index>(k))).norm();
  return region.empty() ? 0. : sum / static_cast<double>(region.size());
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INDEX_SKELETON_H

// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === A node every few local radii along a branch (our addition to Section 6)
//
// The surgery leaves a node wherever a collapse stopped, so the node density along a branch follows
// the resolution it ran at (the direct solve and the proxy of the same shape differ by a factor 2).
// `join_regular_chains()` joins each chain of regular nodes into one region, and `slice_long_regions()`
// cuts regular and terminal regions that are long for their width into slices of a set length, one
// node each, ordered by the geodesic distance from the region's boundary loops.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_REGION_SLICING_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_REGION_SLICING_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Index_skeleton.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Geodesic distance from `sources` to every vertex of the region of node `k`, along mesh edges that
/// stay in the region (Dijkstra). `distance` is indexed by vertex and must hold infinity on the
/// region; the caller reads it and resets it.
inline void region_distances(const std::vector<int>& sources, int k, const std::vector<int>& node,
                             const Vertex_adjacency& adjacency, const Positions& points,
                             std::vector<double>& distance)
{
  typedef std::pair<double, int> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(int v : sources)
  {
    distance[static_cast<std::size_t>(v)] = 0.;
    queue.emplace(0., v);
  }
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > distance[static_cast<std::size_t>(top.second)])
      continue;
    for(const int* it = adjacency.neighbours_begin(top.second); it != adjacency.neighbours_end(top.second); ++it)
    {
      const int w = *it;
      if(node[static_cast<std::size_t>(w)] != k)
        continue;
      const double d = top.first + (points.row(w) - points.row(top.second)).norm();
      if(d < distance[static_cast<std::size_t>(w)])
      {
        distance[static_cast<std::size_t>(w)] = d;
        queue.emplace(d, w);
      }
    }
  }
}

/// Our addition to Section 6: every chain of two or more regular nodes (degree 2) between two
/// distinct other nodes becomes one node, whose region is the union of theirs; `slice_long_regions()`
/// then cuts it again into slices of a set length.
///
/// Why: the surgery leaves a node wherever a collapse stopped, so the node density along a branch
/// follows the resolution the surgery ran at: on armadillo, Loop 1 (104k vertices) the direct solve
/// leaves 326 nodes, its 20000-vertex proxy 153. Centredness follows the density (a short slice of a
/// tube is closer to all its vertices), so the fast path and the direct solve would give different
/// skeletons of the same shape. Joined and re-cut, a branch gets a node every `spacing` local widths
/// whatever the resolution.
///
/// A chain that returns to the node it left (a cycle through one junction) or a cycle of regular
/// nodes alone is left as it is: one node in its place would fold two edges into one or leave no
/// boundary to measure from. So is a chain whose vertices are not connected along mesh edges, or do
/// not touch both end nodes' regions: the slicing could not cut it, and one node would stand for the
/// whole branch. The joined node keeps the first node's index, the region-size weighted
/// mean of the positions and the contracted position (anchor) of the chain's middle node. Edges
/// change only inside the chain, so the cycles and components stay. Returns the number of nodes
/// removed.
inline std::size_t join_regular_chains(Index_skeleton& skeleton, const Vertex_adjacency& adjacency)
{
  const std::size_t m = skeleton.number_of_nodes();
  const std::vector<int> node = node_of_each_vertex(skeleton, adjacency.begin.size() - 1);
  std::vector<char> in_chain(m, 0), reached(node.size(), 0);
  // whether the vertices of `chain` (all of them, `size`) are connected and touch both ends' regions
  const auto sliceable_union = [&](const std::vector<int>& chain, std::size_t size, int end0, int end1) {
    for(int c : chain)
      in_chain[static_cast<std::size_t>(c)] = 1;
    std::vector<int> stack{skeleton.regions[static_cast<std::size_t>(chain.front())].front()}, seen = stack;
    reached[static_cast<std::size_t>(stack.front())] = 1;
    bool touches0 = false, touches1 = false;
    while(!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for(const int* it = adjacency.neighbours_begin(v); it != adjacency.neighbours_end(v); ++it)
      {
        const int owner = node[static_cast<std::size_t>(*it)];
        touches0 = touches0 || owner == end0;
        touches1 = touches1 || owner == end1;
        if(owner >= 0 && in_chain[static_cast<std::size_t>(owner)] && !reached[static_cast<std::size_t>(*it)])
        {
          reached[static_cast<std::size_t>(*it)] = 1;
          stack.push_back(*it);
          seen.push_back(*it);
        }
      }
    }
    for(int v : seen)
      reached[static_cast<std::size_t>(v)] = 0;
    for(int c : chain)
      in_chain[static_cast<std::size_t>(c)] = 0;
    return seen.size() == size && touches0 && touches1;
  };
  std::vector<std::vector<int> > adjacent = node_neighbors(skeleton);
  const auto regular = [&](int k) { return adjacent[static_cast<std::size_t>(k)].size() == 2; };
  std::vector<char> visited(m, 0), alive(m, 1);
  std::size_t joined = 0;
  for(std::size_t start = 0; start < m; ++start)
  {
    if(visited[start] || !regular(static_cast<int>(start)))
      continue;
    const int k = static_cast<int>(start);
    visited[start] = 1;
    // walk from k through side s until a node that is not regular (or back to k: a cycle of regular nodes)
    std::array<std::vector<int>, 2> side;
    std::array<int, 2> end{{-1, -1}};
    bool cycle = false;
    for(int s = 0; s < 2 && !cycle; ++s)
    {
      std::vector<int>& passed = side[static_cast<std::size_t>(s)];
      const int current = follow_regular_nodes(adjacent, k, adjacent[start][static_cast<std::size_t>(s)], passed);
      for(int x : passed)
        visited[static_cast<std::size_t>(x)] = 1;
      cycle = current == k;
      end[static_cast<std::size_t>(s)] = current;
    }
    if(cycle || end[0] == end[1])
      continue;
    std::vector<int> chain(side[0].rbegin(), side[0].rend());
    chain.push_back(k);
    chain.insert(chain.end(), side[1].begin(), side[1].end());
    std::size_t size = 0;
    for(int c : chain)
      size += skeleton.regions[static_cast<std::size_t>(c)].size();
    if(chain.size() < 2 || skeleton.regions[static_cast<std::size_t>(chain.front())].empty()
       || !sliceable_union(chain, size, end[0], end[1]))
      continue;
    // chain runs from end[0] to end[1]; it becomes node chain[0]
    const int target = chain.front();
    std::vector<int> region;
    Eigen::RowVector3d weighted = Eigen::RowVector3d::Zero();
    for(int c : chain)
    {
      const std::vector<int>& r = skeleton.regions[static_cast<std::size_t>(c)];
      weighted += static_cast<double>(r.size()) * skeleton.positions.row(c);
      region.insert(region.end(), r.begin(), r.end());
    }
    std::sort(region.begin(), region.end());
    if(!region.empty())
      skeleton.positions.row(target) = weighted / static_cast<double>(region.size());
    skeleton.anchors.row(target) = skeleton.anchors.row(chain[chain.size() / 2]);
    skeleton.regions[static_cast<std::size_t>(target)] = std::move(region);
    for(std::size_t x = 1; x < chain.size(); ++x)
    {
      alive[static_cast<std::size_t>(chain[x])] = 0;
      skeleton.regions[static_cast<std::size_t>(chain[x])].clear();
    }
    adjacent[static_cast<std::size_t>(target)] = {end[0], end[1]};
    for(int& x : adjacent[static_cast<std::size_t>(end[1])])
      if(x == chain.back())
        x = target;
    joined += chain.size() - 1;
  }
  if(joined > 0)
    remove_dead_nodes(skeleton, alive, adjacent);
  return joined;
}

/// Our addition to Section 6: long regions are cut into slices, one node each, so that the skeleton
/// samples a limb every `spacing` local radii whatever the resolution the surgery ran at.
///
/// Why: the paper puts a terminal node at the mean of its region. The contraction shortens limbs from
/// their tips, more so on a noisy surface, and the surgery can then collapse a whole limb into one
/// terminal node: its mean sits half-way along the limb and the skeleton stops there (a noisy copy of
/// CGAL's elephant loses half a leg). A regular node whose region spans a
/// long stretch of a tube (few surgery nodes, as on the coarse proxy of a large mesh) is centred, but
/// stands for the whole stretch.
///
/// How: for a terminal node, the geodesic distance d from the region's boundary (its vertices with a
/// mesh edge into another region) cuts the region into rings round the limb, from the neighbour to the
/// tip. For a regular node between neighbours a and b, the parameter t = d_a / (d_a + d_b) of the
/// geodesic distances to the two boundaries cuts it into rings from a to b. Each ring becomes a node at
/// the mean of its vertices, and the nodes form a chain in place of the old node. Width w: the mean
/// distance from a boundary's vertices to their mean (the tube's radius there; averaged over both
/// boundaries of a regular node). Length: the largest d (terminal), or the mean of d_a over the
/// vertices of boundary b (regular). A regular region is cut into slices of about `spacing` x w:
/// length / (spacing w) rounded, and only if that is 2 or more. A terminal region longer than 2 w is
/// cut into floor(length / w) slices, whatever the spacing: thinner end slices leave a fingertip of
/// `man.off` with a small terminal outside the mesh. The default spacing 0.75: 0.5 is a little more
/// centred (0.005 per vertex on the 16 meshes of the quality table) but changes more under noise, 1
/// is less centred (0.009). A region gets at most 256 slices, or one per 8 of its vertices where that
/// allows more: a vessel 400 radii long gets its nodes every `spacing` radii like a short limb, and
/// the floor of 256 leaves the regions of a coarse mesh to their length alone. A region that is not
/// connected, lacks a boundary, or has fewer than 8 vertices is left alone, and so are junctions.
/// Every vertex stays in exactly one node; the first slice keeps the node's index. Scale-free, and
/// deterministic in the canonical vertex order. Returns the number of nodes added.
inline std::size_t slice_long_regions(Index_skeleton& skeleton, const Indexed_mesh& mesh,
                                      const Vertex_adjacency& adjacency, double spacing = 0.75)
{
  const std::size_t n = mesh.number_of_vertices();
  const std::size_t m = skeleton.number_of_nodes();
  const std::vector<int> node = node_of_each_vertex(skeleton, n);
  const std::vector<std::vector<int> > adjacent = node_neighbors(skeleton);
  const auto sliceable = [&](std::size_t k) {
    return (adjacent[k].size() == 1 || adjacent[k].size() == 2) && skeleton.regions[k].size() >= 8;
  };
  const Positions& points = mesh.points;
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(n, infinity), other(n, infinity);

  // chain[k]: the nodes that replace node k, from its first neighbour's side on (k alone if not cut)
  std::vector<std::vector<int> > chain(m);
  std::size_t added = 0;
  for(std::size_t k = 0; k < m; ++k)
  {
    chain[k] = {static_cast<int>(k)};
    if(!sliceable(k))
      continue;
    const std::vector<int> region = skeleton.regions[k];
    const int kk = static_cast<int>(k);
    // boundary[j]: the region's vertices with a mesh edge into neighbour j's region (terminal: any
    // other region)
    const bool terminal = adjacent[k].size() == 1;
    std::vector<std::vector<int> > boundary(terminal ? 1 : 2);
    for(std::size_t j = 0; j < boundary.size(); ++j)
      boundary[j] = region_boundary(region, kk, terminal ? -1 : adjacent[k][j], node, adjacency);
    bool usable = true;
    for(const std::vector<int>& b : boundary)
      usable = usable && !b.empty();
    if(!usable)
      continue;
    double width = 0.;
    for(const std::vector<int>& b : boundary)
      width += loop_width(points, b) / static_cast<double>(boundary.size());

    region_distances(boundary[0], kk, node, adjacency, points, distance);
    if(!terminal)
      region_distances(boundary[1], kk, node, adjacency, points, other);
    // position along the region in [0, 1] and the region's length
    std::vector<double> t(region.size(), 0.);
    double length = 0.;
    bool connected = true;
    for(std::size_t x = 0; x < region.size(); ++x)
    {
      const double d = distance[static_cast<std::size_t>(region[x])];
      connected = connected && std::isfinite(d) && (terminal || std::isfinite(other[static_cast<std::size_t>(region[x])]));
      if(terminal)
        length = std::max(length, d);
    }
    if(connected && !terminal)
    {
      for(int v : boundary[1])
        length += distance[static_cast<std::size_t>(v)];
      length /= static_cast<double>(boundary[1].size());
    }
    for(std::size_t x = 0; connected && x < region.size(); ++x)
    {
      const double da = distance[static_cast<std::size_t>(region[x])];
      if(terminal)
        t[x] = length > 0. ? da / length : 0.;
      else
      {
        const double db = other[static_cast<std::size_t>(region[x])];
        t[x] = da + db > 0. ? da / (da + db) : 0.;
      }
    }
    for(int v : region)
      distance[static_cast<std::size_t>(v)] = other[static_cast<std::size_t>(v)] = infinity;
    // regular: length / (spacing width) rounded, if at least 2; terminal: floor(length / width) above
    // 2 widths (its last slice must keep enough of the limb's cap for centre_terminal_nodes())
    const double pieces = terminal ? (length > 2. * width ? std::floor(length / width) : 1.)
                                   : std::floor(length / (spacing * width) + 0.5);
    // at most 256 slices, or one per 8 vertices where that allows more (a long tube)
    const double capped = std::min(pieces, std::max(256., std::floor(static_cast<double>(region.size()) / 8.)));
    if(!connected || !(width > 0.) || !(capped >= 2.))
      continue;
    const std::size_t slices = static_cast<std::size_t>(capped);
    std::vector<std::vector<int> > slice(slices);
    for(std::size_t x = 0; x < region.size(); ++x)
      slice[std::min(slices - 1, static_cast<std::size_t>(t[x] * double(slices)))].push_back(region[x]);

    // the first slice holds boundary 0 and keeps node k; every other slice that is not empty becomes
    // a new node
    chain[k].clear();
    for(std::size_t s = 0; s < slices; ++s)
    {
      if(slice[s].empty())
        continue;
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for(int v : slice[s])
        mean += points.row(v);
      mean /= static_cast<double>(slice[s].size());
      int target = kk;
      if(s > 0)
      {
        target = skeleton.add_node(mean, std::move(slice[s]));
        ++added;
      }
      else
      {
        skeleton.regions[static_cast<std::size_t>(target)] = std::move(slice[s]);
        skeleton.positions.row(target) = mean;
      }
      chain[k].push_back(target);
    }
  }
  if(added == 0)
    return 0;

  // the edges: each chain in order, and each old edge (u, v) between the ends of u's and v's chains
  // that face each other
  const auto end_facing = [&](int u, int v) {
    const std::vector<int>& c = chain[static_cast<std::size_t>(u)];
    return adjacent[static_cast<std::size_t>(u)].size() == 2 && adjacent[static_cast<std::size_t>(u)][1] == v ? c.back() : c.front();
  };
  std::vector<std::pair<int, int> > edges;
  for(const auto& e : skeleton.edges)
  {
    const int a = end_facing(e.first, e.second), b = end_facing(e.second, e.first);
    edges.emplace_back(std::min(a, b), std::max(a, b));
  }
  for(const std::vector<int>& c : chain)
    for(std::size_t x = 1; x < c.size(); ++x)
      edges.emplace_back(std::min(c[x - 1], c[x]), std::max(c[x - 1], c[x]));
  std::sort(edges.begin(), edges.end());
  skeleton.edges = std::move(edges);
  return added;
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_REGION_SLICING_H

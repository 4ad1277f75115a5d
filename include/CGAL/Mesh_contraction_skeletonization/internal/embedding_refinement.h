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
// Finally (our addition, the paper leaves such nodes outside, Section 6 last paragraph) a node that is
// outside the input mesh is moved inside: see `move_nodes_inside()`; regular nodes and junctions climb
// the distance to the surface towards the medial axis (`centre_nodes_on_medial_axis()`); a terminal
// node goes to the centre of the ball at its limb's end (`centre_terminal_nodes()`); a terminal branch
// that stays inside the
// ball of its junction is merged into it (`merge_branches_inside_junction_balls()`); an edge that
// leaves the mesh is split at an inside point (`split_edges_leaving_the_mesh()`); and every node gets
// its local thickness r_k, the mean distance from the node to the vertices of Pi_k. (Before the nodes
// are moved inside, each chain of regular nodes is joined into one region, `join_regular_chains()`,
// and long regions are cut into slices of a set length: `slice_long_regions()`.)

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_EMBEDDING_REFINEMENT_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_EMBEDDING_REFINEMENT_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/connectivity_surgery.h>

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
/// difference is carried into the node's position. On the 16 meshes of the quality table the mean
/// centredness rose from 0.545 to 0.566 (higher on every mesh), the samples inside from 99.75% to
/// 99.80%, and on the proxy of armadillo, Loop 1, from 0.595 to 0.622. Terminals follow the paper
/// either way. With `at_boundary_loops` false, the paper's equation 9 as written.
inline void centre_nodes(Index_skeleton& skeleton, const Indexed_mesh& mesh, const Vertex_adjacency& adjacency,
                         const Positions& contracted, bool at_boundary_loops = true)
{
  const std::size_t m = skeleton.number_of_nodes();
  const std::vector<int> node = node_of_each_vertex(skeleton, mesh.number_of_vertices());
  // `adjacency`: the mesh's edges at each vertex (the mesh is closed and consistently oriented: each
  // neighbour is listed once); sorting the unique edges instead made this function take 0.63 s
  // instead of 0.12 s at 1.12M vertices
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

/// Regions of fewer input vertices than this span no volume (three points span at most a triangle).
constexpr std::size_t smallest_terminal_region = 4;

/// Spur removal (our addition; the paper keeps every edge the surgery leaves). The surgery ends when
/// no face is left, and a vertex whose faces were all collapsed into others can survive as a node of
/// degree 1 holding itself and at most a couple of neighbours. The refinement then puts that node at
/// the mean of those surface points, i.e. on the surface: a spur from a junction to the surface that
/// is no protrusion of the shape (a ball with 24 thin arms got 41 terminals; `femur.off` had 13 such
/// terminals of 19). A branch that ends in a real protrusion owns the protrusion's cap, at least a
/// few vertices around the tip (4 enclose a volume). So a terminal node whose region has fewer than
/// `smallest_terminal_region` vertices is merged into its neighbour: its vertices join the
/// neighbour's region and the neighbour keeps its position; repeated while the new terminal is as
/// small. Removing a node of degree 1 changes neither the cycles nor the components; a component of
/// two nodes is left as it is. Returns the number of nodes removed.
inline std::size_t merge_small_terminals(Index_skeleton& skeleton)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > adjacency = node_neighbors(skeleton);
  std::vector<char> alive(m, 1);
  std::size_t merges = 0;
  std::vector<int> pending;
  for(std::size_t k = 0; k < m; ++k)
    pending.push_back(static_cast<int>(k));
  while(!pending.empty())
  {
    const std::size_t k = static_cast<std::size_t>(pending.back());
    pending.pop_back();
    if(!alive[k] || adjacency[k].size() != 1 || skeleton.regions[k].size() >= smallest_terminal_region)
      continue;
    const std::size_t nb = static_cast<std::size_t>(adjacency[k][0]);
    if(adjacency[nb].size() < 2) // two nodes alone: keep the component's two ends
      continue;
    std::vector<int>& region = skeleton.regions[nb];
    region.insert(region.end(), skeleton.regions[k].begin(), skeleton.regions[k].end());
    std::sort(region.begin(), region.end());
    skeleton.regions[k].clear();
    adjacency[nb].erase(std::find(adjacency[nb].begin(), adjacency[nb].end(), static_cast<int>(k)));
    adjacency[k].clear();
    alive[k] = 0;
    ++merges;
    pending.push_back(static_cast<int>(nb)); // it may now be a small terminal itself
  }
  if(merges > 0)
    remove_dead_nodes(skeleton, alive, adjacency);
  return merges;
}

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

/// Our addition to Section 6: every chain of two or more regular nodes (degree 2) between two
/// distinct other nodes becomes one node, whose region is the union of theirs; `slice_long_regions()`
/// then cuts it again into slices of a set length.
///
/// Why: the surgery leaves a node wherever a collapse stopped, so the node density along a branch
/// follows the resolution the surgery ran at: the direct solve of armadillo, Loop 1 (104k vertices)
/// had 326 nodes, its 20000-vertex proxy 153, and CGAL's armadillo (26k) 179. Centredness follows the
/// density (a short slice of a tube is closer to all its vertices), so the fast path and the direct
/// solve gave different skeletons of the same shape. Joined and re-cut, a branch gets a node every
/// `spacing` local widths whatever the resolution.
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
      int previous = k, current = adjacent[start][static_cast<std::size_t>(s)];
      while(regular(current) && current != k)
      {
        visited[static_cast<std::size_t>(current)] = 1;
        side[static_cast<std::size_t>(s)].push_back(current);
        const std::vector<int>& a = adjacent[static_cast<std::size_t>(current)];
        const int next = a[0] == previous ? a[1] : a[0];
        previous = current;
        current = next;
      }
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
/// CGAL's elephant lost half a leg this way, 11% of the diagonal). A regular node whose region spans a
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
/// length / (spacing w) rounded, and only if that is 2 or more. A terminal
/// region longer than 2 w is cut into floor(length / w) slices: slices of 0.75 w left a fingertip of
/// `man.off` with an 8-vertex terminal outside the mesh, and the thickness-aware proxy of `man.off`
/// kept fewer of the direct solve's terminals. Spacing 0.75 is the default: with terminals sliced at
/// the same spacing, 0.5 gave 0.005 more centredness per vertex on the 16 meshes of the quality table
/// but more change under noise (5.5% of the diagonal on average against 5.0%), and 1 gave 0.009 less.
/// Either way a region gets at most 256 slices, or one per 8 of its vertices where that allows more:
/// a vessel 400 radii long gets its nodes every `spacing` radii like a short limb (the fixed cap of
/// 256, before, spaced a long helical tube's nodes by its length instead of its radius), while a
/// coarse mesh's regions are cut as before (one slice per 8 vertices at most there changed 6 of the
/// 16 meshes of the quality table, not measured further). A region that is not connected, lacks a boundary,
/// or has fewer than 8 vertices is left alone, and so are junctions. Every vertex stays in exactly one
/// node; the first slice keeps the node's index. Scale-free, and deterministic in the canonical vertex
/// order. Returns the number of nodes added.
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

/// Moves every node that `oracle` reports outside the input surface (or on it) to a point inside and
/// returns how many were moved. Candidates: the middle of the inward chord at the surface point
/// closest to the node; the middles of the inward chords at the region's vertices (the 64 nearest);
/// the mean of the region's vertices; the node's contracted position. The inside candidate nearest to
/// the node wins: a chord from the tip of a long limb runs along the limb, and its middle can be far
/// from the tip (a capsule's pole terminal landed at its centre before this rule), while the
/// contracted position of such a terminal is just inside the tip. `Oracle` provides `is_inside(p)`,
/// `inside_point_near(p, q)` and `inside_point_from_vertex(v, q)` (Inside_oracle.h).
template <class Oracle>
std::size_t move_nodes_inside(Index_skeleton& skeleton, const Oracle& oracle, const Positions& points)
{
  std::size_t moved = 0;
  for(Eigen::Index k = 0; k < skeleton.positions.rows(); ++k)
  {
    const Eigen::RowVector3d p = skeleton.positions.row(k);
    if(oracle.is_inside(p))
      continue;
    const std::vector<int>& region = skeleton.regions[static_cast<std::size_t>(k)];
    bool found = false;
    Eigen::RowVector3d best;
    double best_distance = 0.;
    const auto consider = [&](const Eigen::RowVector3d& q) {
      const double d = (q - p).squaredNorm();
      if((!found || d < best_distance) && oracle.is_inside(q))
      {
        found = true;
        best = q;
        best_distance = d;
      }
    };
    Eigen::RowVector3d q;
    if(oracle.inside_point_near(p, q))
      consider(q);
    std::vector<std::pair<double, int> > by_distance;
    for(int v : region)
      by_distance.emplace_back((points.row(v) - p).squaredNorm(), v);
    std::sort(by_distance.begin(), by_distance.end());
    for(std::size_t c = 0; c < by_distance.size() && c < 64; ++c)
      if(oracle.inside_point_from_vertex(by_distance[c].second, q))
        consider(q);
    if(!region.empty())
    {
      q = Eigen::RowVector3d::Zero();
      for(int v : region)
        q += points.row(v);
      consider(q / static_cast<double>(region.size()));
    }
    if(skeleton.anchors.rows() > k)
      consider(skeleton.anchors.row(k));
    if(found)
    {
      skeleton.positions.row(k) = best;
      ++moved;
    }
  }
  return moved;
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

/// Our addition to Section 6: every regular node and junction inside the mesh climbs the distance
/// to the surface d towards the medial axis of its cross-section.
///
/// Why: equation (9) puts a node where its boundary loops' displacements cancel, which is the centre
/// of the shape only where the contraction moved the loops evenly. Where it did not (asymmetric cross
/// sections, a part that the contraction flattened, the coarse regions of a proxy, boundary loops that
/// are rings on a broad back) the node stays off centre. The centre of a cross-section is where d is
/// largest, so the node follows d uphill.
///
/// How: gradient steps q <- q + h g, with g the direction from the surface point closest to q to q
/// (the gradient of d), restricted so that a node does not slide along its branch:
///  - a regular node moves in the plane orthogonal to the chord between its two neighbours;
///  - a junction (or an isolated node) moves freely but climbs d(q) - |q - p0| / 2, p0 its starting
///    point: it goes towards the centre of the largest ball at the junction (d grows as fast as q
///    moves) but not along a body that widens slowly (d grows at less than half that speed).
/// A step is kept if the objective grows; h starts at d(p0) / 2, doubles after a kept step (at most
/// 0.9 d(q)) and halves after a refused one. Since h <= 0.9 d(q), every step stays in the empty ball
/// of radius d(q) around q, so a node that starts inside stays inside. A node moves at most its local thickness r_k
/// (measured at p0) and stops after 40 distance queries or once h < 1e-3 d(q). Regions and edges are
/// unchanged; the steps use the positions before the call, so the order of the nodes does not matter.
///
/// Terminal nodes are left to `centre_terminal_nodes()`, which moves them along their edge: the only
/// plane a terminal could be held to is orthogonal to its one edge, whose direction is arbitrary at a
/// nub of the surgery, and measured on CGAL's meshes moving terminals too kept such nubs out of their
/// junction's ball (homer's mouth) and raised the mean centredness per vertex by only 0.002 (user
/// manual, "Medial centring"). `Oracle` provides `is_inside(p)` and `closest_surface_point(p, c)`
/// (Inside_oracle.h). Returns the number of nodes moved.
template <class Oracle>
std::size_t centre_nodes_on_medial_axis(Index_skeleton& skeleton, const Oracle& oracle, const Positions& points)
{
  const int max_queries = 40;
  const double junction_slope = 0.5;
  const std::vector<std::vector<int> > adjacent = node_neighbors(skeleton);
  // the neighbours' positions before any node moves, so that the result does not depend on the order
  const Positions start = skeleton.positions;
  std::size_t moved = 0;
  for(std::size_t k = 0; k < adjacent.size(); ++k)
  {
    const Eigen::Index row = static_cast<Eigen::Index>(k);
    const Eigen::RowVector3d p0 = start.row(row);
    if(adjacent[k].size() == 1)
      continue;
    const bool constrained = adjacent[k].size() == 2;
    Eigen::RowVector3d axis = Eigen::RowVector3d::Zero(); // the direction a regular node may not move in
    if(constrained)
    {
      axis = start.row(adjacent[k][1]) - start.row(adjacent[k][0]);
      if(!(axis.norm() > 0.))
        continue;
      axis.normalize();
    }
    const double slope = constrained ? 0. : junction_slope;
    const double cap = node_thickness(skeleton, k, points);
    Eigen::RowVector3d c;
    if(!(cap > 0.) || !oracle.closest_surface_point(p0, c) || !oracle.is_inside(p0))
      continue;
    Eigen::RowVector3d q = p0;
    double d = (q - c).norm();
    double objective = d;
    double h = 0.5 * d;
    for(int query = 0; query < max_queries && d > 0. && h >= 1e-3 * d; ++query)
    {
      Eigen::RowVector3d g = (q - c) / d;
      if(constrained)
        g -= g.dot(axis) * axis;
      else if((q - p0).norm() > 0.)
        g -= slope * (q - p0).normalized();
      if(!(g.norm() > 1e-6))
        break;
      const Eigen::RowVector3d trial = q + h * g.normalized();
      Eigen::RowVector3d trial_closest;
      if((trial - p0).norm() > cap || !oracle.closest_surface_point(trial, trial_closest))
      {
        h *= 0.5;
        continue;
      }
      const double trial_d = (trial - trial_closest).norm();
      const double trial_objective = trial_d - slope * (trial - p0).norm();
      if(trial_objective > objective)
      {
        q = trial;
        c = trial_closest;
        d = trial_d;
        objective = trial_objective;
        h = std::min(2. * h, 0.9 * d);
      }
      else
        h *= 0.5;
    }
    if(q != p0)
    {
      skeleton.positions.row(row) = q;
      ++moved;
    }
  }
  return moved;
}

/// Our addition to Section 6: a terminal node goes to the centre of the largest ball inside the shape
/// that touches the limb's end.
///
/// Why: the paper puts a terminal at the mean of its region (so do the slices of
/// `slice_long_regions()`). At a flat end (an elephant's sole) that mean lies on the surface, and at a
/// rounded end between the cap's centre and its tip, so the end node was the least centred of its
/// branch. On the proxy of a large mesh the end regions are larger (about 11% of the vertices of
/// elephant, Loop 2, against 1% with the direct solve), and their off-centre nodes were most of the
/// proxy's loss of centredness there.
///
/// How: from the node p towards its neighbour a, the distance to the surface d(q) grows as fast as q
/// moves (slope 1) until the ball at q touches the limb's sides, and then stops growing: at a flat end
/// that point is one limb radius in, at a round end it is the cap's centre, where the medial axis of
/// such a shape ends. The node moves to the point q = p + s (a - p) / |a - p| that maximises
/// d(q) - s / 2 over 33 evenly spaced s in [0, reach] (the first maximum), if q is inside. The slope
/// 1/2 leaves ends that widen slowly where they are (a cone of half-angle below 30 degrees: d grows
/// at less than half the speed of the move). reach = min(3/4 |a - p|, w), w the width of the region's
/// boundary loop (`loop_width()` of its vertices that have a mesh edge into another region: the limb's
/// radius where the end region begins): a short end off a thick part (a nose on a head) goes no
/// deeper than its own radius instead of into the head, and the node stays apart from its neighbour.
/// The regions are unchanged. `Oracle` provides `is_inside(p)` and `distance_to_surface(p)`
/// (Inside_oracle.h). Returns the number of nodes moved.
template <class Oracle>
std::size_t centre_terminal_nodes(Index_skeleton& skeleton, const Indexed_mesh& mesh,
                                  const Vertex_adjacency& adjacency, const Oracle& oracle)
{
  const int steps = 32;
  const double slope = 0.5;
  const std::vector<std::vector<int> > adjacent = node_neighbors(skeleton);
  const std::vector<int> node = node_of_each_vertex(skeleton, mesh.number_of_vertices());
  std::size_t moved = 0;
  for(std::size_t k = 0; k < adjacent.size(); ++k)
  {
    if(adjacent[k].size() != 1)
      continue;
    const std::vector<int> boundary = region_boundary(skeleton.regions[k], static_cast<int>(k), -1, node, adjacency);
    if(boundary.empty())
      continue;
    const Eigen::RowVector3d p = skeleton.positions.row(static_cast<Eigen::Index>(k));
    const Eigen::RowVector3d a = skeleton.positions.row(adjacent[k][0]);
    const double length = (a - p).norm();
    const double reach = std::min(0.75 * length, loop_width(mesh.points, boundary));
    if(!(reach > 0.))
      continue;
    const Eigen::RowVector3d direction = (a - p) / length;
    double best = oracle.distance_to_surface(p);
    int best_step = 0;
    for(int i = 1; i <= steps; ++i)
    {
      const double s = reach * double(i) / steps;
      const double score = oracle.distance_to_surface(p + s * direction) - slope * s;
      if(score > best)
      {
        best = score;
        best_step = i;
      }
    }
    const Eigen::RowVector3d q = p + (reach * double(best_step) / steps) * direction;
    if(best_step == 0 || !oracle.is_inside(q))
      continue;
    skeleton.positions.row(static_cast<Eigen::Index>(k)) = q;
    ++moved;
  }
  return moved;
}

/// Our addition, after `centre_terminal_nodes()`: a terminal branch (the path from a node of degree 1
/// to the first node of degree 3 or more) whose nodes all lie inside the largest ball centred at that
/// junction that fits in the shape, i.e. closer to the junction than the junction is to the surface,
/// is merged into the junction: its vertices join the junction's region, the junction keeps its
/// position.
///
/// Why: a protrusion of the shape leaves that ball, by definition: a limb, a finger or a horn reaches
/// past the surface around its junction. A branch that stays inside is a nub of the surgery (a node
/// that ended next to a junction with a few faces' worth of vertices) moved by the refinement; the
/// vertex count of `merge_small_terminals()` misses nubs of 4 or more vertices, whose number grows
/// with the mesh's resolution. On a ball with 24 thin arms the two nubs that rule left (6 and 8
/// vertices, 0.2 and 0.3 arm radii long) go, leaving one terminal per arm; on `homer.off` a 29-vertex
/// nub at the mouth, inside the head's ball. The test uses the shape's own length (the ball's radius),
/// so it means the same at every resolution and scale.
///
/// Branches are taken shortest first (by reach over the ball's radius); a junction always keeps two
/// edges or more (after a merge the next branch through it reaches on to a farther junction), so no
/// terminal disappears without its limb and neither the cycles nor the components change. A junction
/// outside the mesh (none after `move_nodes_inside()`, unless no inside point was found) merges
/// nothing. `Oracle` provides `is_inside(p)` and `distance_to_surface(p)` (Inside_oracle.h). Returns
/// the number of branches merged and adds the number of nodes they had to `nodes_removed`.
template <class Oracle>
std::size_t merge_branches_inside_junction_balls(Index_skeleton& skeleton, const Oracle& oracle,
                                                 std::size_t& nodes_removed)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > adjacency = node_neighbors(skeleton);
  std::vector<char> alive(m, 1);
  std::vector<double> ball(m, -1.); // the junction's distance to the surface, 0 if outside; computed once
  const auto ball_radius = [&](std::size_t j) {
    if(ball[j] < 0.)
    {
      const Eigen::RowVector3d p = skeleton.positions.row(static_cast<Eigen::Index>(j));
      ball[j] = oracle.is_inside(p) ? oracle.distance_to_surface(p) : 0.;
    }
    return ball[j];
  };
  struct Branch
  {
    double ratio;          // reach / ball radius
    std::vector<int> path; // tip first, junction last
    bool operator<(const Branch& other) const
    {
      return ratio != other.ratio ? ratio < other.ratio : path.front() < other.path.front();
    }
  };

  std::size_t merged = 0;
  for(bool changed = true; changed;)
  {
    changed = false;
    std::vector<Branch> candidates;
    for(std::size_t t = 0; t < m; ++t)
    {
      if(!alive[t] || adjacency[t].size() != 1)
        continue;
      std::vector<int> path(1, static_cast<int>(t));
      int previous = static_cast<int>(t), current = adjacency[t][0];
      while(adjacency[static_cast<std::size_t>(current)].size() == 2)
      {
        path.push_back(current);
        const std::vector<int>& a = adjacency[static_cast<std::size_t>(current)];
        const int next = a[0] != previous ? a[0] : a[1];
        previous = current;
        current = next;
      }
      const std::size_t j = static_cast<std::size_t>(current);
      if(adjacency[j].size() < 3) // a path between two terminals: no junction
        continue;
      const double radius = ball_radius(j);
      if(!(radius > 0.))
        continue;
      const Eigen::RowVector3d pj = skeleton.positions.row(current);
      double reach = 0.;
      for(int k : path)
        reach = std::max(reach, (skeleton.positions.row(k) - pj).norm());
      if(reach < radius)
      {
        path.push_back(current);
        candidates.push_back(Branch{reach / radius, std::move(path)});
      }
    }
    std::sort(candidates.begin(), candidates.end());
    for(const Branch& branch : candidates)
    {
      const std::size_t j = static_cast<std::size_t>(branch.path.back());
      if(adjacency[j].size() < 3) // an earlier merge left it two edges: its branches reach farther now
        continue;
      std::vector<int>& region = skeleton.regions[j];
      for(std::size_t i = 0; i + 1 < branch.path.size(); ++i)
      {
        const std::size_t k = static_cast<std::size_t>(branch.path[i]);
        region.insert(region.end(), skeleton.regions[k].begin(), skeleton.regions[k].end());
        skeleton.regions[k].clear();
        adjacency[k].clear();
        alive[k] = 0;
        ++nodes_removed;
      }
      std::sort(region.begin(), region.end());
      const int last = branch.path[branch.path.size() - 2];
      adjacency[j].erase(std::find(adjacency[j].begin(), adjacency[j].end(), last));
      ++merged;
      changed = true;
    }
  }
  if(merged > 0)
    remove_dead_nodes(skeleton, alive, adjacency);
  return merged;
}

/// Distance from `q` to the segment [a, b].
inline double distance_to_segment(const Eigen::RowVector3d& q, const Eigen::RowVector3d& a, const Eigen::RowVector3d& b)
{
  const Eigen::RowVector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0. ? std::min(1., std::max(0., (q - a).dot(ab) / length2)) : 0.;
  return (q - (a + t * ab)).norm();
}

/// Our addition, like `move_nodes_inside()`: two inside nodes can still be joined by an edge that
/// leaves the shape, where a thin part bends between sparse nodes (femur.off: 5% of the edge samples
/// were outside). Such an edge (a, b) is split at an inside point: the middle of the inward chord at
/// the surface point closest to the middle of the edge's outside stretch (or, if that is not inside,
/// to the stretch's first or last outside sample). The new node takes the
/// vertices of Pi_a and Pi_b that are closer to it than to their own node (a region never gives away
/// all its vertices; if none is closer, the one nearest to the new node), so every input vertex stays
/// in exactly one node; the two new edges are checked again, breadth first, up to 16 splits per edge of the input skeleton. The topology is unchanged (an edge becomes
/// a path). Edges are tested at 32 interior points, unless the edge does not meet the surface (then one
/// point tells). An edge whose outside stretch reaches at most 5% of the smaller thickness of its
/// ends (mean distance to the region's vertices) and at most 10% of the smaller distance from its
/// ends to the surface is only grazing the surface and is left alone (see the comment in the code).
/// `Oracle` provides `is_inside(p)`, `distance_to_surface(p)`,
/// `segment_meets_surface(a, b)` and `inside_point_near(p, q)` (Inside_oracle.h). Returns the number
/// of splits.
template <class Oracle>
std::size_t split_edges_leaving_the_mesh(Index_skeleton& skeleton, const Oracle& oracle, const Positions& points)
{
  const int samples = 32;
  const std::size_t splits_per_edge = 16;
  const double exit_tolerance = 0.05;      // of the ends' thickness (mean distance to their region)
  const double inscribed_tolerance = 0.1;  // of the ends' distance to the surface
  // mean distance from node k to its region's vertices: the local thickness
  const auto thickness = [&](int k) { return node_thickness(skeleton, static_cast<std::size_t>(k), points); };
  std::vector<std::pair<std::pair<int, int>, int> > work;
  for(std::size_t k = 0; k < skeleton.edges.size(); ++k)
    work.emplace_back(skeleton.edges[k], static_cast<int>(k));
  // splits left to each edge of the input skeleton, shared by the edges it is split into
  std::vector<std::size_t> splits_left(skeleton.edges.size(), splits_per_edge);
  std::vector<std::pair<int, int> > kept;
  std::size_t splits = 0;
  for(std::size_t w = 0; w < work.size(); ++w)
  {
    const std::pair<int, int> e = work[w].first;
    const int origin = work[w].second;
    const Eigen::RowVector3d pa = skeleton.positions.row(e.first), pb = skeleton.positions.row(e.second);
    int first = -1, last = -1;
    double deepest = 0.;
    // an edge that does not meet the surface lies on one side of it, and one sample tells which:
    // one segment query instead of `samples` inside tests (two thirds of the edges at 1.12M
    // vertices: 0.68 s -> 0.42 s)
    const bool one_side = !oracle.segment_meets_surface(pa, pb);
    if(one_side && oracle.is_inside(pa + (pb - pa) * (double(samples / 2) / (samples + 1))))
    {
      kept.push_back(e);
      continue;
    }
    for(int s = 1; s <= samples && splits_left[static_cast<std::size_t>(origin)] > 0; ++s)
    {
      const Eigen::RowVector3d x = pa + (pb - pa) * (double(s) / (samples + 1));
      if(!oracle.is_inside(x))
      {
        if(first < 0)
          first = s;
        last = s;
        deepest = std::max(deepest, oracle.distance_to_surface(x));
      }
    }
    // an edge that only grazes the surface is left alone: whether it does is decided by rounding
    // (a rotated copy of the mesh would split it differently), and it hardly leaves the shape
    double reach = 0.; // how far from the edge its split point may lie (below)
    if(first >= 0)
    {
      const double thickness_a = thickness(e.first), thickness_b = thickness(e.second);
      // Grazing is measured against both sizes of the part: in a round tube the thickness and the
      // distance to the surface agree, in a flat part the region's vertices lie far off to the sides
      // while the surface is close. CGAL's rotor.off (a flat ring with three lobes): edges across a
      // lobe left the mesh by 0.008-0.014, under 5% of their ends' thickness (0.28-0.37) but 40-80%
      // of their distance to the surface (0.017-0.019); 94% of the samples were inside, 100% now.
      // 10% and not 5% of the distance: at 5% an edge of hand.off (0.0061 out, 0.0084 allowed by the
      // thickness) sat on the bound, and single-precision coordinates moved its skeleton by 6% of
      // the diagonal.
      // (the distance queries only where the thickness bound calls it grazing)
      const bool grazing = deepest <= exit_tolerance * std::min(thickness_a, thickness_b)
                        && deepest <= inscribed_tolerance * std::min(oracle.distance_to_surface(pa), oracle.distance_to_surface(pb));
      if(grazing)
        first = -1;
      else
        reach = deepest + 2. * std::max(thickness_a, thickness_b);
    }
    // the split point: the middle of an inward chord at the surface point closest to the middle of
    // the outside stretch, or else to its first or last sample, or else to its other samples from
    // the middle outwards. It must lie near the edge: an inward chord can run along a limb, and its
    // middle far from both ends made a node with a bogus region (armadillo_loop1 on the proxy: a
    // node 27 units from an edge of length 8 between nodes of thickness 3, given one vertex,
    // thickness 26). Near: within deepest + 2 x the larger thickness of the ends (the chord's
    // middle lies within about one thickness of the surface point).
    Eigen::RowVector3d q;
    bool found = false;
    std::vector<double> candidates;
    if(first >= 0)
    {
      const double middle = 0.5 * (first + last);
      for(int s = first + 1; s < last; ++s)
        if(double(s) != middle) // tried first, below
          candidates.push_back(double(s));
      std::stable_sort(candidates.begin(), candidates.end(),
                       [middle](double a, double b) { return std::abs(a - middle) < std::abs(b - middle); });
      candidates.insert(candidates.begin(), {middle, double(first), double(last)});
    }
    for(const double s : candidates)
      if(oracle.inside_point_near(pa + (pb - pa) * (s / (samples + 1)), q) && distance_to_segment(q, pa, pb) <= reach
         && oracle.is_inside(q))
      {
        found = true;
        break;
      }
    if(!found)
    {
      kept.push_back(e);
      continue;
    }
    std::vector<int> taken;
    for(const int end : {e.first, e.second})
    {
      std::vector<int>& region = skeleton.regions[static_cast<std::size_t>(end)];
      const Eigen::RowVector3d p = skeleton.positions.row(end);
      std::vector<int> keep, take;
      for(int v : region)
        ((points.row(v) - q).squaredNorm() < (points.row(v) - p).squaredNorm() ? take : keep).push_back(v);
      if(keep.empty())
        continue;
      region = std::move(keep);
      taken.insert(taken.end(), take.begin(), take.end());
    }
    if(taken.empty())
    {
      // no vertex is closer to q than to its node: the new node takes the one nearest to q
      int best_end = -1;
      std::size_t best_index = 0;
      double best = 0.;
      for(const int end : {e.first, e.second})
      {
        const std::vector<int>& region = skeleton.regions[static_cast<std::size_t>(end)];
        for(std::size_t x = 0; x < region.size() && region.size() > 1; ++x)
        {
          const double d = (points.row(region[x]) - q).squaredNorm();
          if(best_end < 0 || d < best)
          {
            best_end = end;
            best_index = x;
            best = d;
          }
        }
      }
      if(best_end < 0)
      {
        kept.push_back(e);
        continue;
      }
      std::vector<int>& region = skeleton.regions[static_cast<std::size_t>(best_end)];
      taken.push_back(region[best_index]);
      region.erase(region.begin() + static_cast<std::ptrdiff_t>(best_index));
    }
    std::sort(taken.begin(), taken.end());
    const int c = skeleton.add_node(q, std::move(taken));
    --splits_left[static_cast<std::size_t>(origin)];
    work.emplace_back(std::make_pair(e.first, c), origin);
    work.emplace_back(std::make_pair(e.second, c), origin);
    ++splits;
  }
  std::sort(kept.begin(), kept.end());
  skeleton.edges = std::move(kept);
  return splits;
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

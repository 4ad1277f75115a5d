// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === The skeleton's structure: branches, volume hierarchy and pruning, root, bone skeleton
//
// Au et al. 2008, Section 7 ("a hierarchy can be constructed by iteratively removing the terminal
// branch with the smallest volume"), Section 8.1 (a branch is the chain of regular nodes between two
// junctions or a junction and a terminal; its volume is sum_{i in branch} r_i^3) and Section 8.2 (the
// root is the node whose region has the largest approximate volume, each vertex's volume being its
// contraction path length times its local area; bone skeletons by removing the nodes with two
// neighbours whose bending angle is below 20 degrees).
//
// Everything here is a free function over a skeleton graph: a
// `boost::adjacency_list<vecS, vecS, undirectedS, Node>` whose Node has `point`, `vertices` and
// `radius`, i.e. `Mesh_contraction_skeletonization<Mesh>::Skeleton`. Node indices are the graph's
// vertex indices (0 .. n-1).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_SKELETON_STRUCTURE_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_SKELETON_STRUCTURE_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {

namespace Mesh_contraction_internal {

// --- A multigraph of node indices with edge ids, so that chains can be walked edge by edge and
// edges and nodes removed without renumbering (the pruning works on it).
struct Chain_graph
{
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<char> edge_alive;
  std::vector<std::vector<std::size_t> > incident; // edge ids per node
  std::vector<char> node_alive;

  std::size_t other(std::size_t e, std::size_t n) const { return edges[e].first == n ? edges[e].second : edges[e].first; }

  std::size_t degree(std::size_t n) const
  {
    std::size_t d = 0;
    for(std::size_t e : incident[n])
      d += edge_alive[e] ? 1 : 0;
    return d;
  }
};

template <class Graph>
Chain_graph chain_graph(const Graph& g)
{
  Chain_graph c;
  const std::size_t n = boost::num_vertices(g);
  c.incident.resize(n);
  c.node_alive.assign(n, 1);
  for(auto e : CGAL::make_range(boost::edges(g)))
  {
    const std::size_t a = static_cast<std::size_t>(boost::source(e, g)), b = static_cast<std::size_t>(boost::target(e, g));
    if(a == b)
      continue; // self-loops: not in a skeleton (precondition)
    c.incident[a].push_back(c.edges.size());
    c.incident[b].push_back(c.edges.size());
    c.edges.emplace_back(a, b);
  }
  c.edge_alive.assign(c.edges.size(), 1);
  return c;
}

struct Chain
{
  std::vector<std::size_t> nodes;
  std::vector<std::size_t> edges;
  bool is_cycle = false;
};

// Maximal chains of the alive part of `g` between nodes of degree != 2; an isolated node is a chain
// of one node; a closed chain (a cycle without junction, or a loop from a junction back to itself)
// starts and ends at the same node. Order: by the smallest end (junctions and terminals in index
// order, their edges in incidence order), then the cycles without junction by their smallest node.
inline std::vector<Chain> chains(const Chain_graph& g)
{
  const std::size_t n = g.incident.size();
  std::vector<std::size_t> degree(n, 0);
  for(std::size_t k = 0; k < n; ++k)
    if(g.node_alive[k])
      degree[k] = g.degree(k);
  std::vector<char> used(g.edges.size(), 0);
  std::vector<Chain> result;
  const auto walk = [&](std::size_t start, std::size_t first_edge) {
    Chain c;
    c.nodes.push_back(start);
    std::size_t e = first_edge, cur = start;
    for(;;)
    {
      used[e] = 1;
      c.edges.push_back(e);
      cur = g.other(e, cur);
      c.nodes.push_back(cur);
      if(degree[cur] != 2 || cur == start)
        break;
      std::size_t next = e;
      for(std::size_t f : g.incident[cur])
        if(g.edge_alive[f] && f != e)
          next = f;
      e = next;
    }
    c.is_cycle = (c.nodes.front() == c.nodes.back());
    return c;
  };
  for(std::size_t k = 0; k < n; ++k)
  {
    if(!g.node_alive[k] || degree[k] == 2)
      continue;
    if(degree[k] == 0)
    {
      Chain c;
      c.nodes.push_back(k);
      result.push_back(c);
      continue;
    }
    for(std::size_t e : g.incident[k])
      if(g.edge_alive[e] && !used[e])
        result.push_back(walk(k, e));
  }
  for(std::size_t k = 0; k < n; ++k) // what is left: cycles of degree-2 nodes only
    if(g.node_alive[k] && degree[k] == 2)
      for(std::size_t e : g.incident[k])
        if(g.edge_alive[e] && !used[e])
          result.push_back(walk(k, e));
  return result;
}

// Whether the chain owns its end `n`: a terminal, an isolated node or a node of a cycle without
// junction (degree 2), not a junction.
inline bool owns_end(const std::vector<std::size_t>& degree, std::size_t n) { return degree[n] <= 2; }

template <class Point>
std::array<double, 3> coordinates(const Point& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

inline double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

template <class F, class V>
double vertex_volume_of(const F& f, const V& v)
{
  return f(v);
}

template <class K, class T, class C, class A, class V>
double vertex_volume_of(const std::map<K, T, C, A>& m, const V& v)
{
  const auto it = m.find(v);
  return it == m.end() ? 0. : double(it->second);
}

} // namespace Mesh_contraction_internal

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// One branch of a skeleton (paper, Section 8.1): a maximal chain of nodes of degree 2 between two
/// nodes of degree other than 2 (junctions, of degree 3 or more, and terminals, of degree 1), a cycle
/// of degree-2 nodes, or an isolated node.
struct Skeleton_branch
{
  /// Node indices in order along the branch, both ends included. For a cycle the first node is
  /// repeated at the end, so that consecutive nodes are always the branch's edges.
  std::vector<std::size_t> nodes;
  /// Whether the branch is closed: a cycle without junction (its first node is its smallest index),
  /// or a loop that leaves a junction and comes back to it.
  bool is_cycle = false;
  /// Sum of the lengths of the branch's edges (same unit as the points).
  double length = 0.;
  /// Sum of \f$ r_i^3 \f$ (`radius` cubed) over the branch's own nodes: its interior nodes and the
  /// ends that are terminals (or the isolated node; all nodes of a cycle without junction). A
  /// junction belongs to no branch, so that the volumes of the branches and of the junctions add up
  /// to the skeleton's total volume. The paper's measure of a branch (Section 8.1), used to order
  /// the pruning: it needs only the skeleton, and is the same for a user who has only the graph.
  /// In the input's unit cubed, so infinite for radii above about 1e102 (`prune_skeleton()` works
  /// in a unit of its own and is not affected).
  double volume = 0.;
  /// Number of input vertices in the regions of the branch's own nodes (as for `volume`).
  std::size_t vertex_count = 0;
  /// The contraction-path volume of Section 8.2 (the sum of the vertex volumes over the regions of
  /// the branch's own nodes), when `skeleton_branches()` is given vertex volumes (such as
  /// `contraction_path_volumes()`), else 0. It measures the branch's part of the shape better than
  /// `volume` where nodes are sparse, but it needs the mesh and the contraction: the root uses it,
  /// the hierarchy and the pruning use `volume`, as the paper does.
  double path_volume = 0.;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The branches of `skeleton` (see `Skeleton_branch`). Every edge is in exactly one branch; every
/// node of degree 2 is inside exactly one branch; a junction is an end of three or more.
/// Order: branches that start at a node of degree other than 2, by that node's index, then the
/// cycles without junction, by their smallest node.
///
/// \tparam Skeleton a `boost::adjacency_list<vecS, vecS, undirectedS, Node>` whose `Node` has `point`
///         (x(), y(), z() convertible with `CGAL::to_double()`), `vertices` (a `std::vector`) and
///         `radius` (`double`): `Mesh_contraction_skeletonization::Skeleton`.
/// \tparam VertexVolume as for `skeleton_root()`: the volume of each input vertex, summed into
///         `Skeleton_branch::path_volume`.
/// \pre `skeleton` has no self-loop (those are ignored).
template <class Skeleton, class VertexVolume>
std::vector<Skeleton_branch> skeleton_branches(const Skeleton& skeleton, const VertexVolume& vertex_volume)
{
  namespace I = Mesh_contraction_internal;
  const I::Chain_graph g = I::chain_graph(skeleton);
  std::vector<std::size_t> degree(g.incident.size());
  for(std::size_t k = 0; k < degree.size(); ++k)
    degree[k] = g.degree(k);
  std::vector<Skeleton_branch> result;
  for(const I::Chain& c : I::chains(g))
  {
    Skeleton_branch b;
    b.nodes = c.nodes;
    b.is_cycle = c.is_cycle;
    for(std::size_t i = 0; i + 1 < c.nodes.size(); ++i)
      b.length += I::distance(I::coordinates(skeleton[c.nodes[i]].point), I::coordinates(skeleton[c.nodes[i + 1]].point));
    const std::size_t own_count = c.is_cycle ? c.nodes.size() - 1 : c.nodes.size();
    for(std::size_t i = 0; i < own_count; ++i)
    {
      const std::size_t k = c.nodes[i];
      const bool end = (i == 0 || i + 1 == c.nodes.size());
      if(end && !I::owns_end(degree, k))
        continue;
      const double r = skeleton[k].radius;
      b.volume += r * r * r;
      b.vertex_count += skeleton[k].vertices.size();
      for(const auto& x : skeleton[k].vertices)
        b.path_volume += I::vertex_volume_of(vertex_volume, x);
    }
    result.push_back(std::move(b));
  }
  return result;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Same as above without vertex volumes (`Skeleton_branch::path_volume` is 0).
template <class Skeleton>
std::vector<Skeleton_branch> skeleton_branches(const Skeleton& skeleton)
{
  return skeleton_branches(skeleton, [](const auto&) { return 0.; });
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// How much `prune_skeleton()` removes. The pruning goes on, smallest terminal branch first, while
/// the smallest terminal branch's volume is below `volume_fraction` times the skeleton's total volume
/// *or* more than `max_branches` branches are left. The defaults remove nothing.
/// `volume_fraction = 0` with `max_branches = 1` removes every removable branch, so that the removal
/// order is the whole hierarchy of Section 7.
struct Skeleton_pruning_level
{
  /// Fraction of the total volume (sum of \f$ r^3 \f$ over all nodes, before pruning) below which a
  /// terminal branch is removed; in [0, 1). 0: no branch is removed for its volume.
  double volume_fraction = 0.;
  /// Largest number of branches to keep (while a terminal branch can be removed);
  /// default: no limit.
  std::size_t max_branches = (std::numeric_limits<std::size_t>::max)();
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The pruning level that removes what is noise and keeps the limbs: terminal branches whose volume
/// is below 0.005% of the skeleton's total volume (`Skeleton_pruning_level::volume_fraction =
/// 5e-5`, no branch limit). On \cgal's 16 quality meshes it removes 11 spurs of 1 to 3 nodes; the
/// thinnest limbs (a dinosaur's fingers) are at 1e-4 and a camel's tail at 1e-3, so no larger
/// level is safe. How it was chosen: the manual's section on pruning and the "Structure" section of
/// the benchmark report (RESULTS.md).
inline Skeleton_pruning_level default_skeleton_pruning_level()
{
  Skeleton_pruning_level level;
  level.volume_fraction = 5e-5;
  return level;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// One branch removed by `prune_skeleton()`, with indices of the skeleton *before* pruning.
struct Skeleton_removed_branch
{
  /// The branch's nodes, from its terminal to the junction it hung from (included, last).
  std::vector<std::size_t> nodes;
  /// The junction that received the branch's input vertices.
  std::size_t junction = 0;
  /// The branch's volume when it was removed (`Skeleton_branch::volume`).
  double volume = 0.;
  /// Its length (`Skeleton_branch::length`).
  double length = 0.;
  /// Number of input vertices moved to the junction.
  std::size_t vertex_count = 0;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// What `prune_skeleton()` did.
struct Skeleton_pruning_result
{
  /// The removed branches in the order of removal (smallest first at each step): the volume
  /// hierarchy of Section 7. Their volumes never decrease along the list.
  std::vector<Skeleton_removed_branch> removed;
  /// The skeleton's total volume before pruning (sum of \f$ r^3 \f$ over all nodes).
  double total_volume = 0.;
  /// For each node of the skeleton before pruning, its index after, or
  /// `std::numeric_limits<std::size_t>::max()` if it was removed.
  std::vector<std::size_t> new_index;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Prunes `skeleton` in place by the volume hierarchy of Section 7: repeatedly removes the terminal
/// branch (one end a terminal, the other a junction) of smallest volume (ties: the first in the
/// order of `skeleton_branches()`) while `level` asks for it (see `Skeleton_pruning_level`), then
/// recomputes the branches (a junction left with two neighbours joins its two chains into one branch).
///
/// The removed branch's nodes (all but its junction) go, and their input vertices are appended to the
/// junction's `vertices`, so that every input vertex stays in exactly one node. The junction keeps
/// its `point` and its `radius` (the radius cannot be recomputed without the input positions, and the
/// branch was small). A branch on a cycle is never removed (only terminal branches are), so the
/// number of independent cycles does not change, and neither does the number of components: a
/// component keeps at least one branch (a path stays a path).
///
/// The surviving nodes keep their relative order and are renumbered 0 .. n'-1; the edges keep their
/// order.
///
/// \tparam Skeleton as for `skeleton_branches()`.
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `level.volume_fraction`
///         is not in [0, 1).
template <class Skeleton>
Skeleton_pruning_result prune_skeleton(Skeleton& skeleton, const Skeleton_pruning_level& level)
{
  namespace I = Mesh_contraction_internal;
  if(!(level.volume_fraction >= 0. && level.volume_fraction < 1.))
    throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER,
                                                 "prune_skeleton: the volume fraction " + std::to_string(level.volume_fraction)
                                                   + " is not in [0, 1)");
  const std::size_t n = boost::num_vertices(skeleton);
  Skeleton_pruning_result result;
  // The volumes in units of the largest radius cubed, so that the order and the threshold do not
  // depend on the scale: r^3 itself overflows for coordinates of 1e103 and underflows below 1e-103.
  double unit = 0.;
  for(std::size_t k = 0; k < n; ++k)
    unit = (std::max)(unit, skeleton[k].radius);
  if(!(unit > 0.) || !std::isfinite(unit))
    unit = 1.;
  const double unit_cubed = unit * unit * unit; // only for reporting
  std::vector<double> cube(n);
  double total = 0.;
  for(std::size_t k = 0; k < n; ++k)
  {
    const double r = skeleton[k].radius / unit;
    cube[k] = r * r * r;
    total += cube[k];
  }
  result.total_volume = total * unit_cubed;
  const double threshold = level.volume_fraction * total;
  I::Chain_graph g = I::chain_graph(skeleton);
  std::vector<std::size_t> degree(n);
  for(;;)
  {
    for(std::size_t k = 0; k < n; ++k)
      degree[k] = g.node_alive[k] ? g.degree(k) : 0;
    const std::vector<I::Chain> chains = I::chains(g);
    const I::Chain* best = nullptr;
    double best_volume = 0.;
    for(const I::Chain& c : chains)
    {
      if(c.is_cycle || c.nodes.size() < 2)
        continue;
      const std::size_t a = c.nodes.front(), b = c.nodes.back();
      if(!((degree[a] == 1 && degree[b] >= 3) || (degree[b] == 1 && degree[a] >= 3)))
        continue;
      double v = 0.;
      for(std::size_t i = 0; i < c.nodes.size(); ++i)
        if(degree[c.nodes[i]] < 3)
          v += cube[c.nodes[i]];
      if(best == nullptr || v < best_volume)
      {
        best = &c;
        best_volume = v;
      }
    }
    if(best == nullptr || !(best_volume < threshold || chains.size() > level.max_branches))
      break;
    Skeleton_removed_branch removed;
    removed.nodes = best->nodes;
    if(degree[removed.nodes.front()] >= 3)
      std::reverse(removed.nodes.begin(), removed.nodes.end());
    removed.junction = removed.nodes.back();
    removed.volume = best_volume * unit_cubed;
    auto& junction_vertices = skeleton[removed.junction].vertices;
    for(std::size_t i = 0; i + 1 < removed.nodes.size(); ++i)
    {
      const std::size_t k = removed.nodes[i];
      removed.length += I::distance(I::coordinates(skeleton[k].point), I::coordinates(skeleton[removed.nodes[i + 1]].point));
      removed.vertex_count += skeleton[k].vertices.size();
      junction_vertices.insert(junction_vertices.end(), skeleton[k].vertices.begin(), skeleton[k].vertices.end());
      skeleton[k].vertices.clear();
      g.node_alive[k] = 0;
    }
    for(std::size_t e : best->edges)
      g.edge_alive[e] = 0;
    result.removed.push_back(std::move(removed));
  }
  // rebuild compactly
  result.new_index.assign(n, (std::numeric_limits<std::size_t>::max)());
  Skeleton pruned;
  for(std::size_t k = 0; k < n; ++k)
    if(g.node_alive[k])
    {
      result.new_index[k] = boost::num_vertices(pruned);
      pruned[boost::add_vertex(pruned)] = std::move(skeleton[k]);
    }
  for(std::size_t e = 0; e < g.edges.size(); ++e)
    if(g.edge_alive[e])
      boost::add_edge(result.new_index[g.edges[e].first], result.new_index[g.edges[e].second], pruned);
  skeleton = std::move(pruned);
  return result;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The approximate volume that each input vertex sweeps (paper, Section 8.2): the length of its
/// contraction path times its local area, for the root of `skeleton_root()`. The path is taken as the
/// straight segment from the input position to the contracted one
/// (`skeletonization.contraction_displacement(v)`), the local area as one third of the area of the
/// faces around the vertex. Vertices that no face uses are left out.
///
/// The volumes are in units of the cube of the mesh's bounding-box diagonal (the sum over a closed
/// mesh is of the order of its volume over the diagonal cubed, below 1): the same numbers whatever
/// the mesh's scale, where a volume in the input's unit would overflow for coordinates above about
/// 1e100 and vanish below 1e-100, and the root would then be an arbitrary node.
///
/// \tparam TriangleMesh the mesh type of the skeletonization
/// \tparam VertexPointMap a readable property map from vertices to the points of the input
/// \tparam Skeletonization `Mesh_contraction_skeletonization<TriangleMesh, ...>`, contracted
///         (otherwise every volume is 0)
/// \returns a map from vertex descriptor to volume (in units of the bounding-box diagonal cubed)
template <class TriangleMesh, class VertexPointMap, class Skeletonization>
std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, double>
contraction_path_volumes(const TriangleMesh& tmesh, VertexPointMap vpm, const Skeletonization& skeletonization)
{
  namespace I = Mesh_contraction_internal;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  std::map<vertex_descriptor, double> volume;
  std::array<double, 3> low, high;
  low.fill((std::numeric_limits<double>::max)());
  high.fill(-(std::numeric_limits<double>::max)());
  for(auto v : CGAL::make_range(vertices(tmesh)))
  {
    const std::array<double, 3> p = I::coordinates(get(vpm, v));
    for(int i = 0; i < 3; ++i)
    {
      low[i] = (std::min)(low[i], p[i]);
      high[i] = (std::max)(high[i], p[i]);
    }
  }
  // the diagonal without squaring the extents (1e200 would overflow)
  double diagonal = 0.;
  for(int i = 0; i < 3; ++i)
    diagonal = (std::max)(diagonal, high[i] - low[i]);
  if(diagonal > 0.)
  {
    double sum = 0.;
    for(int i = 0; i < 3; ++i)
      sum += ((high[i] - low[i]) / diagonal) * ((high[i] - low[i]) / diagonal);
    diagonal *= std::sqrt(sum);
  }
  if(!(diagonal > 0.) || !std::isfinite(diagonal))
    diagonal = 1.;
  for(auto f : CGAL::make_range(faces(tmesh)))
  {
    std::vector<vertex_descriptor> corners;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tmesh), tmesh))
      corners.push_back(target(h, tmesh));
    if(corners.size() != 3)
      continue;
    const std::array<double, 3> a = I::coordinates(get(vpm, corners[0])), b = I::coordinates(get(vpm, corners[1])),
                                c = I::coordinates(get(vpm, corners[2]));
    const double u[3] = {(b[0] - a[0]) / diagonal, (b[1] - a[1]) / diagonal, (b[2] - a[2]) / diagonal},
                 w[3] = {(c[0] - a[0]) / diagonal, (c[1] - a[1]) / diagonal, (c[2] - a[2]) / diagonal};
    const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
    const double area = 0.5 * std::sqrt(x * x + y * y + z * z);
    for(vertex_descriptor v : corners)
      volume[v] += area / 3.;
  }
  for(auto& entry : volume)
  {
    const auto d = skeletonization.contraction_displacement(entry.first);
    const double dx = CGAL::to_double(d.x()) / diagonal, dy = CGAL::to_double(d.y()) / diagonal,
                 dz = CGAL::to_double(d.z()) / diagonal;
    entry.second *= std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return volume;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Same as above with the mesh's internal vertex point map.
template <class TriangleMesh, class Skeletonization>
std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, double>
contraction_path_volumes(const TriangleMesh& tmesh, const Skeletonization& skeletonization)
{
  return contraction_path_volumes(tmesh, get(CGAL::vertex_point, tmesh), skeletonization);
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The root of Section 8.2: the node whose region has the largest approximate volume, the sum of
/// `vertex_volume` over its `vertices` (ties: the smallest index).
///
/// \tparam VertexVolume a callable `double(vertex)` or a `std::map` from vertex to volume (missing
///         vertices count 0), such as the result of `contraction_path_volumes()`
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `skeleton` is empty.
template <class Skeleton, class VertexVolume>
std::size_t skeleton_root(const Skeleton& skeleton, const VertexVolume& vertex_volume)
{
  const std::size_t n = boost::num_vertices(skeleton);
  if(n == 0)
    throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER,
                                                 "skeleton_root: the skeleton has no node");
  std::size_t root = 0;
  double best = -1.;
  for(std::size_t k = 0; k < n; ++k)
  {
    double v = 0.;
    for(const auto& x : skeleton[k].vertices)
      v += Mesh_contraction_internal::vertex_volume_of(vertex_volume, x);
    if(v > best)
    {
      best = v;
      root = k;
    }
  }
  return root;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// A joint of a `Bone_skeleton`: the bone of a joint goes from its parent joint to it.
template <class Point>
struct Bone_skeleton_joint
{
  /// The skeleton node at the joint.
  std::size_t node = 0;
  /// Its position (the node's `point`).
  Point position;
  /// The parent joint's id (index in `Bone_skeleton::joints`), -1 at the root.
  std::ptrdiff_t parent = -1;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// A bone skeleton (paper, Section 8.2), a tree of joints rooted at `root`, made by `bone_skeleton()`.
template <class Point>
struct Bone_skeleton
{
  /// Id of the root joint (always 0: the joints are in breadth-first order from the root).
  std::size_t root = 0;
  /// The joints, parents before children.
  std::vector<Bone_skeleton_joint<Point> > joints;
  /// For each skeleton node, the joint whose bone it belongs to: a joint's own node belongs to the
  /// joint (the bone from its parent to it; the root's node to the root), a removed node to the
  /// first joint below it (the bone it lay on). Nodes of other components than the root's:
  /// `std::numeric_limits<std::size_t>::max()`.
  std::vector<std::size_t> joint_of_node;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The bone skeleton of the component of `skeleton` that holds node `root` (paper, Section 8.2):
/// - a spanning tree by breadth-first search from `root` (neighbours in the graph's order); every
///   edge that the search does not use to discover a node is cut: on each cycle, the edge found
///   last, where the two search fronts around the cycle meet, farthest from the root;
/// - down-sampling: a node other than the root with exactly two tree neighbours (its parent and one
///   child) whose bend angle (the angle between the bones parent->node and node->child, 0 for a
///   straight line) is below `angle_degrees` is removed and its parent and child joined, smallest
///   angle first (ties: smallest index), recomputing the angles of its neighbours, until no such
///   node is left. The root is always a joint (a capsule rooted in its middle keeps two bones).
///   One addition to the paper: a node closer than its `radius` to a neighbour that ends the tree (a
///   leaf, or a root with one child) has a bend of 0, because a terminal node sits at the end of its
///   limb, inside the same ball as its neighbour, and the direction of that short bone is noise
///   (on a generated L-shaped tube, a bone of 0.02 at the end bent 30 degrees and made a joint).
///
/// \tparam Skeleton as for `skeleton_branches()`.
/// \param skeleton the skeleton (pruned or not)
/// \param root the root node: `skeleton_root()`, or one the user picks
/// \param angle_degrees the bend threshold, in [0, 180); 0 keeps every node
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `root` is not a node or
///         `angle_degrees` is not in [0, 180).
template <class Skeleton>
Bone_skeleton<typename std::decay<decltype(std::declval<const Skeleton&>()[0].point)>::type>
bone_skeleton(const Skeleton& skeleton, std::size_t root, double angle_degrees = 20.)
{
  namespace I = Mesh_contraction_internal;
  typedef typename std::decay<decltype(std::declval<const Skeleton&>()[0].point)>::type Point;
  const std::size_t n = boost::num_vertices(skeleton), none = (std::numeric_limits<std::size_t>::max)();
  if(root >= n)
    throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER,
                                                 "bone_skeleton: the root " + std::to_string(root)
                                                   + " is not a node (the skeleton has " + std::to_string(n) + " nodes)");
  if(!(angle_degrees >= 0. && angle_degrees < 180.))
    throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER,
                                                 "bone_skeleton: the bend angle " + std::to_string(angle_degrees)
                                                   + " degrees is not in [0, 180)");
  // === Spanning tree by breadth-first search
  std::vector<std::size_t> parent(n, none);
  std::vector<std::vector<std::size_t> > children(n);
  std::vector<char> reached(n, 0);
  std::deque<std::size_t> queue{root};
  reached[root] = 1;
  while(!queue.empty())
  {
    const std::size_t k = queue.front();
    queue.pop_front();
    for(auto a : CGAL::make_range(boost::adjacent_vertices(k, skeleton)))
    {
      const std::size_t m = static_cast<std::size_t>(a);
      if(reached[m])
        continue;
      reached[m] = 1;
      parent[m] = k;
      children[k].push_back(m);
      queue.push_back(m);
    }
  }
  std::vector<std::array<double, 3> > xyz(n);
  for(std::size_t k = 0; k < n; ++k)
    xyz[k] = I::coordinates(skeleton[k].point);
  // === Down-sampling by the bend angle
  const double pi = 3.14159265358979323846;
  const auto removable = [&](std::size_t k) { return k != root && reached[k] && children[k].size() == 1; };
  const auto tree_degree = [&](std::size_t k) { return children[k].size() + (parent[k] == none ? 0 : 1); };
  const auto bend = [&](std::size_t k) {
    // a bone to an end of the tree shorter than the node's radius bends nothing: the terminal node
    // sits at its limb's end, inside the same ball, and the short bone's direction is noise
    for(std::size_t m : {parent[k], children[k].front()})
      if(tree_degree(m) == 1 && I::distance(xyz[k], xyz[m]) < skeleton[k].radius)
        return 0.;
    const std::array<double, 3>&p = xyz[parent[k]], &q = xyz[k], &c = xyz[children[k].front()];
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w[3] = {c[0] - q[0], c[1] - q[1], c[2] - q[2]};
    const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), lw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if(!(lu > 0.) || !(lw > 0.))
      return 0.; // a node on top of a neighbour bends nothing
    const double cosine = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / (lu * lw);
    return std::acos((std::max)(-1., (std::min)(1., cosine))) * 180. / pi;
  };
  std::vector<double> angle(n, 0.);
  std::set<std::pair<double, std::size_t> > queue_by_angle;
  const auto update = [&](std::size_t k) {
    queue_by_angle.erase(std::make_pair(angle[k], k));
    if(!removable(k))
      return;
    angle[k] = bend(k);
    if(angle[k] < angle_degrees)
      queue_by_angle.insert(std::make_pair(angle[k], k));
  };
  for(std::size_t k = 0; k < n; ++k)
    update(k);
  std::vector<std::size_t> merged_into(n, none); // a removed node -> the child it was joined to
  while(!queue_by_angle.empty())
  {
    const std::size_t k = queue_by_angle.begin()->second;
    queue_by_angle.erase(queue_by_angle.begin());
    const std::size_t p = parent[k], c = children[k].front();
    std::replace(children[p].begin(), children[p].end(), k, c);
    parent[c] = p;
    children[k].clear();
    merged_into[k] = c;
    update(p);
    update(c);
  }
  // === Joints in breadth-first order from the root
  Bone_skeleton<Point> result;
  result.joint_of_node.assign(n, none);
  std::deque<std::size_t> order{root};
  while(!order.empty())
  {
    const std::size_t k = order.front();
    order.pop_front();
    Bone_skeleton_joint<Point> joint;
    joint.node = k;
    joint.position = skeleton[k].point;
    joint.parent = (k == root) ? -1 : static_cast<std::ptrdiff_t>(result.joint_of_node[parent[k]]);
    result.joint_of_node[k] = result.joints.size();
    result.joints.push_back(joint);
    for(std::size_t c : children[k])
      order.push_back(c);
  }
  for(std::size_t k = 0; k < n; ++k)
  {
    std::size_t m = k;
    while(merged_into[m] != none)
      m = merged_into[m];
    if(reached[k])
      result.joint_of_node[k] = result.joint_of_node[m];
  }
  return result;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The bone of each input vertex: the joint (`Bone_skeleton::joints` index; its bone goes from its
/// parent to it) that the vertex's node belongs to (`Bone_skeleton::joint_of_node`). Vertices of
/// nodes outside the root's component are left out.
///
/// \tparam Skeleton as for `skeleton_branches()`; `bones` must come from this skeleton.
template <class Skeleton, class Point>
std::map<typename std::decay<decltype(std::declval<const Skeleton&>()[0].vertices[0])>::type, std::size_t>
bone_of_each_vertex(const Skeleton& skeleton, const Bone_skeleton<Point>& bones)
{
  std::map<typename std::decay<decltype(std::declval<const Skeleton&>()[0].vertices[0])>::type, std::size_t> result;
  for(std::size_t k = 0; k < boost::num_vertices(skeleton) && k < bones.joint_of_node.size(); ++k)
    if(bones.joint_of_node[k] != (std::numeric_limits<std::size_t>::max)())
      for(const auto& v : skeleton[k].vertices)
        result[v] = bones.joint_of_node[k];
  return result;
}

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_SKELETON_STRUCTURE_H

// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Comparing skeletons, and saying why two of them differ
//
// - Graph invariants (components, independent cycles E - V + C, terminals, junctions, self-loops,
//   parallel edges), printable, so that a failed check shows the whole picture.
// - Symmetric Hausdorff distance between two skeletons, each sampled along its edges, with the
//   point where it is attained: "the skeletons differ by 3% of the diagonal near (x, y, z)".
// - A canonical form of a skeleton (nodes sorted by position, edges and regions expressed through
//   positions) for "identical up to relabelling" checks that must hold bit for bit.

#ifndef MCS_TEST_COMPARE_H
#define MCS_TEST_COMPARE_H

#include "mcs_test_shapes.h"

#include <CGAL/Mesh_contraction_skeletonization.h>

#include <boost/functional/hash.hpp>
#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace mcs_test {

typedef CGAL::Mesh_contraction_skeletonization<Mesh> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;
typedef boost::graph_traits<Skeleton>::vertex_descriptor Node;
typedef boost::graph_traits<Skeleton>::edge_descriptor Skeleton_edge;

// === Graph invariants

struct Skeleton_invariants
{
  std::size_t nodes = 0, edges = 0, components = 0, terminals = 0, junctions = 0;
  std::size_t self_loops = 0, parallel_edges = 0;
  long cycles = 0; // independent cycles (first Betti number) = E - V + C

  std::string str() const
  {
    std::ostringstream out;
    out << "{nodes " << nodes << ", edges " << edges << ", components " << components << ", cycles " << cycles
        << ", terminals " << terminals << ", junctions " << junctions << ", self-loops " << self_loops
        << ", parallel edges " << parallel_edges << "}";
    return out.str();
  }
};

template <class Graph>
Skeleton_invariants invariants(const Graph& g)
{
  Skeleton_invariants s;
  s.nodes = num_vertices(g);
  s.edges = num_edges(g);
  std::vector<std::size_t> component(num_vertices(g));
  s.components = s.nodes == 0 ? 0 : boost::connected_components(g, component.data());
  s.cycles = long(s.edges) - long(s.nodes) + long(s.components);
  std::set<std::pair<std::size_t, std::size_t> > seen;
  for(auto e : CGAL::make_range(boost::edges(g)))
  {
    std::size_t a = source(e, g), b = target(e, g);
    if(a == b)
      ++s.self_loops;
    if(a > b)
      std::swap(a, b);
    if(!seen.insert({a, b}).second)
      ++s.parallel_edges;
  }
  for(auto v : CGAL::make_range(boost::vertices(g)))
  {
    if(out_degree(v, g) == 1)
      ++s.terminals;
    if(out_degree(v, g) >= 3)
      ++s.junctions;
  }
  return s;
}

// === Hausdorff distance between skeletons

/// Points along the edges of `g` (every node, plus points at most `step` apart on each edge).
template <class Graph>
std::vector<Point> sample_skeleton(const Graph& g, double step)
{
  std::vector<Point> samples;
  for(auto v : CGAL::make_range(boost::vertices(g)))
    samples.push_back(g[v].point);
  for(auto e : CGAL::make_range(boost::edges(g)))
  {
    const Point& a = g[source(e, g)].point;
    const Point& b = g[target(e, g)].point;
    const double length = std::sqrt(CGAL::squared_distance(a, b));
    const std::size_t pieces = std::size_t(std::ceil(length / step));
    for(std::size_t k = 1; k < pieces; ++k)
      samples.push_back(a + (double(k) / double(pieces)) * (b - a));
  }
  return samples;
}

struct Hausdorff_result
{
  double distance = 0.;  // symmetric Hausdorff distance
  Point where_a, where_b; // a sample of one skeleton and its nearest sample of the other, attaining it
  bool from_a = true;     // whether the worst point is a sample of the first skeleton

  std::string explain(double diagonal) const
  {
    std::ostringstream out;
    out << "Hausdorff distance " << distance << " = " << 100. * distance / diagonal << "% of the diagonal, attained "
        << (from_a ? "by a sample of the first skeleton at " : "by a sample of the second skeleton at ")
        << (from_a ? where_a : where_b) << " whose nearest sample of the other is " << (from_a ? where_b : where_a);
    return out.str();
  }
};

/// max over a in A of min over b in B of |a - b|, brute force (a few thousand samples at most).
inline double directed_hausdorff(const std::vector<Point>& A, const std::vector<Point>& B, Point& worst, Point& nearest)
{
  double result = 0.;
  for(const Point& a : A)
  {
    double best = std::numeric_limits<double>::infinity();
    Point best_b = a;
    for(const Point& b : B)
    {
      const double d = CGAL::squared_distance(a, b);
      if(d < best)
      {
        best = d;
        best_b = b;
      }
    }
    if(best > result)
    {
      result = best;
      worst = a;
      nearest = best_b;
    }
  }
  return std::sqrt(result);
}

/// Symmetric Hausdorff distance between `a` and `b`, both sampled with spacing `step`; sampling
/// adds at most step / 2 to the true distance between the polylines.
template <class Graph>
Hausdorff_result skeleton_hausdorff(const Graph& a, const Graph& b, double step)
{
  const std::vector<Point> sa = sample_skeleton(a, step), sb = sample_skeleton(b, step);
  Hausdorff_result r;
  if(sa.empty() || sb.empty())
  {
    r.distance = sa.empty() && sb.empty() ? 0. : std::numeric_limits<double>::infinity();
    return r;
  }
  Point wa, na, wb, nb;
  const double dab = directed_hausdorff(sa, sb, wa, na);
  const double dba = directed_hausdorff(sb, sa, wb, nb);
  if(dab >= dba)
  {
    r.distance = dab;
    r.where_a = wa;
    r.where_b = na;
    r.from_a = true;
  }
  else
  {
    r.distance = dba;
    r.where_a = nb;
    r.where_b = wb;
    r.from_a = false;
  }
  return r;
}

/// Copy of `g` with every node position mapped by `t` (e.g. a Similarity's inverse).
template <class Graph, class Transform>
Graph map_positions(const Graph& g, const Transform& t)
{
  Graph result = g;
  for(auto v : CGAL::make_range(boost::vertices(result)))
    result[v].point = t(result[v].point);
  return result;
}

// === Canonical form: identical up to relabelling

typedef std::tuple<double, double, double> Key;
inline Key key(const Point& p) { return Key(p.x(), p.y(), p.z()); }

/// A skeleton written without node ids: node positions (sorted), edges as sorted pairs of end
/// positions, and each node's region as the sorted input positions of its vertices.
struct Canonical_skeleton
{
  std::vector<Key> nodes;
  std::vector<std::pair<Key, Key> > edges;
  std::map<Key, std::vector<Key> > regions; // node position -> input positions of its vertices
  std::map<Key, double> radii;

  bool operator==(const Canonical_skeleton& o) const
  {
    return nodes == o.nodes && edges == o.edges && regions == o.regions && radii == o.radii;
  }
};

/// Canonical form of a skeleton of `mesh` (the mesh gives the input positions of the vertices).
template <class Graph, class TriangleMesh>
Canonical_skeleton canonical(const Graph& g, const TriangleMesh& mesh)
{
  Canonical_skeleton c;
  for(auto v : CGAL::make_range(boost::vertices(g)))
  {
    const Key k = key(g[v].point);
    c.nodes.push_back(k);
    std::vector<Key>& region = c.regions[k];
    for(auto x : g[v].vertices)
      region.push_back(key(get(CGAL::vertex_point, mesh, x)));
    std::sort(region.begin(), region.end());
    c.radii[k] = g[v].radius;
  }
  std::sort(c.nodes.begin(), c.nodes.end());
  for(auto e : CGAL::make_range(boost::edges(g)))
  {
    Key a = key(g[source(e, g)].point), b = key(g[target(e, g)].point);
    if(b < a)
      std::swap(a, b);
    c.edges.emplace_back(a, b);
  }
  std::sort(c.edges.begin(), c.edges.end());
  return c;
}

/// First difference between two canonical skeletons, in words ("" if they are identical).
inline std::string first_difference(const Canonical_skeleton& a, const Canonical_skeleton& b)
{
  std::ostringstream out;
  if(a.nodes.size() != b.nodes.size())
    out << "node counts differ: " << a.nodes.size() << " vs " << b.nodes.size();
  else if(a.nodes != b.nodes)
  {
    const auto m = std::mismatch(a.nodes.begin(), a.nodes.end(), b.nodes.begin());
    out.precision(17);
    out << "node positions differ, first at sorted rank " << (m.first - a.nodes.begin()) << ": ("
        << std::get<0>(*m.first) << ", " << std::get<1>(*m.first) << ", " << std::get<2>(*m.first) << ") vs ("
        << std::get<0>(*m.second) << ", " << std::get<1>(*m.second) << ", " << std::get<2>(*m.second) << ")";
  }
  else if(a.edges != b.edges)
    out << "same nodes, but the edge sets differ (" << a.edges.size() << " vs " << b.edges.size() << " edges)";
  else if(a.regions != b.regions)
    out << "same graph, but some node's set of input vertices differs";
  else if(a.radii != b.radii)
    out << "same graph and regions, but some radius differs";
  return out.str();
}

// === The mapping of input vertices to nodes

/// Checks that every vertex of `mesh` that a face uses is in exactly one node's `vertices`, and no
/// other vertex appears. Returns "" or the first violation.
template <class Graph, class TriangleMesh>
std::string check_partition(const Graph& g, const TriangleMesh& mesh)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  std::unordered_map<vertex_descriptor, std::size_t, boost::hash<vertex_descriptor> > count;
  for(auto v : CGAL::make_range(boost::vertices(g)))
  {
    if(g[v].vertices.empty())
      return "node " + std::to_string(v) + " has no input vertex";
    for(auto x : g[v].vertices)
      ++count[x];
  }
  std::size_t expected = 0;
  for(auto x : CGAL::make_range(vertices(mesh)))
  {
    if(halfedge(x, mesh) == boost::graph_traits<TriangleMesh>::null_halfedge())
      continue;
    ++expected;
    const auto it = count.find(x);
    if(it == count.end())
      return "an input vertex is in no node";
    if(it->second != 1)
      return "an input vertex is in " + std::to_string(it->second) + " nodes";
  }
  if(count.size() != expected)
    return "the nodes list " + std::to_string(count.size()) + " distinct vertices, the mesh has "
           + std::to_string(expected);
  return "";
}

} // namespace mcs_test

#endif // MCS_TEST_COMPARE_H

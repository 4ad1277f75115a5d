// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Indexed mesh: the input, copied once into arrays in a canonical order
//
// Every algorithm step works on contiguous arrays of doubles and indices instead of the user's
// halfedge graph: the contraction assembles sparse matrices from them, the surgery rewrites its own
// connectivity, and the refinement walks the original edges. The copy is made in a *canonical* order
// (vertices sorted by input position, faces sorted by their canonical vertex triples) so that the whole
// pipeline gives bit-identical results however the user's file orders its vertices and faces.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INDEXED_MESH_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INDEXED_MESH_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// n x 3 matrix of vertex positions, one row per vertex (row-major rows are not needed: Eigen's
/// column-major storage makes each coordinate a contiguous vector, which is what the solver wants).
typedef Eigen::Matrix<double, Eigen::Dynamic, 3> Positions;
typedef std::array<int, 3> Triangle;

/// A closed triangle mesh as arrays, in canonical order.
struct Indexed_mesh
{
  Positions points;                 // original positions, canonical vertex order
  std::vector<Triangle> faces;      // canonical face order, orientation of the input kept
  std::vector<std::size_t> input_index; // canonical vertex -> index in the caller's vertex range

  std::size_t number_of_vertices() const { return static_cast<std::size_t>(points.rows()); }
  std::size_t number_of_faces() const { return faces.size(); }
};

/// The referenced input vertices in the canonical vertex order of `make_canonical_indexed_mesh()`.
inline std::vector<std::size_t> canonical_vertex_order(const std::vector<std::array<double, 3> >& xyz,
                                                       const std::vector<Triangle>& input_faces)
{
  const std::size_t n_in = xyz.size();
  std::vector<char> referenced(n_in, 0);
  for(const Triangle& f : input_faces)
    for(int v : f)
      referenced[static_cast<std::size_t>(v)] = 1;

  std::vector<std::size_t> order;
  order.reserve(n_in);
  for(std::size_t i = 0; i < n_in; ++i)
    if(referenced[i])
      order.push_back(i);
  std::sort(order.begin(), order.end(), [&xyz](std::size_t a, std::size_t b) {
    if(xyz[a] != xyz[b])
      return xyz[a] < xyz[b];
    return a < b;
  });
  // Coincident vertices: the input index alone would make the order (and the skeleton) depend on
  // the file's vertex order, so they are ordered by their one-rings' positions first.
  std::vector<char> tied(n_in, 0);
  for(std::size_t c = 1; c < order.size(); ++c)
    if(xyz[order[c]] == xyz[order[c - 1]])
      tied[order[c]] = tied[order[c - 1]] = 1;
  if(std::find(tied.begin(), tied.end(), 1) != tied.end())
  {
    std::map<std::size_t, std::vector<std::array<double, 3> > > ring;
    for(const Triangle& f : input_faces)
      for(int k = 0; k < 3; ++k)
      {
        const std::size_t v = static_cast<std::size_t>(f[static_cast<std::size_t>(k)]);
        if(tied[v])
          for(int l = 1; l < 3; ++l)
            ring[v].push_back(xyz[static_cast<std::size_t>(f[static_cast<std::size_t>((k + l) % 3)])]);
      }
    for(auto& entry : ring)
    {
      std::sort(entry.second.begin(), entry.second.end());
      entry.second.erase(std::unique(entry.second.begin(), entry.second.end()), entry.second.end());
    }
    for(std::size_t first = 0; first < order.size();)
    {
      std::size_t last = first + 1;
      while(last < order.size() && xyz[order[last]] == xyz[order[first]])
        ++last;
      if(last - first > 1)
        std::sort(order.begin() + static_cast<std::ptrdiff_t>(first), order.begin() + static_cast<std::ptrdiff_t>(last),
                  [&ring](std::size_t a, std::size_t b) {
                    const auto& ra = ring[a];
                    const auto& rb = ring[b];
                    if(ra != rb)
                      return ra < rb;
                    return a < b;
                  });
      first = last;
    }
  }
  return order;
}

/// The points `xyz[order[c]]`, one row per entry of `order`.
inline Positions positions_in_order(const std::vector<std::array<double, 3> >& xyz, const std::vector<std::size_t>& order)
{
  Positions points(static_cast<Eigen::Index>(order.size()), 3);
  for(std::size_t c = 0; c < order.size(); ++c)
    for(int k = 0; k < 3; ++k)
      points(static_cast<Eigen::Index>(c), k) = xyz[order[c]][static_cast<std::size_t>(k)];
  return points;
}

/// Builds an `Indexed_mesh` from raw arrays: `xyz[i]` is the position of input vertex `i`,
/// `input_faces` index into `xyz`. Vertices that no face references are left out (they have no
/// Laplacian row); `input_index` tells which input vertex each kept vertex is.
///
/// Canonical order: vertices sorted lexicographically by (x, y, z); coincident vertices (CGAL's
/// cow.off has a pair) by the sorted positions of their neighbours, then by input index (only if
/// those are equal too); each face rotated so that its smallest canonical index comes first
/// (orientation unchanged), then faces sorted lexicographically.
inline Indexed_mesh make_canonical_indexed_mesh(const std::vector<std::array<double, 3> >& xyz,
                                                const std::vector<Triangle>& input_faces)
{
  const std::size_t n_in = xyz.size();
  const std::vector<std::size_t> order = canonical_vertex_order(xyz, input_faces);
  std::vector<int> canonical_of_input(n_in, -1);
  Indexed_mesh mesh;
  mesh.points = positions_in_order(xyz, order);
  mesh.input_index = order;
  for(std::size_t c = 0; c < order.size(); ++c)
    canonical_of_input[order[c]] = static_cast<int>(c);

  mesh.faces.reserve(input_faces.size());
  for(const Triangle& f : input_faces)
  {
    Triangle t = {canonical_of_input[static_cast<std::size_t>(f[0])],
                  canonical_of_input[static_cast<std::size_t>(f[1])],
                  canonical_of_input[static_cast<std::size_t>(f[2])]};
    // rotate (keeps the orientation) so that the smallest index is first
    const int smallest = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
    std::rotate(t.begin(), t.begin() + smallest, t.end());
    mesh.faces.push_back(t);
  }
  std::sort(mesh.faces.begin(), mesh.faces.end());
  return mesh;
}

/// Signed volume enclosed by the mesh at positions `p` (divergence theorem, one tetrahedron per face
/// against the centroid, which keeps the sum accurate far from the origin). Units: length^3.
inline double signed_volume(const std::vector<Triangle>& faces, const Positions& p)
{
  if(p.rows() == 0)
    return 0.;
  const Eigen::RowVector3d c = p.colwise().mean();
  double six_volume = 0.;
  for(const Triangle& f : faces)
  {
    const Eigen::RowVector3d a = p.row(f[0]) - c, b = p.row(f[1]) - c, d = p.row(f[2]) - c;
    six_volume += a.dot(b.cross(d));
  }
  return six_volume / 6.;
}

/// Undirected edges (i < j) of the faces, sorted and unique.
inline std::vector<std::pair<int, int> > unique_edges(const std::vector<Triangle>& faces)
{
  std::vector<std::pair<int, int> > edges;
  edges.reserve(faces.size() * 3);
  for(const Triangle& f : faces)
    for(int k = 0; k < 3; ++k)
    {
      const int a = f[static_cast<std::size_t>(k)], b = f[static_cast<std::size_t>((k + 1) % 3)];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// Neighbours of every vertex in one flat array (compressed rows): those of v are
/// `list[begin[v]] ... list[begin[v + 1] - 1]`. Built from the directed edges a -> b of the faces:
/// on a closed, consistently oriented mesh each undirected edge is such an edge from each of its ends
/// exactly once, so every neighbour is listed once.
struct Vertex_adjacency
{
  std::vector<int> begin, list;

  Vertex_adjacency(const std::vector<Triangle>& faces, std::size_t number_of_vertices)
    : begin(number_of_vertices + 1, 0), list(3 * faces.size())
  {
    for(const Triangle& f : faces)
      for(int v : f)
        ++begin[static_cast<std::size_t>(v) + 1];
    for(std::size_t v = 0; v < number_of_vertices; ++v)
      begin[v + 1] += begin[v];
    std::vector<int> next(begin.begin(), begin.end() - 1);
    for(const Triangle& f : faces)
      for(std::size_t k = 0; k < 3; ++k)
        list[static_cast<std::size_t>(next[static_cast<std::size_t>(f[k])]++)] = f[(k + 1) % 3];
  }
  const int* neighbours_begin(int v) const { return list.data() + begin[static_cast<std::size_t>(v)]; }
  const int* neighbours_end(int v) const { return list.data() + begin[static_cast<std::size_t>(v) + 1]; }
};

/// Key of the undirected edge (a, b), the same for (b, a): the smaller index in the high half.
inline std::uint64_t edge_key(int a, int b)
{
  if(a > b)
    std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

/// Union-find root of `v`, following `parent` (parent[v] == v for a root), with path compression:
/// the vertex that `v` was collapsed into (the surgery, the proxy), or its component's representative.
inline int collapse_root(std::vector<int>& parent, int v)
{
  int root = v;
  while(parent[static_cast<std::size_t>(root)] != root)
    root = parent[static_cast<std::size_t>(root)];
  while(parent[static_cast<std::size_t>(v)] != root)
  {
    const int next = parent[static_cast<std::size_t>(v)];
    parent[static_cast<std::size_t>(v)] = root;
    v = next;
  }
  return root;
}

/// Sum over the connected components of a closed orientable triangle mesh of their genus
/// (2 - V + E - F) / 2: the number of tunnels, i.e. of independent cycles of a skeleton homotopic to
/// the solid. Vertices on no face are ignored.
inline std::size_t total_genus(const std::vector<Triangle>& faces, std::size_t number_of_vertices)
{
  std::vector<int> parent(number_of_vertices);
  for(std::size_t i = 0; i < number_of_vertices; ++i)
    parent[i] = static_cast<int>(i);
  const auto root = [&parent](int v) { return collapse_root(parent, v); };
  const std::vector<std::pair<int, int> > edges = unique_edges(faces);
  for(const auto& e : edges)
    parent[static_cast<std::size_t>(root(e.first))] = root(e.second);
  std::vector<char> on_face(number_of_vertices, 0);
  for(const Triangle& f : faces)
    for(int v : f)
      on_face[static_cast<std::size_t>(v)] = 1;
  // sum of (2 - chi) over the components = 2 C - V + E - F
  long long components = 0, vertices = 0;
  for(std::size_t i = 0; i < number_of_vertices; ++i)
    if(on_face[i])
    {
      ++vertices;
      if(root(static_cast<int>(i)) == static_cast<int>(i))
        ++components;
    }
  const long long twice_genus = 2 * components - vertices + static_cast<long long>(edges.size())
                              - static_cast<long long>(faces.size());
  return twice_genus > 0 ? static_cast<std::size_t>(twice_genus / 2) : 0;
}

/// Length of the bounding-box diagonal of `p`: the length unit of every tolerance in the package.
inline double bounding_box_diagonal(const Positions& p)
{
  if(p.rows() == 0)
    return 0.;
  return (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm();
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INDEXED_MESH_H

// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Exact tunnel bookkeeping for the connectivity surgery (Section 5)
//
// The paper's tunnel rule is local, and no local rule can tell a loop around a handle (which must
// die for the result to be 1D) from a loop through it (which must stay as a skeleton cycle). What a
// global invariant can do is count. A closed surface of genus g has 2g independent cycles (first
// Betti number over Z/2); a skeleton homotopic to the solid has g. Half-edge collapses never create
// a cycle: each one either keeps the homotopy type, or squashes a 3-cycle (i, j, k) that is not a
// face (this kills one class of H_1 if the 3-cycle is not a boundary, and otherwise only encloses a
// new cavity), or squashes a tetrahedron (kills a cavity). So the skeleton has 2g - K cycles, where K
// is the number of collapses that killed a class of H_1; refusing every such collapse once a
// component has had g of them makes the count exact: cycles = genus, component by component.
//
// Which squashed 3-cycles kill a class is decided exactly with cohomology: we keep a basis of
// H^1(X; Z/2) of the current complex X as 1-cochains (one bit per basis element on every edge). A
// cycle is non-trivial in H_1 if and only if some basis cocycle is odd on it. The basis starts as the
// 2g cocycles dual to a tree-cotree decomposition of the input surface, and is carried through each
// collapse i -> j:
//  - add the coboundary of vertex i to the cocycles that are odd on edge (i, j), so that all vanish
//    on (i, j); the cocycle condition on faces (i, j, k) then makes (i, k) and (j, k) agree;
//  - a squashed 3-cycle z = (i, j, k) on which some cocycles are odd kills a class: one of them, c,
//    is added to the others that are odd on z, and c leaves the basis (what stays spans the
//    annihilator of z, which is H^1 of the new complex);
//  - edge (i, k) then merges into (j, k) with the same bits.
// Only edges with a non-zero label are stored, so a genus-0 mesh costs nothing.
//
// Preconditions of the exactness: each component of the input is a closed 2-manifold (every edge on
// exactly two faces). Otherwise `is_active()` is false and the surgery runs without the count.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_TUNNEL_COCYCLES_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_TUNNEL_COCYCLES_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Collapsible_complex.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Vectors over Z/2 as 64-bit words (bit i of the vector: bit i % 64 of word i / 64), for the cocycle
/// labels here and the surgery's elimination of 2-chains.
typedef std::vector<std::uint64_t> Z2_vector;
inline bool test(const Z2_vector& l, std::size_t bit) { return ((l[bit / 64] >> (bit % 64)) & 1u) != 0; }
inline void add_to(Z2_vector& l, const Z2_vector& r)
{
  for(std::size_t w = 0; w < l.size(); ++w)
    l[w] ^= r[w];
}
inline bool is_zero(const Z2_vector& l)
{
  for(std::uint64_t w : l)
    if(w != 0)
      return false;
  return true;
}
/// Index of the lowest set bit (0 for the zero vector).
inline std::size_t lowest_bit(const Z2_vector& l)
{
  for(std::size_t w = 0; w < l.size(); ++w)
    if(l[w] != 0)
      for(std::size_t b = 0; b < 64; ++b)
        if((l[w] >> b) & 1u)
          return 64 * w + b;
  return 0;
}

class Tunnel_cocycles
{
public:
  typedef Z2_vector Label; // bit c: value of basis cocycle c on the edge

  Tunnel_cocycles(const std::vector<Triangle>& faces, std::size_t n) : component_(n, -1)
  {
    const std::vector<std::pair<int, int> > edges = unique_edges(faces);
    const auto edge_index = [&edges](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      return static_cast<std::size_t>(std::lower_bound(edges.begin(), edges.end(), key) - edges.begin());
    };
    // edge -> its two faces; a third face or a missing second one: not a closed 2-manifold
    std::vector<std::array<int, 2> > edge_faces(edges.size(), std::array<int, 2>{{-1, -1}});
    std::vector<std::array<std::size_t, 3> > face_edges(faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(std::size_t s = 0; s < 3; ++s)
      {
        const std::size_t e = edge_index(faces[f][s], faces[f][(s + 1) % 3]);
        face_edges[f][s] = e;
        std::array<int, 2>& ef = edge_faces[e];
        if(ef[0] < 0)
          ef[0] = static_cast<int>(f);
        else if(ef[1] < 0)
          ef[1] = static_cast<int>(f);
        else
          return; // inactive
      }
    for(const auto& ef : edge_faces)
      if(ef[1] < 0)
        return;

    // primal spanning forest (breadth first, sorted adjacency: deterministic); components
    std::vector<std::vector<std::pair<int, std::size_t> > > adjacency(n);
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      adjacency[static_cast<std::size_t>(edges[e].first)].emplace_back(edges[e].second, e);
      adjacency[static_cast<std::size_t>(edges[e].second)].emplace_back(edges[e].first, e);
    }
    std::vector<char> in_tree(edges.size(), 0);
    int components = 0;
    std::deque<int> queue;
    for(std::size_t s = 0; s < n; ++s)
    {
      if(component_[s] >= 0 || adjacency[s].empty())
        continue;
      component_[s] = components;
      queue.push_back(static_cast<int>(s));
      while(!queue.empty())
      {
        const int v = queue.front();
        queue.pop_front();
        for(const auto& a : adjacency[static_cast<std::size_t>(v)])
          if(component_[static_cast<std::size_t>(a.first)] < 0)
          {
            component_[static_cast<std::size_t>(a.first)] = components;
            in_tree[a.second] = 1;
            queue.push_back(a.first);
          }
      }
      ++components;
    }

    // dual spanning forest across the edges not in the primal one
    std::vector<int> face_parent(faces.size(), -2), face_depth(faces.size(), 0);
    std::vector<std::size_t> face_parent_edge(faces.size(), 0);
    std::vector<char> in_cotree(edges.size(), 0);
    for(std::size_t s = 0; s < faces.size(); ++s)
    {
      if(face_parent[s] != -2)
        continue;
      face_parent[s] = -1;
      queue.push_back(static_cast<int>(s));
      while(!queue.empty())
      {
        const int f = queue.front();
        queue.pop_front();
        for(std::size_t e : face_edges[static_cast<std::size_t>(f)])
        {
          if(in_tree[e])
            continue;
          const int g = edge_faces[e][0] == f ? edge_faces[e][1] : edge_faces[e][0];
          if(face_parent[static_cast<std::size_t>(g)] != -2)
            continue;
          face_parent[static_cast<std::size_t>(g)] = f;
          face_parent_edge[static_cast<std::size_t>(g)] = e;
          face_depth[static_cast<std::size_t>(g)] = face_depth[static_cast<std::size_t>(f)] + 1;
          in_cotree[e] = 1;
          queue.push_back(g);
        }
      }
    }

    // one cocycle per edge in neither forest: it is odd exactly on the edges crossed by the dual
    // loop made of that edge and the cotree path between its two faces (a closed dual loop crosses
    // every face boundary an even number of times, hence a cocycle; the loops are dual to the
    // homology basis of the tree-cotree decomposition, hence a basis)
    std::vector<std::size_t> generators;
    for(std::size_t e = 0; e < edges.size(); ++e)
      if(!in_tree[e] && !in_cotree[e])
        generators.push_back(e);
    budget_.assign(static_cast<std::size_t>(components), 0);
    for(std::size_t e : generators)
      ++budget_[static_cast<std::size_t>(component_[static_cast<std::size_t>(edges[e].first)])];
    for(std::size_t c = 0; c < budget_.size(); ++c)
    {
      if(budget_[c] % 2 != 0)
        return; // not orientable: the count below would be wrong
      budget_[c] /= 2;    // g kills turn 2g cycles into g
    }
    kills_.assign(budget_.size(), 0);
    words_ = (generators.size() + 63) / 64;
    for(std::size_t c = 0; c < generators.size(); ++c)
    {
      const std::size_t e = generators[c];
      flip_bit(edges[e], c);
      int f = edge_faces[e][0], g = edge_faces[e][1];
      while(f != g)
      {
        if(face_depth[static_cast<std::size_t>(f)] < face_depth[static_cast<std::size_t>(g)])
          std::swap(f, g);
        flip_bit(edges[face_parent_edge[static_cast<std::size_t>(f)]], c);
        f = face_parent[static_cast<std::size_t>(f)];
      }
    }
    active_ = true;
  }

  /// False when the input is not a union of closed orientable 2-manifolds: nothing is counted.
  bool is_active() const { return active_; }

  /// Number of independent cycles the skeleton of the component of `v` must keep (its genus).
  std::size_t genus_of_component(int v) const { return budget_[static_cast<std::size_t>(component_[static_cast<std::size_t>(v)])]; }

  /// Number of independent classes of H_1 that collapse (i -> j) would kill: the rank of the values of
  /// the basis on the squashed 3-cycles (i, j, k), k in `squashed`.
  std::size_t classes_killed(int i, int j, const std::vector<int>& squashed) const
  {
    if(!active_ || labels_.empty())
      return 0;
    std::vector<Label> rows;
    for(int k : squashed)
    {
      Label z = cycle_value(i, j, k);
      for(const Label& r : rows) // reduce by the pivots found so far (each row's pivot: its lowest bit)
        if(test(z, lowest_bit(r)))
          add_to(z, r);
      if(!is_zero(z))
        rows.push_back(z);
    }
    return rows.size();
  }

  /// Whether the component of `v` may lose `count` more classes and keep as many cycles as its genus.
  bool may_kill(int v, std::size_t count) const
  {
    const std::size_t c = static_cast<std::size_t>(component_[static_cast<std::size_t>(v)]);
    return kills_[c] + count <= budget_[c];
  }

  /// Classes killed so far, all components together.
  std::size_t number_of_kills() const
  {
    std::size_t total = 0;
    for(std::size_t k : kills_)
      total += k;
    return total;
  }

  /// Carries the basis through the collapse (i -> j) of `complex`; call it just before the collapse.
  void before_collapse(int i, int j, Collapsible_complex& complex)
  {
    if(!active_ || labels_.empty())
      return;
    // squashed 3-cycles first: after this loop every basis cocycle is even on each of them
    common_.clear();
    complex.common_neighbors(i, j, common_);
    std::sort(common_.begin(), common_.end());
    for(int k : common_)
    {
      if(complex.has_triangle(i, j, k))
        continue;
      const Label z = cycle_value(i, j, k);
      if(is_zero(z))
        continue;
      const std::size_t pivot = lowest_bit(z);
      // every cocycle in z other than the pivot gets the pivot added; the pivot leaves the basis
      for(auto it = labels_.begin(); it != labels_.end();)
      {
        if(test(it->second, pivot))
          add_to(it->second, z);
        if(is_zero(it->second))
          it = labels_.erase(it);
        else
          ++it;
      }
      ++kills_[static_cast<std::size_t>(component_[static_cast<std::size_t>(j)])];
    }
    // make every cocycle vanish on (i, j): add the coboundary of i to those odd on it
    const auto ij = labels_.find(edge_key(i, j));
    if(ij != labels_.end())
    {
      const Label s = ij->second;
      for(int k : complex.neighbors(i))
        xor_label(edge_key(i, k), s);
    }
    // (i, k) becomes (j, k); for a common neighbour both now carry the same bits
    for(int k : complex.neighbors(i))
    {
      const auto ik = labels_.find(edge_key(i, k));
      if(ik == labels_.end())
        continue;
      const Label moved = ik->second;
      labels_.erase(ik);
      if(k != j && !is_common(k))
        labels_[edge_key(j, k)] = moved;
    }
  }

  /// Edge (a, b) leaves the complex with the face it bounded (an elementary collapse): the cochains,
  /// restricted, stay a basis.
  void forget_edge(int a, int b) { labels_.erase(edge_key(a, b)); }

private:

  Label label(int a, int b) const
  {
    const auto it = labels_.find(edge_key(a, b));
    return it == labels_.end() ? Label(words_, 0) : it->second;
  }
  // the basis' values on the 3-cycle i -> j -> k -> i
  Label cycle_value(int i, int j, int k) const
  {
    Label z = label(i, j);
    add_to(z, label(j, k));
    add_to(z, label(i, k));
    return z;
  }
  void flip_bit(const std::pair<int, int>& edge, std::size_t bit)
  {
    Label& l = labels_.emplace(edge_key(edge.first, edge.second), Label(words_, 0)).first->second;
    l[bit / 64] ^= std::uint64_t(1) << (bit % 64);
  }
  void xor_label(std::uint64_t edge, const Label& s)
  {
    Label& l = labels_.emplace(edge, Label(words_, 0)).first->second;
    add_to(l, s);
    if(is_zero(l))
      labels_.erase(edge);
  }
  bool is_common(int k) const { return std::binary_search(common_.begin(), common_.end(), k); }

  bool active_ = false;
  std::vector<int> component_;
  std::vector<std::size_t> budget_, kills_;
  std::size_t words_ = 0;
  std::unordered_map<std::uint64_t, Label> labels_;
  std::vector<int> common_;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_TUNNEL_COCYCLES_H

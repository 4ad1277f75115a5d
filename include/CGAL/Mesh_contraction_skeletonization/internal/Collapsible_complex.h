// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === A 2-complex (vertices, edges, triangles) under half-edge collapses
//
// Shared by the connectivity surgery (Section 5) and the proxy simplification of large meshes. It only
// keeps connectivity; costs and the rules deciding which collapse is allowed belong to the callers.
// Every query a collapse loop needs is O(1) or O(degree): edges know how many faces they bound and
// faces are hashed by their vertex set, because hub vertices of a contracted mesh reach degrees of
// several thousands, where scanning incident faces per query would make the surgery quadratic
// (5.4 s on 104k vertices).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_COLLAPSIBLE_COMPLEX_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_COLLAPSIBLE_COMPLEX_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Order of a collapse queue (`std::priority_queue` is a max-heap): smallest cost first, ties broken
/// by (source, target) so that the order never depends on addresses or insertion order.
struct Collapse_entry_greater
{
  template <class Entry>
  bool operator()(const Entry& a, const Entry& b) const
  {
    if(a.cost != b.cost)
      return a.cost > b.cost;
    if(a.source != b.source)
      return a.source > b.source;
    return a.target > b.target;
  }
};

/// Removes one occurrence of `value` from an unordered list (swap with the last element).
inline void erase_value(std::vector<int>& list, int value)
{
  const auto it = std::find(list.begin(), list.end(), value);
  if(it != list.end())
  {
    *it = list.back();
    list.pop_back();
  }
}

class Collapsible_complex
{
public:
  Collapsible_complex(const std::vector<Triangle>& faces, std::size_t n)
    : faces_(faces), face_alive_(faces.size(), 1), vertex_faces_(n), neighbors_(n), alive_(n, 1), parent_(n)
  {
    alive_faces_ = faces.size();
    edge_faces_.reserve(faces.size() * 2);
    face_set_.reserve(faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
    {
      for(int v : faces[f])
        vertex_faces_[static_cast<std::size_t>(v)].push_back(static_cast<int>(f));
      if(!face_set_.insert(face_key(faces[f])).second)
      {
        // a duplicated input triangle bounds nothing
        face_alive_[f] = 0;
        --alive_faces_;
        for(int v : faces[f])
          erase_value(vertex_faces_[static_cast<std::size_t>(v)], static_cast<int>(f));
        continue;
      }
      for(int k = 0; k < 3; ++k)
        ++edge_faces_[edge_key(faces[f][static_cast<std::size_t>(k)], faces[f][static_cast<std::size_t>((k + 1) % 3)])];
    }
    for(const auto& e : unique_edges(faces))
    {
      neighbors_[static_cast<std::size_t>(e.first)].push_back(e.second);
      neighbors_[static_cast<std::size_t>(e.second)].push_back(e.first);
    }
    for(std::size_t i = 0; i < n; ++i)
      parent_[i] = static_cast<int>(i);
    mark_.assign(n, 0);
  }

  std::size_t number_of_faces() const { return alive_faces_; }
  bool is_alive(int v) const { return alive_[static_cast<std::size_t>(v)] != 0; }
  const std::vector<int>& neighbors(int v) const { return neighbors_[static_cast<std::size_t>(v)]; }
  const std::vector<int>& incident_faces(int v) const { return vertex_faces_[static_cast<std::size_t>(v)]; }
  const Triangle& face(int f) const { return faces_[static_cast<std::size_t>(f)]; }
  bool is_face_alive(int f) const { return face_alive_[static_cast<std::size_t>(f)] != 0; }
  std::size_t face_capacity() const { return faces_.size(); }

  /// Number of faces on edge (a, b).
  int faces_on_edge(int a, int b) const
  {
    const auto it = edge_faces_.find(edge_key(a, b));
    return it == edge_faces_.end() ? 0 : it->second;
  }
  bool has_face(int a, int b) const { return faces_on_edge(a, b) > 0; }
  bool has_triangle(int a, int b, int c) const { return face_set_.count(face_key(Triangle{a, b, c})) > 0; }

  /// Common neighbours of i and j, appended to `out`.
  void common_neighbors(int i, int j, std::vector<int>& out)
  {
    ++stamp_;
    for(int k : neighbors_[static_cast<std::size_t>(j)])
      mark_[static_cast<std::size_t>(k)] = stamp_;
    for(int k : neighbors_[static_cast<std::size_t>(i)])
      if(k != j && mark_[static_cast<std::size_t>(k)] == stamp_)
        out.push_back(k);
  }

  /// Half-edge collapse i -> j. Faces on edge (i, j) disappear; the other faces of i get j instead of
  /// i, and one that then has the vertex set of an existing face disappears too (two triangles on
  /// the same three vertices bound nothing). Edges (i, k) become (j, k). Returns i's former
  /// neighbours (j excluded).
  std::vector<int> collapse(int i, int j)
  {
    std::vector<int> old_neighbors;
    old_neighbors.reserve(neighbors_[static_cast<std::size_t>(i)].size());
    for(int k : neighbors_[static_cast<std::size_t>(i)])
      if(k != j)
        old_neighbors.push_back(k);

    const std::vector<int> incident = vertex_faces_[static_cast<std::size_t>(i)];
    for(int f : incident)
    {
      Triangle& t = faces_[static_cast<std::size_t>(f)];
      if(t[0] == j || t[1] == j || t[2] == j)
      {
        remove_face(f);
        continue;
      }
      forget_face(f);
      for(int& v : t)
        if(v == i)
          v = j;
      erase_value(vertex_faces_[static_cast<std::size_t>(i)], f);
      if(!face_set_.insert(face_key(t)).second)
      {
        face_alive_[static_cast<std::size_t>(f)] = 0;
        --alive_faces_;
        for(int v : t)
          if(v != j)
            erase_value(vertex_faces_[static_cast<std::size_t>(v)], f);
        continue;
      }
      vertex_faces_[static_cast<std::size_t>(j)].push_back(f);
      for(int k = 0; k < 3; ++k)
        ++edge_faces_[edge_key(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)])];
    }

    for(int k : old_neighbors)
    {
      std::vector<int>& nk = neighbors_[static_cast<std::size_t>(k)];
      erase_value(nk, i);
      if(std::find(nk.begin(), nk.end(), j) == nk.end())
      {
        nk.push_back(j);
        neighbors_[static_cast<std::size_t>(j)].push_back(k);
      }
      edge_faces_.erase(edge_key(i, k));
    }
    erase_value(neighbors_[static_cast<std::size_t>(j)], i);
    edge_faces_.erase(edge_key(i, j));
    neighbors_[static_cast<std::size_t>(i)].clear();
    neighbors_[static_cast<std::size_t>(i)].shrink_to_fit();
    alive_[static_cast<std::size_t>(i)] = 0;
    parent_[static_cast<std::size_t>(i)] = j;
    return old_neighbors;
  }

  /// Removes face `f` and its edge (a, b), which must bound no other face: an elementary collapse,
  /// which keeps the homotopy type.
  void remove_face_and_free_edge(int f, int a, int b)
  {
    remove_face(f);
    erase_value(neighbors_[static_cast<std::size_t>(a)], b);
    erase_value(neighbors_[static_cast<std::size_t>(b)], a);
    edge_faces_.erase(edge_key(a, b));
  }

  /// Removes face `f` only (its edges stay).
  void remove_face_only(int f) { remove_face(f); }

  /// The surviving vertex that `v` was collapsed into.
  int representative(int v) { return collapse_root(parent_, v); }

  std::size_t number_of_vertices() const { return alive_.size(); }

private:
  struct Face_key
  {
    int a, b, c;
    bool operator==(const Face_key& o) const { return a == o.a && b == o.b && c == o.c; }
  };
  struct Face_key_hash
  {
    std::size_t operator()(const Face_key& k) const
    {
      std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)) * 0x9E3779B97F4A7C15ull;
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.c)) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };

  static Face_key face_key(Triangle t)
  {
    std::sort(t.begin(), t.end());
    return Face_key{t[0], t[1], t[2]};
  }
  // removes f from the face set and the edge counts (not from the vertex lists)
  void forget_face(int f)
  {
    const Triangle& t = faces_[static_cast<std::size_t>(f)];
    face_set_.erase(face_key(t));
    for(int k = 0; k < 3; ++k)
    {
      const auto it = edge_faces_.find(edge_key(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]));
      if(it != edge_faces_.end())
        --it->second;
    }
  }

  void remove_face(int f)
  {
    forget_face(f);
    face_alive_[static_cast<std::size_t>(f)] = 0;
    --alive_faces_;
    for(int v : faces_[static_cast<std::size_t>(f)])
      erase_value(vertex_faces_[static_cast<std::size_t>(v)], f);
  }

  std::vector<Triangle> faces_;
  std::vector<char> face_alive_;
  std::size_t alive_faces_ = 0;
  std::vector<std::vector<int> > vertex_faces_, neighbors_;
  std::vector<char> alive_;
  std::vector<int> parent_;
  std::unordered_map<std::uint64_t, int> edge_faces_;
  std::unordered_set<Face_key, Face_key_hash> face_set_;
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_COLLAPSIBLE_COMPLEX_H

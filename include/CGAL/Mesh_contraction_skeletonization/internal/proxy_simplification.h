// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Proxy simplification: a coarse level for large meshes (paper, Section 7, "Implementation Details")
//
// The paper solves the contraction on large models with a multigrid solver over a mesh hierarchy.
// Our take on that hierarchy is a two-level scheme: a mesh above `2 * target` vertices is simplified
// by half-edge collapses to about `target` vertices, the contraction and the surgery run on that proxy
// (their result is resolution independent by design, see geometry_contraction.h), and every input
// vertex follows the proxy vertex it was collapsed into. The refinement (Section 6) then runs on the
// full-resolution regions, so node positions and thickness use every input vertex.
//
// The simplification keeps the proxy a closed 2-manifold with the input's topology (so the skeleton
// keeps cycles = genus): a collapse (i -> j) must satisfy the link condition (every common neighbour
// of i and j spans a face with them, and the edge bounds exactly two faces), must not flip or
// degenerate a face, and must leave every component at least `minimum_component_size` vertices.
// Cost: the edge's squared length, shortest first, so the proxy keeps a uniform sampling like the
// meshes the contraction weights were designed for. (Garland-Heckbert quadrics, tried first, give an
// adaptive proxy with large flat triangles; on armadillo x4 it lost the tail and the ears: 11
// terminals instead of 17.) Vertices keep their input positions, so the proxy's vertices are a subset
// of the input's.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_PROXY_SIMPLIFICATION_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_PROXY_SIMPLIFICATION_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Collapsible_complex.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <cstddef>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// The coarse level: a mesh whose vertices are input vertices, and where each input vertex went.
struct Proxy_mesh
{
  Indexed_mesh mesh;                        // points: input positions of the kept vertices
  std::vector<int> proxy_of_vertex;         // input (canonical) vertex -> proxy vertex index
  std::vector<int> input_of_proxy;          // proxy vertex -> input (canonical) vertex index
  std::vector<std::pair<int, int> > collapses; // (source, target) in input indices, in order
};

constexpr std::size_t minimum_component_size = 8;

class Proxy_simplification
{
public:
  Proxy_simplification(const Indexed_mesh& mesh, std::size_t target)
    : mesh_(mesh), target_(target), complex_(mesh.faces, mesh.number_of_vertices())
  {
    const std::size_t n = mesh.number_of_vertices();
    const double diagonal = bounding_box_diagonal(mesh.points);
    const Eigen::RowVector3d centroid = n > 0 ? Eigen::RowVector3d(mesh.points.colwise().mean()) : Eigen::RowVector3d::Zero();
    points_.resize(mesh.points.rows(), 3);
    for(Eigen::Index i = 0; i < mesh.points.rows(); ++i)
      points_.row(i) = (mesh.points.row(i) - centroid) / (diagonal > 0. ? diagonal : 1.);

    // component sizes, so that no component is simplified below a tetrahedron-like remnant
    component_.assign(n, -1);
    std::vector<int> stack;
    for(std::size_t s = 0; s < n; ++s)
    {
      if(component_[s] >= 0)
        continue;
      const int id = static_cast<int>(component_size_.size());
      component_size_.push_back(0);
      stack.push_back(static_cast<int>(s));
      component_[s] = id;
      while(!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        ++component_size_[static_cast<std::size_t>(id)];
        for(int w : complex_.neighbors(v))
          if(component_[static_cast<std::size_t>(w)] < 0)
          {
            component_[static_cast<std::size_t>(w)] = id;
            stack.push_back(w);
          }
      }
    }
  }

  Proxy_mesh run()
  {
    std::size_t alive = mesh_.number_of_vertices();
    for(std::size_t i = 0; i < alive; ++i)
      for(int j : complex_.neighbors(static_cast<int>(i)))
        push(static_cast<int>(i), j);

    while(alive > target_ && !queue_.empty())
    {
      const Entry e = queue_.top();
      queue_.pop();
      if(!complex_.is_alive(e.source) || !complex_.is_alive(e.target))
        continue;
      if(!is_valid_collapse(e.source, e.target))
        continue;
      collapse(e.source, e.target);
      --alive;
    }
    return make_result();
  }

private:
  struct Entry
  {
    double cost;
    int source, target;
  };

  // an edge's length never changes (vertices keep their positions): entries never go stale
  void push(int i, int j)
  {
    queue_.push(Entry{(points_.row(i) - points_.row(j)).squaredNorm(), i, j});
  }

  bool is_valid_collapse(int i, int j)
  {
    if(component_size_[static_cast<std::size_t>(component_[static_cast<std::size_t>(i)])] <= minimum_component_size)
      return false;
    // link condition on a closed manifold: the edge bounds two faces, and the common neighbours are
    // exactly their two opposite vertices
    if(complex_.faces_on_edge(i, j) != 2)
      return false;
    common_.clear();
    complex_.common_neighbors(i, j, common_);
    if(common_.size() != 2)
      return false;
    for(int k : common_)
      if(!complex_.has_triangle(i, j, k))
        return false;
    // no face of i may flip or degenerate when i moves to v_j
    const Eigen::RowVector3d vj = mesh_.points.row(j);
    for(int f : complex_.incident_faces(i))
    {
      const Triangle& t = complex_.face(f);
      if(t[0] == j || t[1] == j || t[2] == j)
        continue;
      Eigen::RowVector3d p[3], q[3];
      for(int k = 0; k < 3; ++k)
      {
        p[k] = mesh_.points.row(t[static_cast<std::size_t>(k)]);
        q[k] = t[static_cast<std::size_t>(k)] == i ? vj : p[k];
      }
      const Eigen::RowVector3d before = (p[1] - p[0]).cross(p[2] - p[0]);
      const Eigen::RowVector3d after = (q[1] - q[0]).cross(q[2] - q[0]);
      const double longest = std::max({(q[1] - q[0]).squaredNorm(), (q[2] - q[1]).squaredNorm(), (q[0] - q[2]).squaredNorm()});
      // the new face must keep its orientation and not become a sliver (height >= 1e-3 longest edge)
      if(!(before.dot(after) > 0.) || !(after.norm() > 1e-3 * longest))
        return false;
    }
    return true;
  }

  void collapse(int i, int j)
  {
    std::vector<int> old_j_neighbors = complex_.neighbors(j);
    std::sort(old_j_neighbors.begin(), old_j_neighbors.end());
    const std::vector<int> old_neighbors = complex_.collapse(i, j);
    collapses_.emplace_back(i, j);
    --component_size_[static_cast<std::size_t>(component_[static_cast<std::size_t>(j)])];
    // the edges (j, k) new to j need entries
    for(int k : old_neighbors)
      if(!std::binary_search(old_j_neighbors.begin(), old_j_neighbors.end(), k))
      {
        push(j, k);
        push(k, j);
      }
  }

  Proxy_mesh make_result()
  {
    Proxy_mesh proxy;
    const std::size_t n = mesh_.number_of_vertices();
    std::vector<int> index(n, -1);
    for(std::size_t i = 0; i < n; ++i)
      if(complex_.is_alive(static_cast<int>(i)))
      {
        index[i] = static_cast<int>(proxy.input_of_proxy.size());
        proxy.input_of_proxy.push_back(static_cast<int>(i));
      }
    proxy.mesh.points.resize(static_cast<Eigen::Index>(proxy.input_of_proxy.size()), 3);
    for(std::size_t p = 0; p < proxy.input_of_proxy.size(); ++p)
      proxy.mesh.points.row(static_cast<Eigen::Index>(p)) = mesh_.points.row(proxy.input_of_proxy[p]);
    for(std::size_t f = 0; f < complex_.face_capacity(); ++f)
      if(complex_.is_face_alive(static_cast<int>(f)))
      {
        const Triangle& t = complex_.face(static_cast<int>(f));
        proxy.mesh.faces.push_back({index[static_cast<std::size_t>(t[0])], index[static_cast<std::size_t>(t[1])],
                                    index[static_cast<std::size_t>(t[2])]});
      }
    // indices are increasing in the input's canonical order, so the proxy is canonical too
    std::sort(proxy.mesh.faces.begin(), proxy.mesh.faces.end());
    proxy.proxy_of_vertex.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      proxy.proxy_of_vertex[i] = index[static_cast<std::size_t>(complex_.representative(static_cast<int>(i)))];
    proxy.collapses = std::move(collapses_);
    return proxy;
  }

  const Indexed_mesh& mesh_;
  std::size_t target_;
  Collapsible_complex complex_;
  Positions points_;
  std::vector<int> component_;
  std::vector<std::size_t> component_size_;
  std::vector<int> common_;
  std::priority_queue<Entry, std::vector<Entry>, Collapse_entry_greater> queue_;
  std::vector<std::pair<int, int> > collapses_;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_PROXY_SIMPLIFICATION_H

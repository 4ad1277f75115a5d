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
// flatten a face into a sliver (`smallest_face_height`), and must leave every component at least
// `minimum_component_size` vertices.
// Cost: the edge's squared length divided by h_i h_j, shortest first, with h the mean length of a
// vertex's edges in the input. So the proxy keeps the input's sampling density, coarsened by the same
// factor everywhere: where the input is 4 times denser (a hand or a face modelled finer than the
// torso), the proxy is too. On a uniform scan this is the plain shortest-edge order. Why: the
// contraction and the surgery on the proxy then see what they see at full resolution, only coarser.
// A uniform proxy (the squared length alone) loses the small parts that the input sampled finely: on
// man subdivided to 70k vertices it found 20 terminals where the direct solve finds 27, this cost 26.
// Garland-Heckbert quadrics give large flat triangles that lose tails and ears. Vertices keep their input positions, so the proxy's vertices are a subset of the
// input's.
//
// Thin parts: a proxy of 20000 vertices can have edges too long for a finger (the squared length
// alone, man x4: 15-16 terminals where the direct solve finds 27-30). With `thickness_aware`, the
// simplification first runs with the cost above down to `thickness_stage_factor * target` vertices,
// measures the local diameter t there (the chord along each vertex's inward normal, ray casting,
// smoothed over two one-rings), and
// then goes on with the cost divided by s_i s_j, s = clamp(t / (K l), 1/8, 1): K = 4 and l the edge
// length of a uniform proxy of `target` vertices (equilateral triangles of the same total area).
// Parts thicker than K l keep the first stage's cost; a thinner tube keeps edges of about t / K, i.e. about
// pi K = 12 edges around its circumference, down to 1/8 of l (a spike thinner than that is not worth
// the vertices it would take from the rest). The scale is absolute (K l), not relative to a median
// thickness, so that a thick torso is not coarsened for the sake of thin limbs.
// The first stage is the same as without this stage, and the diameters are measured on the
// 4 * target vertex mesh, not the input, so that the rays cost the same (about 0.5 s with their
// search tree) at any size; the second stage then starts from a sorted list instead of a large heap,
// which pays part of it back (simplification at 416k vertices: 0.23 s more than without it).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_PROXY_SIMPLIFICATION_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_PROXY_SIMPLIFICATION_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Collapsible_complex.h> // queue order, collapse_root, erase_value
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Inside_oracle.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/cotangent_laplacian.h> // face_areas

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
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
constexpr std::size_t thickness_stage_factor = 4;
constexpr double thin_part_edges_per_diameter = 4.;  // K above
constexpr double smallest_thin_part_scale = 1. / 8.;
// Height over longest edge below which a collapse may not flatten a face (equilateral: 0.87). Why:
// on a long thin tube collapses along the tube, which the flip test lets pass, make slivers of high
// valence; their cotangent Laplacian hardly contracts the tube, and its skeleton gets spurious
// terminals (a helix of 128000 vertices: 10 terminals instead of 2). 0.2 keeps every angle of that
// proxy below 150 degrees.
constexpr double smallest_face_height = 0.2;
// The flip test's own bound (the only one before `smallest_face_height`), and the floor of its
// relaxation.
constexpr double sliver_face_height = 1e-3;

/// The local diameter at every vertex: the length of the chord from the vertex along its inward
/// vertex normal, averaged twice over the one-ring (a single ray is noisy: it may hit a nearby bump);
/// -1 where no chord was found in the vertex's two-ring.
inline std::vector<double> local_diameters(const Indexed_mesh& mesh)
{
  const std::size_t n = mesh.number_of_vertices();
  std::vector<double> diameter(n, -1.);
  {
    const Inside_oracle oracle(mesh, false);
    for(std::size_t v = 0; v < n; ++v)
    {
      Eigen::RowVector3d middle;
      if(oracle.inside_point_from_vertex(static_cast<int>(v), middle))
        diameter[v] = 2. * (middle - mesh.points.row(static_cast<Eigen::Index>(v))).norm();
    }
  }
  std::vector<double> sum(n), count(n);
  for(int round = 0; round < 2; ++round)
  {
    std::fill(sum.begin(), sum.end(), 0.);
    std::fill(count.begin(), count.end(), 0.);
    // over the faces: a vertex and each neighbour count once per face they share (twice on a
    // closed manifold), the vertex itself once per face
    for(const Triangle& t : mesh.faces)
      for(int a : t)
        for(int b : t)
          if(diameter[static_cast<std::size_t>(b)] >= 0.)
          {
            sum[static_cast<std::size_t>(a)] += diameter[static_cast<std::size_t>(b)];
            count[static_cast<std::size_t>(a)] += 1.;
          }
    for(std::size_t v = 0; v < n; ++v)
      diameter[v] = count[v] > 0. ? sum[v] / count[v] : -1.;
  }
  return diameter;
}

// The proxy's input is a validated closed 2-manifold and every collapse keeps it one, so the
// simplification keeps its own light connectivity (per-vertex face lists, no hash tables): the
// general Collapsible_complex, which the surgery needs for the non-manifold complexes it creates,
// made this step 6 s of the 8 s contraction at 416k vertices. Same queue, same rules and hence the
// same proxy as with the general complex.
class Proxy_simplification
{
public:
  Proxy_simplification(const Indexed_mesh& mesh, std::size_t target, bool thickness_aware)
    : mesh_(mesh), target_(target), thickness_aware_(thickness_aware), faces_(mesh.faces), face_alive_(mesh.faces.size(), 1),
      vertex_faces_(mesh.number_of_vertices()), alive_(mesh.number_of_vertices(), 1),
      parent_(mesh.number_of_vertices()), mark_(mesh.number_of_vertices(), 0)
  {
    const std::size_t n = mesh.number_of_vertices();
    for(std::size_t f = 0; f < faces_.size(); ++f)
      for(int v : faces_[f])
        vertex_faces_[static_cast<std::size_t>(v)].push_back(static_cast<int>(f));
    for(std::size_t i = 0; i < n; ++i)
      parent_[i] = static_cast<int>(i);
    const double diagonal = bounding_box_diagonal(mesh.points);
    const Eigen::RowVector3d centroid = n > 0 ? Eigen::RowVector3d(mesh.points.colwise().mean()) : Eigen::RowVector3d::Zero();
    points_.resize(mesh.points.rows(), 3);
    for(Eigen::Index i = 0; i < mesh.points.rows(); ++i)
      points_.row(i) = (mesh.points.row(i) - centroid) / (diagonal > 0. ? diagonal : 1.);

    // component sizes, so that no component is simplified below a tetrahedron-like remnant
    component_.assign(n, -1);
    std::vector<int> stack, ring;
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
        neighbors(v, ring);
        for(int w : ring)
          if(component_[static_cast<std::size_t>(w)] < 0)
          {
            component_[static_cast<std::size_t>(w)] = id;
            stack.push_back(w);
          }
      }
    }

    // The input's local spacing: the mean length of each vertex's edges (a vertex whose edges all
    // have length 0 takes the mean over the mesh).
    input_spacing_.assign(n, 0.);
    double total = 0.;
    std::size_t counted = 0;
    for(std::size_t v = 0; v < n; ++v)
    {
      neighbors(static_cast<int>(v), ring);
      double sum = 0.;
      for(int w : ring)
        sum += (points_.row(static_cast<Eigen::Index>(v)) - points_.row(w)).norm();
      if(!ring.empty() && sum > 0.)
      {
        input_spacing_[v] = sum / static_cast<double>(ring.size());
        total += input_spacing_[v];
        ++counted;
      }
    }
    const double mean_spacing = counted > 0 ? total / static_cast<double>(counted) : 1.;
    for(double& h : input_spacing_)
      if(!(h > 0.))
        h = mean_spacing;
  }

  Proxy_mesh run()
  {
    alive_count_ = mesh_.number_of_vertices();
    if(!thickness_aware_)
      collapse_relaxing_down_to(target_);
    else
    {
      collapse_relaxing_down_to(std::max(target_, thickness_stage_factor * target_));
      if(alive_count_ > target_)
      {
        scale_by_thickness();
        collapse_relaxing_down_to(target_);
      }
    }
    return make_result();
  }

private:
  struct Entry
  {
    double cost;
    int source, target;
  };
  typedef std::priority_queue<Entry, std::vector<Entry>, Collapse_entry_greater> Queue;

  // `collapse_down_to(limit)`; where it stops short of the limit because every collapse left would
  // flatten a face below `face_height_` (a mesh whose faces are slivers already: a tube of 24
  // vertices around and rings 6.5 times closer than that stopped at 480000 vertices, and its
  // contraction at full resolution took 4 times as long), the bound is halved and the collapses go
  // on, down to `sliver_face_height`.
  void collapse_relaxing_down_to(std::size_t limit)
  {
    collapse_down_to(limit);
    while(alive_count_ > limit && face_height_ > sliver_face_height)
    {
      face_height_ = std::max(sliver_face_height, 0.5 * face_height_);
      collapse_down_to(limit);
    }
  }

  // Collapses edges, cheapest first, until at most `limit` vertices are alive or no collapse is valid.
  void collapse_down_to(std::size_t limit)
  {
    // Costs never change, so the initial edges are sorted once and only the edges that collapses
    // create go through a heap; taking the smaller of the two heads gives the order of a single
    // priority queue (a heap of all 2.5M entries at 416k vertices spent 0.7 s in cache misses).
    // Both directions of an edge have the same cost, and the order (cost, source, target) puts the
    // one from the smaller index first. So an edge enters the order once, in that direction; only if
    // that collapse is refused does the other direction enter the heap, which gives it back exactly
    // when a list of both directions would have reached it (after an accepted collapse the other
    // direction would have been skipped: its target is gone). The same proxy as listing both
    // directions, with half the entries to sort and sift (simplification at 416k: 2.0 s -> 1.6 s).
    // The initial edges: each taken from the face in which it runs from the smaller index to the
    // larger (on a closed surface from a halfedge graph there is exactly one such face).
    const Collapse_entry_greater greater;
    const auto before = [&greater](const Entry& a, const Entry& b) { return greater(b, a); };
    // A later call (with new costs) starts from the edges of the current mesh and an empty heap.
    queue_ = Queue();
    std::vector<Entry> initial;
    initial.reserve(faces_.size() * 3 / 2);
    for(std::size_t f = 0; f < faces_.size(); ++f)
    {
      if(!face_alive_[f])
        continue;
      const Triangle& t = faces_[f];
      for(std::size_t k = 0; k < 3; ++k)
        if(t[k] < t[(k + 1) % 3])
          initial.push_back(entry(t[k], t[(k + 1) % 3]));
    }
    std::sort(initial.begin(), initial.end(), before);
    std::size_t next_initial = 0;
    while(alive_count_ > limit && (next_initial < initial.size() || !queue_.empty()))
    {
      Entry e;
      if(queue_.empty() || (next_initial < initial.size() && !greater(initial[next_initial], queue_.top())))
        e = initial[next_initial++];
      else
      {
        e = queue_.top();
        queue_.pop();
      }
      if(!alive_[static_cast<std::size_t>(e.source)] || !alive_[static_cast<std::size_t>(e.target)])
        continue;
      if(!is_valid_collapse(e.source, e.target))
      {
        if(e.source < e.target)
          queue_.push(Entry{e.cost, e.target, e.source});
        continue;
      }
      collapse(e.source, e.target);
      --alive_count_;
    }
  }

  // The second stage's costs (see the top of this file): the local diameters of the current mesh.
  void scale_by_thickness()
  {
    Indexed_mesh current;
    std::vector<int> input_of_current, index;
    current_mesh(current, input_of_current, index);
    const std::vector<double> diameter = local_diameters(current);
    std::vector<double> areas;
    face_areas(current.faces, current.points, areas);
    const double area = std::accumulate(areas.begin(), areas.end(), 0.);
    const double uniform_edge = std::sqrt(2. * area / (std::sqrt(3.) * static_cast<double>(target_)));
    const double thin = thin_part_edges_per_diameter * uniform_edge;
    scale_.assign(mesh_.number_of_vertices(), 1.);
    for(std::size_t p = 0; p < input_of_current.size(); ++p)
      if(diameter[p] >= 0. && thin > 0.)
        scale_[static_cast<std::size_t>(input_of_current[p])] =
          std::clamp(diameter[p] / thin, smallest_thin_part_scale, 1.);
  }

  // Vertices keep their positions and the scales are fixed within a stage: entries never go stale.
  // (Points are in the canonical frame divided by the diagonal, where the diameters are measured in
  // input units: only their ratio to the uniform edge length matters.)
  Entry entry(int i, int j) const
  {
    double cost = (points_.row(i) - points_.row(j)).squaredNorm()
                / (input_spacing_[static_cast<std::size_t>(i)] * input_spacing_[static_cast<std::size_t>(j)]);
    if(!scale_.empty())
      cost /= scale_[static_cast<std::size_t>(i)] * scale_[static_cast<std::size_t>(j)];
    return Entry{cost, i, j};
  }

  static bool contains(const Triangle& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }

  // the neighbours of v (each once), from its faces: on a closed manifold every edge bounds a face
  void neighbors(int v, std::vector<int>& out)
  {
    out.clear();
    ++stamp_;
    for(int f : vertex_faces_[static_cast<std::size_t>(v)])
      for(int w : faces_[static_cast<std::size_t>(f)])
        if(w != v && mark_[static_cast<std::size_t>(w)] != stamp_)
        {
          mark_[static_cast<std::size_t>(w)] = stamp_;
          out.push_back(w);
        }
  }

  bool is_valid_collapse(int i, int j)
  {
    if(component_size_[static_cast<std::size_t>(component_[static_cast<std::size_t>(i)])] <= minimum_component_size)
      return false;
    // link condition on a closed manifold: the edge bounds two faces, and the common neighbours are
    // exactly their two opposite vertices
    int on_edge = 0;
    for(int f : vertex_faces_[static_cast<std::size_t>(i)])
      if(contains(faces_[static_cast<std::size_t>(f)], j))
        ++on_edge;
    if(on_edge != 2)
      return false;
    neighbors(j, ring_j_);
    neighbors(i, ring_i_);
    ++stamp_;
    for(int k : ring_j_)
      mark_[static_cast<std::size_t>(k)] = stamp_;
    int common = 0;
    for(int k : ring_i_)
      if(k != j && mark_[static_cast<std::size_t>(k)] == stamp_)
      {
        ++common;
        bool spans_a_face = false;
        for(int f : vertex_faces_[static_cast<std::size_t>(i)])
          spans_a_face = spans_a_face || (contains(faces_[static_cast<std::size_t>(f)], j) && contains(faces_[static_cast<std::size_t>(f)], k));
        if(!spans_a_face)
          return false;
      }
    if(common != 2)
      return false;
    // no face of i may flip or degenerate when i moves to v_j
    const Eigen::RowVector3d vj = mesh_.points.row(j);
    const auto longest_squared_edge = [](const Eigen::RowVector3d* x) {
      return std::max({(x[1] - x[0]).squaredNorm(), (x[2] - x[1]).squaredNorm(), (x[0] - x[2]).squaredNorm()});
    };
    for(int f : vertex_faces_[static_cast<std::size_t>(i)])
    {
      const Triangle& t = faces_[static_cast<std::size_t>(f)];
      if(contains(t, j))
        continue;
      Eigen::RowVector3d p[3], q[3];
      for(int k = 0; k < 3; ++k)
      {
        p[k] = mesh_.points.row(t[static_cast<std::size_t>(k)]);
        q[k] = t[static_cast<std::size_t>(k)] == i ? vj : p[k];
      }
      const Eigen::RowVector3d before = (p[1] - p[0]).cross(p[2] - p[0]);
      const Eigen::RowVector3d after = (q[1] - q[0]).cross(q[2] - q[0]);
      // the new face must keep its orientation, and its height must stay at least `face_height_`
      // times its longest edge unless it was flatter before (|a x b| / longest^2 is height / longest
      // edge)
      const double height = after.norm() / longest_squared_edge(q);
      if(!(before.dot(after) > 0.) || !(height > sliver_face_height)
         || !(height >= face_height_ || height >= before.norm() / longest_squared_edge(p)))
        return false;
    }
    return true;
  }

  // Half-edge collapse i -> j: the two faces on edge (i, j) disappear, i's other faces get j.
  void collapse(int i, int j)
  {
    // ring_i_ and ring_j_ still hold the rings computed by is_valid_collapse(i, j)
    ++stamp_;
    for(int k : ring_j_)
      mark_[static_cast<std::size_t>(k)] = stamp_;
    std::vector<int>& faces_of_j = vertex_faces_[static_cast<std::size_t>(j)];
    for(int f : vertex_faces_[static_cast<std::size_t>(i)])
    {
      Triangle& t = faces_[static_cast<std::size_t>(f)];
      if(contains(t, j))
      {
        face_alive_[static_cast<std::size_t>(f)] = 0;
        for(int v : t)
          if(v != i)
            erase_value(vertex_faces_[static_cast<std::size_t>(v)], f);
        continue;
      }
      for(int& v : t)
        if(v == i)
          v = j;
      faces_of_j.push_back(f);
    }
    vertex_faces_[static_cast<std::size_t>(i)].clear();
    vertex_faces_[static_cast<std::size_t>(i)].shrink_to_fit();
    alive_[static_cast<std::size_t>(i)] = 0;
    parent_[static_cast<std::size_t>(i)] = j;
    collapses_.emplace_back(i, j);
    --component_size_[static_cast<std::size_t>(component_[static_cast<std::size_t>(j)])];
    // the edges (j, k) new to j need an entry, from the smaller index (see run())
    for(int k : ring_i_)
      if(k != j && mark_[static_cast<std::size_t>(k)] != stamp_)
        queue_.push(entry(std::min(j, k), std::max(j, k)));
  }

  // The alive vertices (in increasing input order, so the mesh stays canonical) and faces; `index`:
  // input vertex -> its index here, -1 if collapsed.
  void current_mesh(Indexed_mesh& mesh, std::vector<int>& input_of_current, std::vector<int>& index) const
  {
    const std::size_t n = mesh_.number_of_vertices();
    index.assign(n, -1);
    input_of_current.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(alive_[i])
      {
        index[i] = static_cast<int>(input_of_current.size());
        input_of_current.push_back(static_cast<int>(i));
      }
    mesh.points.resize(static_cast<Eigen::Index>(input_of_current.size()), 3);
    for(std::size_t p = 0; p < input_of_current.size(); ++p)
      mesh.points.row(static_cast<Eigen::Index>(p)) = mesh_.points.row(input_of_current[p]);
    mesh.faces.clear();
    for(std::size_t f = 0; f < faces_.size(); ++f)
      if(face_alive_[f])
      {
        const Triangle& t = faces_[f];
        mesh.faces.push_back({index[static_cast<std::size_t>(t[0])], index[static_cast<std::size_t>(t[1])],
                              index[static_cast<std::size_t>(t[2])]});
      }
    std::sort(mesh.faces.begin(), mesh.faces.end());
  }

  Proxy_mesh make_result()
  {
    Proxy_mesh proxy;
    std::vector<int> index;
    current_mesh(proxy.mesh, proxy.input_of_proxy, index);
    const std::size_t n = mesh_.number_of_vertices();
    proxy.proxy_of_vertex.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      proxy.proxy_of_vertex[i] = index[static_cast<std::size_t>(collapse_root(parent_, static_cast<int>(i)))];
    proxy.collapses = std::move(collapses_);
    return proxy;
  }

  const Indexed_mesh& mesh_;
  std::size_t target_;
  bool thickness_aware_;
  std::size_t alive_count_ = 0;
  double face_height_ = smallest_face_height; // relaxed where the simplification stalls
  std::vector<double> input_spacing_; // per input vertex: the mean length of its input edges
  std::vector<double> scale_;  // per input vertex, in the second stage (empty: no thin-part stage)
  std::vector<Triangle> faces_;
  std::vector<char> face_alive_;
  std::vector<std::vector<int> > vertex_faces_;
  std::vector<char> alive_;
  std::vector<int> parent_;
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
  Positions points_;
  std::vector<int> component_;
  std::vector<std::size_t> component_size_;
  std::vector<int> ring_i_, ring_j_;
  Queue queue_;
  std::vector<std::pair<int, int> > collapses_;
};

/// The positions of the proxy's vertices in a contraction of the full mesh (`full`: one row per
/// input vertex), for the surgery on the proxy after a contraction at full resolution.
inline Positions proxy_positions(const Proxy_mesh& proxy, const Positions& full)
{
  Positions result(static_cast<Eigen::Index>(proxy.input_of_proxy.size()), 3);
  for(std::size_t p = 0; p < proxy.input_of_proxy.size(); ++p)
    result.row(static_cast<Eigen::Index>(p)) = full.row(static_cast<Eigen::Index>(proxy.input_of_proxy[p]));
  return result;
}

/// Every input vertex at the contracted position of the proxy vertex it was collapsed into (`coarse`:
/// one row per proxy vertex).
inline void prolongate_positions(const Proxy_mesh& proxy, const Positions& coarse, Positions& fine)
{
  fine.resize(static_cast<Eigen::Index>(proxy.proxy_of_vertex.size()), 3);
  for(std::size_t i = 0; i < proxy.proxy_of_vertex.size(); ++i)
    fine.row(static_cast<Eigen::Index>(i)) = coarse.row(proxy.proxy_of_vertex[i]);
}

/// Regions of proxy vertices (`regions[k]`: the proxy vertices of node k) replaced by the input
/// vertices collapsed into them, in increasing input order.
inline void regions_to_input_vertices(const Proxy_mesh& proxy, std::vector<std::vector<int> >& regions)
{
  std::vector<int> node_of_proxy(proxy.input_of_proxy.size(), -1);
  for(std::size_t k = 0; k < regions.size(); ++k)
  {
    for(int p : regions[k])
      node_of_proxy[static_cast<std::size_t>(p)] = static_cast<int>(k);
    regions[k].clear();
  }
  for(std::size_t i = 0; i < proxy.proxy_of_vertex.size(); ++i)
    regions[static_cast<std::size_t>(node_of_proxy[static_cast<std::size_t>(proxy.proxy_of_vertex[i])])]
      .push_back(static_cast<int>(i));
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_PROXY_SIMPLIFICATION_H

// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Connectivity surgery (paper, Section 5, equations 4 to 8)
//
// Greedy half-edge collapses (i -> j: i merges into j, which keeps its contracted position) on the
// contracted mesh's connectivity until no face is left. What survives is a 1D graph: the skeleton.
//
// - Topology: a collapse (i -> j) is refused when i and j have a common neighbour k with no face
//   (i, j, k) and an edge (i, k) or (j, k) without faces: such a collapse would close a tunnel (see
//   `closes_tunnel()` for how and why this refines the paper's rule). The result keeps one connected
//   graph per mesh component, with as many independent cycles as the component's genus.
// - Cost (8): F(i, j) = w_a F_a(i, j) + w_b F_b(i, j)
//     shape (4-6): each edge (i, j) has K_ij, with p^T K_ij^T K_ij p the squared distance from p to the
//       edge's line; Q_i = sum over edges of K_ij^T K_ij, accumulated Q_j <- Q_i + Q_j on collapse.
//       F_a(i, j) = F_i(v_j) + F_j(v_j): the error at the collapsed position v_j. (The printed
//       equation (6) reads F_i(v_j) + F_j(v_i), but the text after it - "the sum of squared distances
//       from the collapsed position v_j to the adjacent edges of vertices i and j" - and the QEM it
//       follows evaluate both quadrics at v_j; we follow the text.)
//     sampling (7): F_b(i, j) = |v_i - v_j| * sum_{(i,k) in current edges} |v_i - v_k|.
// - Exact priority updates with version stamps: a queue entry is valid only while the quantities its
//   cost was computed from (Q and the edge set of the source, Q of the target) are unchanged.
// - Determinism: ties in cost are broken by (source, target) index, never by addresses or hashing;
//   indices are canonical (see Indexed_mesh.h), so the result does not depend on the input's order.
// Costs are computed on positions translated to their centroid and divided by the bounding-box
// diagonal, so the homogeneous quadrics stay accurate for meshes far from the origin; the ordering is
// unchanged by that similarity.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CONNECTIVITY_SURGERY_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CONNECTIVITY_SURGERY_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Weights of the surgery cost (8). Paper: w_a = 1, w_b = 0.1.
struct Surgery_parameters
{
  double shape_weight = 1.;    // w_a
  double sampling_weight = 0.1; // w_b
};

/// What the surgery produces, in canonical vertex indices.
struct Surgery_result
{
  std::vector<int> node_of_vertex;            // vertex -> the surviving vertex it was collapsed into
  std::vector<int> survivors;                 // surviving vertices, increasing
  std::vector<std::pair<int, int> > edges;    // skeleton edges between survivors, (a < b), sorted
  std::vector<std::pair<int, int> > collapses; // (source, target), in the order they were done
  std::size_t forced_collapses = 0;           // collapses that had to break the tunnel rule
};

/// Symmetric 4x4 quadric stored as its upper triangle: q00 q01 q02 q03 q11 q12 q13 q22 q23 q33.
typedef std::array<double, 10> Quadric;

/// Adds K^T K for the line through `p` with unit direction `a` (equation 4: K = [[a]_x | -a x p]).
inline void add_line_quadric(Quadric& q, const Eigen::RowVector3d& a, const Eigen::RowVector3d& p)
{
  const Eigen::RowVector3d b = a.cross(p);
  // rows of K (3 x 4)
  const double k[3][4] = {{0., -a(2), a(1), -b(0)}, {a(2), 0., -a(0), -b(1)}, {-a(1), a(0), 0., -b(2)}};
  int slot = 0;
  for(int r = 0; r < 4; ++r)
    for(int c = r; c < 4; ++c, ++slot)
      q[static_cast<std::size_t>(slot)] += k[0][r] * k[0][c] + k[1][r] * k[1][c] + k[2][r] * k[2][c];
}

/// p^T Q p for homogeneous p = (x, y, z, 1) (equation 5).
inline double evaluate_quadric(const Quadric& q, const Eigen::RowVector3d& p)
{
  const double x = p(0), y = p(1), z = p(2);
  return q[0] * x * x + 2. * q[1] * x * y + 2. * q[2] * x * z + 2. * q[3] * x
       + q[4] * y * y + 2. * q[5] * y * z + 2. * q[6] * y
       + q[7] * z * z + 2. * q[8] * z + q[9];
}

/// The surgery on a closed triangle mesh `faces` with contracted positions `contracted`.
class Connectivity_surgery
{
public:
  Connectivity_surgery(const std::vector<Triangle>& faces, const Positions& contracted,
                       const Surgery_parameters& parameters)
    : parameters_(parameters)
  {
    const std::size_t n = static_cast<std::size_t>(contracted.rows());
    const double diagonal = bounding_box_diagonal(contracted);
    const Eigen::RowVector3d centroid = n > 0 ? Eigen::RowVector3d(contracted.colwise().mean()) : Eigen::RowVector3d::Zero();
    points_ = contracted;
    for(std::size_t i = 0; i < n; ++i)
      points_.row(static_cast<Eigen::Index>(i)) = (contracted.row(static_cast<Eigen::Index>(i)) - centroid) / (diagonal > 0. ? diagonal : 1.);

    faces_ = faces;
    face_alive_.assign(faces.size(), 1);
    alive_faces_ = faces.size();
    vertex_faces_.assign(n, {});
    neighbors_.assign(n, {});
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(int v : faces[f])
        vertex_faces_[static_cast<std::size_t>(v)].push_back(static_cast<int>(f));
    for(const auto& e : unique_edges(faces))
    {
      neighbors_[static_cast<std::size_t>(e.first)].push_back(e.second);
      neighbors_[static_cast<std::size_t>(e.second)].push_back(e.first);
    }

    // === Equation (5): initial quadric of each vertex from its incident edges
    quadrics_.assign(n, Quadric{});
    for(std::size_t i = 0; i < n; ++i)
      for(int j : neighbors_[i])
      {
        const Eigen::RowVector3d d = points_.row(j) - points_.row(static_cast<Eigen::Index>(i));
        const double length = d.norm();
        if(length > 1e-300) // a zero-length edge has no line; it adds no error
          add_line_quadric(quadrics_[i], d / length, points_.row(static_cast<Eigen::Index>(i)));
      }

    alive_.assign(n, 1);
    parent_.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      parent_[i] = static_cast<int>(i);
    edge_length_sum_.assign(n, 0.);
    for(std::size_t i = 0; i < n; ++i)
      update_edge_length_sum(static_cast<int>(i));
    out_version_.assign(n, 0);
    quadric_version_.assign(n, 0);
    mark_.assign(n, 0);
  }

  Surgery_result run()
  {
    for(std::size_t i = 0; i < neighbors_.size(); ++i)
      push_out_edges(static_cast<int>(i));

    while(alive_faces_ > 0)
    {
      if(queue_.empty())
      {
        // No allowed collapse is left but faces remain: collapse the cheapest edge of the first
        // remaining face regardless of the tunnel rule, and count it (never seen on our test data).
        force_one_collapse();
        continue;
      }
      const Entry e = queue_.top();
      queue_.pop();
      if(!is_current(e) || !has_face(e.source, e.target) || closes_tunnel(e.source, e.target))
        continue;
      collapse(e.source, e.target);
    }
    return make_result();
  }

private:
  struct Entry
  {
    double cost;
    int source, target;
    unsigned out_version, quadric_version;
  };
  struct Entry_greater // min-heap on (cost, source, target)
  {
    bool operator()(const Entry& a, const Entry& b) const
    {
      if(a.cost != b.cost)
        return a.cost > b.cost;
      if(a.source != b.source)
        return a.source > b.source;
      return a.target > b.target;
    }
  };

  // === Equation (8) = w_a (6) + w_b (7)
  double cost(int i, int j) const
  {
    const Eigen::RowVector3d vj = points_.row(j);
    const double shape = evaluate_quadric(quadrics_[static_cast<std::size_t>(i)], vj)
                       + evaluate_quadric(quadrics_[static_cast<std::size_t>(j)], vj);
    const double sampling = (points_.row(i) - vj).norm() * edge_length_sum_[static_cast<std::size_t>(i)];
    return parameters_.shape_weight * std::max(0., shape) + parameters_.sampling_weight * sampling;
  }

  bool is_current(const Entry& e) const
  {
    return alive_[static_cast<std::size_t>(e.source)] && alive_[static_cast<std::size_t>(e.target)]
        && out_version_[static_cast<std::size_t>(e.source)] == e.out_version
        && quadric_version_[static_cast<std::size_t>(e.target)] == e.quadric_version;
  }

  void push(int i, int j)
  {
    queue_.push(Entry{cost(i, j), i, j, out_version_[static_cast<std::size_t>(i)],
                      quadric_version_[static_cast<std::size_t>(j)]});
  }

  void push_out_edges(int i)
  {
    for(int j : neighbors_[static_cast<std::size_t>(i)])
      if(has_face(i, j))
        push(i, j);
  }

  void update_edge_length_sum(int i)
  {
    double sum = 0.;
    for(int k : neighbors_[static_cast<std::size_t>(i)])
      sum += (points_.row(i) - points_.row(k)).norm();
    edge_length_sum_[static_cast<std::size_t>(i)] = sum;
  }

  bool face_contains(int f, int v) const
  {
    const Triangle& t = faces_[static_cast<std::size_t>(f)];
    return t[0] == v || t[1] == v || t[2] == v;
  }

  bool has_face(int i, int j) const
  {
    for(int f : vertex_faces_[static_cast<std::size_t>(i)])
      if(face_contains(f, j))
        return true;
    return false;
  }

  // The tunnel rule of Section 5, in the form we use: refuse (i -> j) if a common neighbour k has no
  // face (i, j, k) *and* at least one of the edges (i, k), (j, k) has no face left.
  //
  // Why not the paper's literal rule (refuse whenever (i, j, k) is not a face): a contracted tube's
  // cross-section rings shrink by cheap collapses to hollow triangles (a, b, c) that are not faces;
  // the literal rule then forbids every collapse inside the ring, the tube can only shrink along
  // its axis, and a whole limb ends as one node (we measured 2 nodes for the elephant, with 8 forced
  // collapses that broke its genus). Merging (i, k) into (j, k) kills the cycle i-j-k. While both
  // edges still carry faces, that cycle runs through the not-yet-collapsed surface and is a
  // cross-section (it must die for the result to be 1D); once an edge is bare it belongs to the 1D
  // skeleton, and the cycle may be a tunnel: that collapse is refused. Measured on CGAL's data set:
  // cycles = genus for eight (2), knot (1), elk (1), elephant (3), bones (26 components, 0), with no
  // forced collapse.
  bool closes_tunnel(int i, int j)
  {
    ++stamp_;
    for(int k : neighbors_[static_cast<std::size_t>(j)])
      mark_[static_cast<std::size_t>(k)] = stamp_;
    const unsigned common = stamp_;
    ++stamp_; // second stamp: third vertices of the faces (i, j, *)
    for(int f : vertex_faces_[static_cast<std::size_t>(i)])
      if(face_contains(f, j))
        for(int k : faces_[static_cast<std::size_t>(f)])
          if(k != i && k != j)
            mark_[static_cast<std::size_t>(k)] = stamp_;
    for(int k : neighbors_[static_cast<std::size_t>(i)])
      if(k != j && mark_[static_cast<std::size_t>(k)] == common && (!has_face(i, k) || !has_face(j, k)))
        return true;
    return false;
  }

  void remove_face(int f)
  {
    face_alive_[static_cast<std::size_t>(f)] = 0;
    --alive_faces_;
    for(int v : faces_[static_cast<std::size_t>(f)])
      erase_value(vertex_faces_[static_cast<std::size_t>(v)], f);
  }

  static void erase_value(std::vector<int>& list, int value)
  {
    const auto it = std::find(list.begin(), list.end(), value);
    if(it != list.end())
    {
      *it = list.back();
      list.pop_back();
    }
  }

  bool has_same_face(int j, const Triangle& t, int except) const
  {
    Triangle sorted_t = t;
    std::sort(sorted_t.begin(), sorted_t.end());
    for(int g : vertex_faces_[static_cast<std::size_t>(j)])
    {
      if(g == except)
        continue;
      Triangle s = faces_[static_cast<std::size_t>(g)];
      std::sort(s.begin(), s.end());
      if(s == sorted_t)
        return true;
    }
    return false;
  }

  void collapse(int i, int j)
  {
    const std::vector<int> old_neighbors = neighbors_[static_cast<std::size_t>(i)];

    // faces: those on edge (i, j) disappear; the others get j instead of i (a duplicate of an
    // existing face of j is dropped: two faces on the same three vertices bound nothing)
    const std::vector<int> incident = vertex_faces_[static_cast<std::size_t>(i)];
    for(int f : incident)
    {
      if(face_contains(f, j))
      {
        remove_face(f);
        continue;
      }
      Triangle& t = faces_[static_cast<std::size_t>(f)];
      for(int& v : t)
        if(v == i)
          v = j;
      erase_value(vertex_faces_[static_cast<std::size_t>(i)], f);
      vertex_faces_[static_cast<std::size_t>(j)].push_back(f);
      if(has_same_face(j, t, f))
        remove_face(f);
    }

    // edges: (i, k) becomes (j, k)
    for(int k : old_neighbors)
    {
      if(k == j)
        continue;
      std::vector<int>& nk = neighbors_[static_cast<std::size_t>(k)];
      erase_value(nk, i);
      if(std::find(nk.begin(), nk.end(), j) == nk.end())
      {
        nk.push_back(j);
        neighbors_[static_cast<std::size_t>(j)].push_back(k);
      }
    }
    erase_value(neighbors_[static_cast<std::size_t>(j)], i);
    neighbors_[static_cast<std::size_t>(i)].clear();
    alive_[static_cast<std::size_t>(i)] = 0;
    parent_[static_cast<std::size_t>(i)] = j;
    collapses_.emplace_back(i, j);

    // Q_j <- Q_i + Q_j (Section 5, after equation 6)
    for(std::size_t s = 0; s < 10; ++s)
      quadrics_[static_cast<std::size_t>(j)][s] += quadrics_[static_cast<std::size_t>(i)][s];

    update_edge_length_sum(j);
    ++quadric_version_[static_cast<std::size_t>(j)];
    ++out_version_[static_cast<std::size_t>(j)];
    for(int k : old_neighbors)
      if(k != j)
      {
        update_edge_length_sum(k);
        ++out_version_[static_cast<std::size_t>(k)];
      }

    // new entries for every cost that changed: out of j, into j, out of i's former neighbours
    for(int x : neighbors_[static_cast<std::size_t>(j)])
      if(has_face(j, x))
      {
        push(j, x);
        push(x, j);
      }
    for(int k : old_neighbors)
      if(k != j)
        push_out_edges(k);
  }

  void force_one_collapse()
  {
    std::size_t f = 0;
    while(!face_alive_[f])
      ++f;
    const Triangle& t = faces_[f];
    int best_i = -1, best_j = -1;
    double best = 0.;
    for(int a = 0; a < 3; ++a)
      for(int b = 0; b < 3; ++b)
        if(a != b)
        {
          const double c = cost(t[static_cast<std::size_t>(a)], t[static_cast<std::size_t>(b)]);
          if(best_i < 0 || c < best)
          {
            best = c;
            best_i = t[static_cast<std::size_t>(a)];
            best_j = t[static_cast<std::size_t>(b)];
          }
        }
    ++forced_collapses_;
    collapse(best_i, best_j);
  }

  int find_root(int v)
  {
    int root = v;
    while(parent_[static_cast<std::size_t>(root)] != root)
      root = parent_[static_cast<std::size_t>(root)];
    while(parent_[static_cast<std::size_t>(v)] != root)
    {
      const int next = parent_[static_cast<std::size_t>(v)];
      parent_[static_cast<std::size_t>(v)] = root;
      v = next;
    }
    return root;
  }

  Surgery_result make_result()
  {
    Surgery_result result;
    const std::size_t n = alive_.size();
    result.node_of_vertex.resize(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      result.node_of_vertex[i] = find_root(static_cast<int>(i));
      if(alive_[i])
        result.survivors.push_back(static_cast<int>(i));
    }
    for(int v : result.survivors)
      for(int k : neighbors_[static_cast<std::size_t>(v)])
        if(v < k)
          result.edges.emplace_back(v, k);
    std::sort(result.edges.begin(), result.edges.end());
    result.collapses = std::move(collapses_);
    result.forced_collapses = forced_collapses_;
    return result;
  }

  Surgery_parameters parameters_;
  Positions points_;
  std::vector<Triangle> faces_;
  std::vector<char> face_alive_;
  std::size_t alive_faces_ = 0;
  std::vector<std::vector<int> > vertex_faces_, neighbors_;
  std::vector<Quadric> quadrics_;
  std::vector<char> alive_;
  std::vector<int> parent_;
  std::vector<double> edge_length_sum_;
  std::vector<unsigned> out_version_, quadric_version_;
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
  std::priority_queue<Entry, std::vector<Entry>, Entry_greater> queue_;
  std::vector<std::pair<int, int> > collapses_;
  std::size_t forced_collapses_ = 0;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CONNECTIVITY_SURGERY_H

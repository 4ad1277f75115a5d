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
//   `closes_tunnel()` for how and why this refines the paper's rule). That local rule picks which
//   loops die; an exact count (Tunnel_cocycles.h) makes sure that no component loses more of them
//   than it must, and when that leaves no collapse, a face is removed in a way that keeps every cycle
//   (`peel_one_face()`). The result: one connected graph per mesh component, with as many
//   independent cycles as the component's genus, on every closed mesh (the paper claims this of its
//   local rule alone, which is not true: see `closes_tunnel()`).
// - Cost (8): F(i, j) = w_a F_a(i, j) + w_b F_b(i, j)
//     shape (4-6): each edge (i, j) has K_ij, with p^T K_ij^T K_ij p the squared distance from p to the
//       edge's line; Q_i = sum over edges of K_ij^T K_ij, accumulated Q_j <- Q_i + Q_j on collapse.
//       F_a(i, j) = F_i(v_j) + F_j(v_j): the error at the collapsed position v_j. (The printed
//       equation (6) reads F_i(v_j) + F_j(v_i), but the text after it - "the sum of squared distances
//       from the collapsed position v_j to the adjacent edges of vertices i and j" - and the QEM it
//       follows evaluate both quadrics at v_j; we follow the text.)
//     sampling (7): F_b(i, j) = |v_i - v_j| * sum_{(i,k) in current edges} |v_i - v_k|.
// - Exact priority updates with lazy re-queuing: a cost that can only have grown keeps its old entry as a
//   lower bound and is recomputed when popped; a cost that may have dropped is re-queued at once.
// - Determinism: ties in cost are broken by (source, target) index, never by addresses or hashing;
//   indices are canonical (see Indexed_mesh.h), so the result does not depend on the input's order.
// Costs are computed on positions translated to their centroid and divided by the bounding-box
// diagonal, so the homogeneous quadrics stay accurate for meshes far from the origin; the ordering is
// unchanged by that similarity.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CONNECTIVITY_SURGERY_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CONNECTIVITY_SURGERY_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_options.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Collapsible_complex.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Tunnel_cocycles.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Weights of the surgery cost (8). Paper: w_a = 1, w_b = 0.1.
struct Surgery_parameters
{
  explicit Surgery_parameters(const Mesh_contraction_skeletonization_options& options = {})
    : shape_weight(options.shape_weight), sampling_weight(options.sampling_weight)
  {}
  double shape_weight;    // w_a
  double sampling_weight; // w_b
};

/// What the surgery produces, in canonical vertex indices.
struct Surgery_result
{
  std::vector<int> node_of_vertex;            // vertex -> the surviving vertex it was collapsed into
  std::vector<int> survivors;                 // surviving vertices, increasing
  std::vector<std::pair<int, int> > edges;    // skeleton edges between survivors, (a < b), sorted
  std::vector<std::pair<int, int> > collapses; // (source, target), in the order they were done
  std::size_t forced_collapses = 0;           // collapses that had to break the tunnel rule
  std::size_t peeled_faces = 0;               // faces removed without a collapse (see peel_one_face())
  std::size_t killed_cycles = 0;              // classes of H_1 killed (2 g - killed = cycles)
  std::size_t count_refusals = 0;             // collapses refused by the exact count, not the local rule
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
    : parameters_(parameters), complex_(faces, static_cast<std::size_t>(contracted.rows())),
      cocycles_(faces, static_cast<std::size_t>(contracted.rows()))
  {
    const std::size_t n = static_cast<std::size_t>(contracted.rows());
    const double diagonal = bounding_box_diagonal(contracted);
    const Eigen::RowVector3d centroid = n > 0 ? Eigen::RowVector3d(contracted.colwise().mean()) : Eigen::RowVector3d::Zero();
    points_.resize(contracted.rows(), 3);
    for(Eigen::Index i = 0; i < contracted.rows(); ++i)
      points_.row(i) = (contracted.row(i) - centroid) / (diagonal > 0. ? diagonal : 1.);

    // === Equation (5): initial quadric of each vertex from its incident edges
    quadrics_.assign(n, Quadric{});
    for(std::size_t i = 0; i < n; ++i)
      for(int j : complex_.neighbors(static_cast<int>(i)))
      {
        const Eigen::RowVector3d d = points_.row(j) - points_.row(static_cast<Eigen::Index>(i));
        const double length = d.norm();
        if(length > 1e-300) // a zero-length edge has no line; it adds no error
          add_line_quadric(quadrics_[i], d / length, points_.row(static_cast<Eigen::Index>(i)));
      }

    edge_length_sum_.assign(n, 0.);
    for(std::size_t i = 0; i < n; ++i)
      update_edge_length_sum(static_cast<int>(i));
    version_.assign(n, 0);
    eager_version_.assign(n, 0);
    mark_.assign(n, 0);
  }

  Surgery_result run()
  {
    return run([](double) {});
  }

  // `progress(fraction)` hears of every hundredth of the faces removed (for a visitor).
  template <class Progress>
  Surgery_result run(Progress progress)
  {
    for(std::size_t i = 0; i < complex_.number_of_vertices(); ++i)
      push_out_edges(static_cast<int>(i));

    const std::size_t initial_faces = complex_.number_of_faces();
    const std::size_t faces_per_report = std::max<std::size_t>(1, initial_faces / 100);
    std::size_t next_report = initial_faces > faces_per_report ? initial_faces - faces_per_report : 0;
    while(complex_.number_of_faces() > 0)
    {
      if(complex_.number_of_faces() <= next_report)
      {
        progress(1. - static_cast<double>(complex_.number_of_faces()) / static_cast<double>(initial_faces));
        next_report = complex_.number_of_faces() > faces_per_report ? complex_.number_of_faces() - faces_per_report : 0;
      }
      if(queue_.empty())
      {
        if(!exact_rule_only_ && cocycles_.is_active())
        {
          // Stuck: the local rule refuses every collapse left. Only the exact count (which never
          // lets a component lose more cycles than its genus) decides from now on; the collapses
          // the local rule refused are queued again.
          exact_rule_only_ = true;
          for(const auto& r : refused_)
            if(complex_.is_alive(r.first) && complex_.is_alive(r.second) && complex_.has_face(r.first, r.second))
              push(r.first, r.second);
          refused_.clear();
          continue;
        }
        if(exact_rule_only_ && peel_one_face())
          continue;
        // No allowed collapse is left but faces remain: collapse the cheapest edge of the first
        // remaining face regardless of the tunnel rule, and count it.
        force_one_collapse();
        continue;
      }
      const Entry e = queue_.front();
      std::pop_heap(queue_.begin(), queue_.end(), Collapse_entry_greater());
      queue_.pop_back();
      if(!is_current(e) || !complex_.has_face(e.source, e.target))
        continue;
      if(version_[static_cast<std::size_t>(e.source)] != e.source_version
         || version_[static_cast<std::size_t>(e.target)] != e.target_version)
      {
        // The cost's inputs changed in a way that can only increase it (see collapse()), so the
        // stored cost was a lower bound: re-queue the entry with its current cost. The ordering
        // stays exact without re-queuing every affected entry after each collapse.
        push(e.source, e.target);
        continue;
      }
      if(closes_tunnel(e.source, e.target))
      {
        if(!exact_rule_only_)
          refused_.emplace_back(e.source, e.target);
        continue;
      }
      collapse(e.source, e.target);
    }
    progress(1.);
    return make_result();
  }

private:
  struct Entry
  {
    double cost;
    int source, target;
    unsigned eager_version, source_version, target_version;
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

  // both ends alive and no eager re-queue of the source's edges since the entry was made
  bool is_current(const Entry& e) const
  {
    return complex_.is_alive(e.source) && complex_.is_alive(e.target)
        && eager_version_[static_cast<std::size_t>(e.source)] == e.eager_version;
  }

  void push(int i, int j)
  {
    if(queue_.size() >= compaction_size_)
      drop_stale_entries();
    queue_.push_back(Entry{cost(i, j), i, j, eager_version_[static_cast<std::size_t>(i)],
                           version_[static_cast<std::size_t>(i)], version_[static_cast<std::size_t>(j)]});
    std::push_heap(queue_.begin(), queue_.end(), Collapse_entry_greater());
  }

  // Most entries go stale before they are popped (94% of the pops on man.off: an end collapsed, or
  // the source's edges were re-queued eagerly), and each such pop sifted a heap of up to 176k
  // entries. Once the queue has doubled since the last pass, the entries that can never be current
  // again are dropped in one linear pass. Both conditions of `is_current()` are final (a collapsed
  // vertex never comes back, an eager version only grows), and the entries left pop in the same
  // order (the comparator orders by cost, then source and target; entries equal in all three are
  // one edge, and whichever of them pops first, the same collapse follows), so the surgery does the
  // same collapses in the same order.
  void drop_stale_entries()
  {
    queue_.erase(std::remove_if(queue_.begin(), queue_.end(), [this](const Entry& e) { return !is_current(e); }),
                 queue_.end());
    std::make_heap(queue_.begin(), queue_.end(), Collapse_entry_greater());
    compaction_size_ = std::max<std::size_t>(1024, 2 * queue_.size());
  }

  void push_out_edges(int i)
  {
    for(int j : complex_.neighbors(i))
      if(complex_.has_face(i, j))
        push(i, j);
  }

  void update_edge_length_sum(int i)
  {
    double sum = 0.;
    for(int k : complex_.neighbors(i))
      sum += (points_.row(i) - points_.row(k)).norm();
    edge_length_sum_[static_cast<std::size_t>(i)] = sum;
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
  // Not a guarantee on its own: no local rule can tell a loop around a handle (which must die) from a
  // loop through it (which must stay) without the geometry, and this one relies on the contraction
  // having made the former short. It failed on CAD parts with holes through thick walls (6 of the 70
  // closed meshes of CGAL's data set, e.g. joint.off: 1 cycle for genus 2; cheese.off: 41 for 133).
  //
  // The count that makes it exact (Tunnel_cocycles.h): the cycles (i, j, k) this rule lets through
  // are evaluated on a basis of the complex's first cohomology; a collapse that would kill a class
  // of H_1 once the component has lost as many classes as its genus is refused too. On the meshes
  // where the local rule was right, that never triggers, and the skeleton is unchanged.
  bool closes_tunnel(int i, int j)
  {
    common_.clear();
    complex_.common_neighbors(i, j, common_);
    squashed_.clear();
    for(int k : common_)
      if(!complex_.has_triangle(i, j, k))
      {
        if(!exact_rule_only_ && (!complex_.has_face(i, k) || !complex_.has_face(j, k)))
          return true;
        squashed_.push_back(k);
      }
    if(squashed_.empty() || !cocycles_.is_active())
      return false;
    const std::size_t killed = cocycles_.classes_killed(i, j, squashed_);
    if(killed == 0 || cocycles_.may_kill(j, killed))
      return false;
    ++count_refusals_;
    return true;
  }

  // Which costs change after (i -> j), and how:
  //  - cost(x -> j): Q_j grew (a sum of positive semi-definite terms): can only increase;
  //  - cost(j -> x), cost(k -> x) for k a former neighbour of i: the sampling term's edge-length sum
  //    of the source changed and may have decreased: those edges are re-queued eagerly when it did;
  //    when it grew, or for Q_j's growth, the old entries stay valid lower bounds (lazy re-queue).
  //  - edges created by the collapse, (j, k) for k not yet a neighbour of j: queued now.
  void collapse(int i, int j)
  {
    ++stamp_;
    for(int x : complex_.neighbors(j))
      mark_[static_cast<std::size_t>(x)] = stamp_;
    cocycles_.before_collapse(i, j, complex_);
    const std::vector<int> old_neighbors = complex_.collapse(i, j);
    collapses_.emplace_back(i, j);

    // Q_j <- Q_i + Q_j (Section 5, after equation 6)
    for(std::size_t s = 0; s < 10; ++s)
      quadrics_[static_cast<std::size_t>(j)][s] += quadrics_[static_cast<std::size_t>(i)][s];

    for(int v : old_neighbors)
      touched_.push_back(v);
    touched_.push_back(j);
    for(int v : touched_)
    {
      const double before = edge_length_sum_[static_cast<std::size_t>(v)];
      update_edge_length_sum(v);
      ++version_[static_cast<std::size_t>(v)];
      if(edge_length_sum_[static_cast<std::size_t>(v)] < before)
      {
        ++eager_version_[static_cast<std::size_t>(v)];
        push_out_edges(v);
      }
    }
    touched_.clear();
    for(int k : old_neighbors)
      if(mark_[static_cast<std::size_t>(k)] != stamp_ && complex_.has_face(j, k))
      {
        push(j, k);
        push(k, j);
      }
  }

  // Stuck under the exact rule alone: every collapse left would make a component lose more cycles
  // than its genus (an earlier collapse killed a loop through a handle rather than around it, so the
  // loop around it now has to stay). A face is removed instead, in one of two ways that keep every
  // cycle:
  //  - a face with an edge on no other face goes with that edge: an elementary collapse, which keeps
  //    the homotopy type;
  //  - otherwise a face on a closed 2-cycle: removing it only opens a cavity (H_2 loses a class, H_1
  //    and the cocycle basis are unchanged).
  // Returns false if no face qualifies (then a collapse is forced).
  bool peel_one_face()
  {
    // the faces still alive (kept from one call to the next: a stuck surgery has few of them left)
    if(!remnant_built_)
    {
      for(std::size_t f = 0; f < complex_.face_capacity(); ++f)
        if(complex_.is_face_alive(static_cast<int>(f)))
          remnant_.push_back(static_cast<int>(f));
      remnant_built_ = true;
    }
    else
      remnant_.erase(std::remove_if(remnant_.begin(), remnant_.end(), [this](int f) { return !complex_.is_face_alive(f); }),
                     remnant_.end());
    for(int f : remnant_)
    {
      const Triangle t = complex_.face(f);
      for(std::size_t s = 0; s < 3; ++s)
      {
        const int a = t[s], b = t[(s + 1) % 3];
        if(complex_.faces_on_edge(a, b) == 1)
        {
          cocycles_.forget_edge(a, b);
          complex_.remove_face_and_free_edge(f, a, b);
          after_peeling(t);
          return true;
        }
      }
    }
    // at most 8 eliminations per call, so that a large remnant without 2-cycles cannot stall the
    // surgery (a collapse is then forced and counted)
    std::size_t eliminations = 0;
    for(int f : remnant_)
    {
      if(eliminations >= 8)
        break;
      if(lies_on_two_cycle(f, eliminations))
      {
        const Triangle t = complex_.face(f);
        complex_.remove_face_only(f);
        after_peeling(t);
        return true;
      }
    }
    return false;
  }

  void after_peeling(const Triangle& t)
  {
    ++peeled_faces_;
    for(int v : t)
    {
      // a removed edge shortens the sampling term's edge-length sum: re-queue v's edges at once
      update_edge_length_sum(v);
      ++version_[static_cast<std::size_t>(v)];
      ++eager_version_[static_cast<std::size_t>(v)];
      push_out_edges(v);
      for(int k : complex_.neighbors(v))
        push_out_edges(k);
    }
  }

  // Faces sharing an edge with a face of the list, transitively: the face component of `f`.
  std::vector<int> face_component(int f)
  {
    std::vector<int> component(1, f);
    if(face_mark_.size() != complex_.face_capacity())
      face_mark_.assign(complex_.face_capacity(), 0);
    const unsigned stamp = ++face_stamp_;
    face_mark_[static_cast<std::size_t>(f)] = stamp;
    for(std::size_t next = 0; next < component.size(); ++next)
    {
      const Triangle t = complex_.face(component[next]);
      for(std::size_t s = 0; s < 3; ++s)
        for(int g : complex_.incident_faces(t[s]))
        {
          const Triangle& u = complex_.face(g);
          const int b = t[(s + 1) % 3];
          if(face_mark_[static_cast<std::size_t>(g)] != stamp && (u[0] == b || u[1] == b || u[2] == b))
          {
            face_mark_[static_cast<std::size_t>(g)] = stamp;
            component.push_back(g);
          }
        }
    }
    return component;
  }

  // Whether face f lies on a closed 2-chain (mod 2): its boundary is a sum of boundaries of other
  // faces of its component. A component whose edges all bound exactly two faces is itself one; other
  // components of up to 1000 faces are decided by Gaussian elimination (counted in `eliminations`);
  // larger ones are not decided (false).
  bool lies_on_two_cycle(int f, std::size_t& eliminations)
  {
    const std::vector<int> component = face_component(f);
    bool closed = true;
    std::unordered_map<std::uint64_t, std::size_t> edge_id;
    for(int g : component)
    {
      const Triangle& t = complex_.face(g);
      for(std::size_t s = 0; s < 3; ++s)
      {
        if(complex_.faces_on_edge(t[s], t[(s + 1) % 3]) != 2)
          closed = false;
        edge_id.emplace(edge_key(t[s], t[(s + 1) % 3]), edge_id.size());
      }
    }
    if(closed)
      return true;
    if(component.size() > 1000)
      return false;
    ++eliminations;
    const std::size_t words = (edge_id.size() + 63) / 64;
    const auto boundary = [&](int g) {
      Z2_vector bits(words, 0);
      const Triangle& t = complex_.face(g);
      for(std::size_t s = 0; s < 3; ++s)
      {
        const std::size_t e = edge_id[edge_key(t[s], t[(s + 1) % 3])];
        bits[e / 64] ^= std::uint64_t(1) << (e % 64);
      }
      return bits;
    };
    std::vector<Z2_vector> rows;
    std::vector<int> row_of_pivot(edge_id.size(), -1);
    // reduces `v` by the rows; returns its pivot (lowest bit), or -1 if it is in their span
    const auto reduce = [&](Z2_vector& v) -> long {
      while(!is_zero(v))
      {
        const std::size_t p = lowest_bit(v);
        if(row_of_pivot[p] < 0)
          return static_cast<long>(p);
        add_to(v, rows[static_cast<std::size_t>(row_of_pivot[p])]);
      }
      return -1;
    };
    for(int g : component)
    {
      if(g == f)
        continue;
      Z2_vector v = boundary(g);
      const long p = reduce(v);
      if(p >= 0)
      {
        row_of_pivot[static_cast<std::size_t>(p)] = static_cast<int>(rows.size());
        rows.push_back(std::move(v));
      }
    }
    Z2_vector v = boundary(f);
    return reduce(v) < 0;
  }

  void force_one_collapse()
  {
    int f = 0;
    while(!complex_.is_face_alive(f))
      ++f;
    const Triangle t = complex_.face(f);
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

  Surgery_result make_result()
  {
    Surgery_result result;
    const std::size_t n = complex_.number_of_vertices();
    result.node_of_vertex.resize(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      result.node_of_vertex[i] = complex_.representative(static_cast<int>(i));
      if(complex_.is_alive(static_cast<int>(i)))
        result.survivors.push_back(static_cast<int>(i));
    }
    for(int v : result.survivors)
      for(int k : complex_.neighbors(v))
        if(v < k)
          result.edges.emplace_back(v, k);
    std::sort(result.edges.begin(), result.edges.end());
    result.collapses = std::move(collapses_);
    result.forced_collapses = forced_collapses_;
    result.peeled_faces = peeled_faces_;
    result.killed_cycles = cocycles_.number_of_kills();
    result.count_refusals = count_refusals_;
    return result;
  }

  Surgery_parameters parameters_;
  Collapsible_complex complex_;
  Tunnel_cocycles cocycles_;
  Positions points_;
  std::vector<Quadric> quadrics_;
  std::vector<double> edge_length_sum_;
  std::vector<unsigned> version_, eager_version_;
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
  std::vector<int> touched_;
  std::vector<int> common_, squashed_;
  std::vector<Entry> queue_; // a heap in Collapse_entry_greater's order: the cheapest collapse first
  std::size_t compaction_size_ = 1024;
  std::vector<std::pair<int, int> > collapses_;
  std::size_t forced_collapses_ = 0;
  bool exact_rule_only_ = false;
  std::size_t peeled_faces_ = 0, count_refusals_ = 0;
  std::vector<int> remnant_;
  bool remnant_built_ = false;
  std::vector<unsigned> face_mark_;
  unsigned face_stamp_ = 0;
  std::vector<std::pair<int, int> > refused_;
};

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_CONNECTIVITY_SURGERY_H

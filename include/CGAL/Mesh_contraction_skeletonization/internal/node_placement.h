// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Nodes and edges inside the mesh, near its medial axis (our addition to Section 6)
//
// Equation (9) leaves a node outside the mesh where a cross-section is C-shaped (the paper says so,
// Section 6, last paragraph) and off centre where the contraction moved a region's boundary loops
// unevenly. In order: `move_nodes_inside()` moves a node that is outside to the nearest of a few
// inside candidates; `centre_nodes_on_medial_axis()` lets regular nodes and junctions climb the
// distance to the surface; `centre_terminal_nodes()` moves a terminal to the centre of the largest
// ball at its limb's end; `split_edges_leaving_the_mesh()` splits an edge that leaves the mesh at an
// inside point. The inside tests and distances come from an `Oracle` (Inside_oracle.h).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_NODE_PLACEMENT_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_NODE_PLACEMENT_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Index_skeleton.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Moves every node that `oracle` reports outside the input surface (or on it) to a point inside and
/// returns how many were moved. Candidates: the middle of the inward chord at the surface point
/// closest to the node; the middles of the inward chords at the region's vertices (the 64 nearest);
/// the mean of the region's vertices; the node's contracted position. The inside candidate nearest to
/// the node wins: a chord from the tip of a long limb runs along the limb, and its middle can be far
/// from the tip (for a capsule's pole terminal, the capsule's centre), while the contracted position
/// of such a terminal is just inside the tip. `Oracle` provides `is_inside(p)`,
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
/// nub of the surgery; moving terminals here keeps such nubs out of their junction's ball (homer's
/// mouth) for only 0.002 more mean centredness per vertex (user manual, "Medial centring"). `Oracle` provides `is_inside(p)` and `closest_surface_point(p, c)`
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
/// rounded end between the cap's centre and its tip, so the end node is the least centred of its
/// branch; more so on the proxy of a large mesh, whose end regions are larger (about 11% of the
/// vertices of elephant, Loop 2, against 1% with the direct solve).
///
/// How: from the node p towards its neighbour a, the distance to the surface d(q) grows as fast as q
/// moves (slope 1) until the ball at q touches the limb's sides, and then stops growing: at a flat end
/// that point is one limb radius in, at a round end it is the cap's centre, where the medial axis of
/// such a shape ends. The node moves to the point q = p + s (a - p) / |a - p| that maximises
/// d(q) - s / 2 over 33 evenly spaced s in [0, reach], if q is inside; where several peaks of that
/// score come within one sample step of the best, to their mean weighted by how close (see the code).
/// The slope 1/2 leaves ends that widen slowly where they are (a cone of half-angle below 30
/// degrees: d grows at less than half the speed of the move). reach = min(3/4 |a - p|, w), w the
/// width of the region's boundary loop (`loop_width()` of its vertices that have a mesh edge into
/// another region: the limb's radius where the end region begins): a short end off a thick part (a nose on a head) goes no
/// deeper than its own radius instead of into the head, and the node stays apart from its neighbour.
/// The regions are unchanged. `Oracle` provides `is_inside(p)` and `distance_to_surface(p)`
/// (Inside_oracle.h). Returns the number of nodes moved.
template <class Oracle>
std::size_t centre_terminal_nodes(Index_skeleton& skeleton, const Indexed_mesh& mesh,
                                  const Vertex_adjacency& adjacency, const Oracle& oracle)
{
  constexpr std::size_t steps = 32;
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
    std::array<double, steps + 1> score;
    double best = -std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i <= steps; ++i)
    {
      const double s = reach * double(i) / steps;
      score[i] = oracle.distance_to_surface(p + s * direction) - slope * s;
      best = std::max(best, score[i]);
    }
    // Where two peaks of the score are nearly as high (an end that widens at about the slope, then
    // narrows), the first maximum would jump between them under a change of the input's rounding (a
    // horn's end node of triceratops.off by 2.3% of the diagonal). So the move is the mean of the
    // peaks (local maxima) weighted by how close each comes to the best, linearly to 0 at one sample
    // step below it: the node moves continuously with the input, and with one clear peak (or a score
    // that only falls) it goes to that peak.
    const double tolerance = reach / steps;
    double weight_sum = 0., weighted_step = 0.;
    for(std::size_t i = 0; i <= steps; ++i)
    {
      const bool peak = (i == 0 || score[i] > score[i - 1]) && (i == steps || score[i] >= score[i + 1]);
      const double weight = peak ? std::max(0., 1. - (best - score[i]) / tolerance) : 0.;
      weight_sum += weight;
      weighted_step += weight * double(i);
    }
    const double move = reach * (weighted_step / weight_sum) / steps;
    if(!(move > 1e-3 * reach))
      continue;
    const Eigen::RowVector3d q = p + move * direction;
    if(!oracle.is_inside(q))
      continue;
    skeleton.positions.row(static_cast<Eigen::Index>(k)) = q;
    ++moved;
  }
  return moved;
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
/// leaves the shape, where a thin part bends between sparse nodes (on femur.off, 5% of the edge
/// samples lie outside without the splits). Such an edge (a, b) is split at an inside point: the middle of the inward chord at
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
/// `surface_crossings(a, b, crossings)` and `inside_point_near(p, q)` (Inside_oracle.h). Returns the number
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
  std::vector<double> crossings;
  std::vector<char> outside(static_cast<std::size_t>(samples), 0);
  std::size_t splits = 0;
  for(std::size_t w = 0; w < work.size(); ++w)
  {
    const std::pair<int, int> e = work[w].first;
    const int origin = work[w].second;
    const Eigen::RowVector3d pa = skeleton.positions.row(e.first), pb = skeleton.positions.row(e.second);
    int first = -1, last = -1;
    double deepest = 0.;
    if(splits_left[static_cast<std::size_t>(origin)] == 0)
    {
      kept.push_back(e);
      continue;
    }
    // the point at sample position s (1 to `samples`; the split candidates below also use half positions)
    const auto sample = [&](double s) { return Eigen::RowVector3d(pa + (pb - pa) * (s / (samples + 1))); };
    // The side of each sample: between two crossings of the edge with the surface it does not change,
    // so one inside test and the crossings tell every sample's side, the same as one test per sample
    // on a surface without self-intersections. One test instead of 32 makes the refinement of CGAL's
    // cheese.off (genus 133) six times faster, and a self-intersecting noisy copy of it four times,
    // with the same skeletons. Where a crossing is fragile or lies at a sample, each sample gets its
    // own test.
    bool by_crossings = oracle.surface_crossings(pa, pb, crossings);
    for(std::size_t c = 0; c < crossings.size() && by_crossings; ++c)
    {
      const double at = crossings[c] * (samples + 1);
      by_crossings = std::abs(at - std::round(at)) > 1e-9 * (samples + 1);
    }
    if(by_crossings)
    {
      // the middle sample where the edge does not meet the surface (the farthest from both ends),
      // else the first
      const int reference = crossings.empty() ? samples / 2 : 1;
      const auto crossings_before = [&](int s) {
        return std::lower_bound(crossings.begin(), crossings.end(), double(s) / (samples + 1)) - crossings.begin();
      };
      const bool reference_inside = oracle.is_inside(sample(reference));
      if(crossings.empty() && reference_inside)
      {
        kept.push_back(e);
        continue;
      }
      const std::ptrdiff_t before_reference = crossings_before(reference);
      for(int s = 1; s <= samples; ++s)
        outside[static_cast<std::size_t>(s - 1)] = ((crossings_before(s) - before_reference) % 2 == 0) != reference_inside;
    }
    else
      for(int s = 1; s <= samples; ++s)
        outside[static_cast<std::size_t>(s - 1)] = !oracle.is_inside(sample(s));
    for(int s = 1; s <= samples; ++s)
      if(outside[static_cast<std::size_t>(s - 1)])
      {
        if(first < 0)
          first = s;
        last = s;
        deepest = std::max(deepest, oracle.distance_to_surface(sample(s)));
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
      // lobe leave the mesh by under 5% of their ends' thickness but by 40-80% of their distance to
      // the surface, so the thickness bound alone would let them stay outside. 10% and not 5% of the
      // distance: at 5% an edge of hand.off sits on the bound, where single-precision coordinates
      // move its skeleton by 6% of the diagonal.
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
    // middle far from both ends would make a node with a bogus region (on the proxy of
    // armadillo_loop1, a node 27 units from an edge of length 8 between nodes of thickness 3).
    // Near: within deepest + 2 x the larger thickness of the ends (the chord's middle lies within
    // about one thickness of the surface point).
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
      if(oracle.inside_point_near(sample(s), q) && distance_to_segment(q, pa, pb) <= reach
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

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_NODE_PLACEMENT_H

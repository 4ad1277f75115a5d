// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Terminal branches that are no protrusion of the shape (our addition to Section 6)
//
// The surgery can leave terminal nodes that stand for no limb: a vertex whose faces were all
// collapsed into others survives with a couple of neighbours (`merge_small_terminals()`, before
// equation 9), or a short branch ends inside the ball of its junction (after the nodes are centred,
// `merge_branches_inside_junction_balls()`). Both merge the branch into its neighbour; its vertices
// join the neighbour's region, so every input vertex stays in exactly one node, and removing a
// branch that ends in a node of degree 1 changes neither the cycles nor the components.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_BRANCH_MERGING_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_BRANCH_MERGING_H

#include <CGAL/Mesh_contraction_skeletonization/internal/Index_skeleton.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Regions of fewer input vertices than this span no volume (three points span at most a triangle).
constexpr std::size_t smallest_terminal_region = 4;

/// Spur removal (our addition; the paper keeps every edge the surgery leaves). The surgery ends when
/// no face is left, and a vertex whose faces were all collapsed into others can survive as a node of
/// degree 1 holding itself and at most a couple of neighbours. The refinement then puts that node at
/// the mean of those surface points, i.e. on the surface: a spur from a junction to the surface that
/// is no protrusion of the shape (on `femur.off`, 13 of 19 terminals without this rule). A branch
/// that ends in a real protrusion owns the protrusion's cap, at least a
/// few vertices around the tip (4 enclose a volume). So a terminal node whose region has fewer than
/// `smallest_terminal_region` vertices is merged into its neighbour: its vertices join the
/// neighbour's region and the neighbour keeps its position; repeated while the new terminal is as
/// small. Removing a node of degree 1 changes neither the cycles nor the components; a component of
/// two nodes is left as it is. Returns the number of nodes removed.
inline std::size_t merge_small_terminals(Index_skeleton& skeleton)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > adjacency = node_neighbors(skeleton);
  std::vector<char> alive(m, 1);
  std::size_t merges = 0;
  std::vector<int> pending;
  for(std::size_t k = 0; k < m; ++k)
    pending.push_back(static_cast<int>(k));
  while(!pending.empty())
  {
    const std::size_t k = static_cast<std::size_t>(pending.back());
    pending.pop_back();
    if(!alive[k] || adjacency[k].size() != 1 || skeleton.regions[k].size() >= smallest_terminal_region)
      continue;
    const std::size_t nb = static_cast<std::size_t>(adjacency[k][0]);
    if(adjacency[nb].size() < 2) // two nodes alone: keep the component's two ends
      continue;
    std::vector<int>& region = skeleton.regions[nb];
    region.insert(region.end(), skeleton.regions[k].begin(), skeleton.regions[k].end());
    std::sort(region.begin(), region.end());
    skeleton.regions[k].clear();
    adjacency[nb].erase(std::find(adjacency[nb].begin(), adjacency[nb].end(), static_cast<int>(k)));
    adjacency[k].clear();
    alive[k] = 0;
    ++merges;
    pending.push_back(static_cast<int>(nb)); // it may now be a small terminal itself
  }
  if(merges > 0)
    remove_dead_nodes(skeleton, alive, adjacency);
  return merges;
}

/// The distance to the surface of each node that is asked for (0 for a node outside), computed once:
/// the radius of the largest inside ball centred at the node. `Oracle` provides `is_inside(p)` and
/// `distance_to_surface(p)` (Inside_oracle.h).
template <class Oracle>
class Node_ball_radii
{
public:
  Node_ball_radii(const Index_skeleton& skeleton, const Oracle& oracle)
    : skeleton_(skeleton), oracle_(oracle), radius_(skeleton.number_of_nodes(), -1.)
  {}

  double operator()(std::size_t k) const
  {
    if(radius_[k] < 0.)
    {
      const Eigen::RowVector3d p = skeleton_.positions.row(static_cast<Eigen::Index>(k));
      radius_[k] = oracle_.is_inside(p) ? oracle_.distance_to_surface(p) : 0.;
    }
    return radius_[k];
  }

private:
  const Index_skeleton& skeleton_;
  const Oracle& oracle_;
  mutable std::vector<double> radius_;
};

/// Merges the nodes `path[0 .. count)` into node `target`: their vertices join its region (kept
/// sorted), they leave the adjacency lists of their neighbours and are marked dead; the caller
/// removes the dead nodes (`remove_dead_nodes()`). Adds `count` to `nodes_removed`.
inline void merge_path_into(Index_skeleton& skeleton, std::vector<std::vector<int> >& adjacency, std::vector<char>& alive,
                            const std::vector<int>& path, std::size_t count, std::size_t target,
                            std::size_t& nodes_removed)
{
  std::vector<int>& region = skeleton.regions[target];
  for(std::size_t q = 0; q < count; ++q)
  {
    const std::size_t k = static_cast<std::size_t>(path[q]);
    region.insert(region.end(), skeleton.regions[k].begin(), skeleton.regions[k].end());
    skeleton.regions[k].clear();
    for(int w : adjacency[k])
    {
      std::vector<int>& a = adjacency[static_cast<std::size_t>(w)];
      a.erase(std::find(a.begin(), a.end(), static_cast<int>(k)));
    }
    adjacency[k].clear();
    alive[k] = 0;
    ++nodes_removed;
  }
  std::sort(region.begin(), region.end());
}

/// The driver of the two rules that merge a terminal branch into its junction
/// (`merge_branches_inside_junction_balls()`, `merge_flush_branches()`): each terminal branch (the
/// path from a node of degree 1 to the first node of degree 3 or more) for which
/// `merges(path, junction, ball_radius, reach)` holds is merged into the junction: its vertices join
/// the junction's region, the junction keeps its position. `path` lists the branch's nodes, tip
/// first; `reach` is the farthest distance from the junction to one of them.
///
/// Branches are taken shortest first (by reach over the ball's radius); a junction always keeps two
/// edges or more (after a merge the next branch through it reaches on to a farther junction), so no
/// terminal disappears without its limb and neither the cycles nor the components change. A junction
/// outside the mesh (none after `move_nodes_inside()`, unless no inside point was found) merges
/// nothing. `Oracle` provides `is_inside(p)` and `distance_to_surface(p)` (Inside_oracle.h). Returns
/// the number of branches merged and adds the number of nodes they had to `nodes_removed`.
template <class Oracle, class Merges>
std::size_t merge_terminal_branches_into_junctions(Index_skeleton& skeleton, const Oracle& oracle, const Merges& merges,
                                                   std::size_t& nodes_removed)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > adjacency = node_neighbors(skeleton);
  std::vector<char> alive(m, 1);
  const Node_ball_radii<Oracle> ball_radius(skeleton, oracle);
  struct Branch
  {
    double ratio;          // reach / ball radius
    std::vector<int> path; // tip first, junction last
    bool operator<(const Branch& other) const
    {
      return ratio != other.ratio ? ratio < other.ratio : path.front() < other.path.front();
    }
  };

  std::size_t merged = 0;
  for(bool changed = true; changed;)
  {
    changed = false;
    std::vector<Branch> candidates;
    for(std::size_t t = 0; t < m; ++t)
    {
      if(!alive[t] || adjacency[t].size() != 1)
        continue;
      std::vector<int> path(1, static_cast<int>(t));
      const int current = follow_regular_nodes(adjacency, static_cast<int>(t), adjacency[t][0], path);
      const std::size_t j = static_cast<std::size_t>(current);
      if(adjacency[j].size() < 3) // a path between two terminals: no junction
        continue;
      const double radius = ball_radius(j);
      if(!(radius > 0.))
        continue;
      const Eigen::RowVector3d pj = skeleton.positions.row(current);
      double reach = 0.;
      for(int k : path)
        reach = std::max(reach, (skeleton.positions.row(k) - pj).norm());
      if(merges(static_cast<const std::vector<int>&>(path), pj, radius, reach))
      {
        path.push_back(current);
        candidates.push_back(Branch{reach / radius, std::move(path)});
      }
    }
    std::sort(candidates.begin(), candidates.end());
    for(const Branch& branch : candidates)
    {
      const std::size_t j = static_cast<std::size_t>(branch.path.back());
      if(adjacency[j].size() < 3) // an earlier merge left it two edges: its branches reach farther now
        continue;
      merge_path_into(skeleton, adjacency, alive, branch.path, branch.path.size() - 1, j, nodes_removed);
      ++merged;
      changed = true;
    }
  }
  if(merged > 0)
    remove_dead_nodes(skeleton, alive, adjacency);
  return merged;
}

/// Our addition, after `centre_terminal_nodes()`: a terminal branch whose nodes all lie inside the
/// largest ball centred at its junction that fits in the shape, i.e. closer to the junction than the
/// junction is to the surface, is merged into the junction (`merge_terminal_branches_into_junctions()`).
///
/// Why: a protrusion of the shape leaves that ball, by definition: a limb, a finger or a horn reaches
/// past the surface around its junction. A branch that stays inside is a nub of the surgery (a node
/// that ended next to a junction with a few faces' worth of vertices) moved by the refinement; the
/// vertex count of `merge_small_terminals()` misses nubs of 4 or more vertices, whose number grows
/// with the mesh's resolution (on `homer.off`, a 29-vertex nub at the mouth, inside the head's
/// ball). The test uses the shape's own length (the ball's radius), so it means the same at every
/// resolution and scale.
template <class Oracle>
std::size_t merge_branches_inside_junction_balls(Index_skeleton& skeleton, const Oracle& oracle,
                                                 std::size_t& nodes_removed)
{
  const auto inside_the_ball = [](const std::vector<int>&, const Eigen::RowVector3d&, double radius, double reach) {
    return reach < radius;
  };
  return merge_terminal_branches_into_junctions(skeleton, oracle, inside_the_ball, nodes_removed);
}

/// How far, in ball radii of its junction, the surface of a terminal branch must stand out from the
/// surface around it to count as a protrusion (see `merge_flush_branches()`).
constexpr double flush_branch_height = 0.035;

/// The mean of `value(w)` over vertex v and its one ring (v first, then its neighbours in order):
/// noise along the normals is independent from vertex to vertex and averages out, a shape's own
/// variation does not.
template <class Value>
double one_ring_mean(const Vertex_adjacency& adjacency, int v, const Value& value)
{
  double sum = value(v);
  int count = 1;
  for(const int* w = adjacency.neighbours_begin(v); w != adjacency.neighbours_end(v); ++w, ++count)
    sum += value(*w);
  return sum / count;
}

/// How far the surface of a terminal branch stands out from the surface around it, seen from its
/// junction j: the largest distance from j to a vertex of the branch's regions minus the mean, over
/// the mesh edges that leave those regions, of the distance from j to the edge's outer end. Each
/// distance is averaged over the vertex and its one ring first (`one_ring_mean()`): a protrusion's
/// height survives that, the noise of single vertices does not. `in_branch` is all 0 on entry and on
/// return.
inline double branch_surface_height(const Index_skeleton& skeleton, const std::vector<int>& branch,
                                    const Eigen::RowVector3d& junction, const Positions& points,
                                    const Vertex_adjacency& mesh_adjacency, std::vector<char>& in_branch)
{
  const auto distance = [&](int v) { return (points.row(v) - junction).norm(); };
  const auto smoothed_distance = [&](int v) { return one_ring_mean(mesh_adjacency, v, distance); };
  for(int k : branch)
    for(int v : skeleton.regions[static_cast<std::size_t>(k)])
      in_branch[static_cast<std::size_t>(v)] = 1;
  double farthest = 0., around = 0.;
  std::size_t count = 0;
  for(int k : branch)
    for(int v : skeleton.regions[static_cast<std::size_t>(k)])
    {
      farthest = std::max(farthest, smoothed_distance(v));
      for(const int* w = mesh_adjacency.neighbours_begin(v); w != mesh_adjacency.neighbours_end(v); ++w)
        if(!in_branch[static_cast<std::size_t>(*w)])
        {
          around += smoothed_distance(*w);
          ++count;
        }
    }
  for(int k : branch)
    for(int v : skeleton.regions[static_cast<std::size_t>(k)])
      in_branch[static_cast<std::size_t>(v)] = 0;
  return count > 0 ? farthest - around / static_cast<double>(count) : farthest;
}

/// Our addition, after `merge_branches_inside_junction_balls()`: a terminal branch that reaches past
/// its junction's ball, but whose surface stands out less than `height` ball radii from the surface
/// around it (`branch_surface_height()`), is merged into the junction
/// (`merge_terminal_branches_into_junctions()`).
///
/// Why: such a branch maps to a patch of the surface that is flush with its surroundings, so it
/// stands for no protrusion: the surgery left a node holding a few faces' worth of vertices on the
/// surface, and the refinement moved it out towards them. Their number grows with the resolution,
/// past the reach of `merge_small_terminals()`'s vertex count (e.g. spurs into `femur.off`'s round
/// condyle). A protrusion's surface stands out: the smallest real branch on the 16 meshes of the
/// quality table by 0.059 ball radii (a cow's teat 0.085), the femur's spurs by 0.018 at most, so the
/// bound 0.035 lies between (heights with the one-ring averaging, which halves what noise adds to
/// the largest distance). Only branches that leave the ball are tested (the rule above takes the
/// others, so each rule can be switched off alone); the test is scale-free and uses no vertex count.
/// `Oracle` provides `is_inside(p)` and `distance_to_surface(p)` (Inside_oracle.h).
template <class Oracle>
std::size_t merge_flush_branches(Index_skeleton& skeleton, const Oracle& oracle, const Positions& points,
                                 const Vertex_adjacency& mesh_adjacency, double height, std::size_t& nodes_removed)
{
  std::vector<char> in_branch(static_cast<std::size_t>(points.rows()), 0);
  const auto flush = [&](const std::vector<int>& path, const Eigen::RowVector3d& junction, double radius, double reach) {
    return reach >= radius &&
           branch_surface_height(skeleton, path, junction, points, mesh_adjacency, in_branch) < height * radius;
  };
  return merge_terminal_branches_into_junctions(skeleton, oracle, flush, nodes_removed);
}

/// How far past an inner node's ball the surface of a round end may lie, relative to the ball's
/// radius (a polyhedral sphere's vertices lie farther from its centre than its faces, 4% on CGAL's
/// `sphere966.off`, and a node medially centred on a coarse mesh sits a little off the centre), and
/// how much wider than the branch behind it that ball must be.
constexpr double round_end_tolerance = 0.1;

/// Our addition, after `merge_branches_inside_junction_balls()`: the end of a terminal branch whose
/// surface lies inside the largest empty ball of a node further in, where that ball is wider than the
/// branch behind it (a bulb), is merged into that node.
///
/// Why: where a part is round (a sphere, a head, a fist), the surgery can leave a branch that runs
/// on to the surface inside the part's own ball: on a UV sphere (CGAL's `sphere966.off`), a line of
/// nodes from pole to pole where the medial axis is one point; the rule before this one only looks at
/// branches that end in a junction. Such an end stands for no protrusion: the surface
/// it maps to is no farther from the inner node than that node is from the surface.
///
/// A limb keeps its end. Its tip lies beyond the ball of every node more than a cap's depth behind
/// it; and where a node's ball holds a round end (on a capsule, a node at a cap's centre), the tube
/// behind that node is as thick as the ball, so it is no bulb. That is why the ball must be wider:
/// every node of the path past p_i that lies outside p_i's ball (the junction at its end excepted,
/// whose ball is the body's) must be thinner by the tolerance. Without it a capsule's ends sit on the
/// edge of the rule (the pole 1.098 ball radii from a node just before a cap's centre, the bound
/// 1.1), where rounding decides.
///
/// How: for each terminal t, the path t = p_0, ..., p_K to the first node that is not regular (a
/// junction, or the other end of a branch without junctions); the deepest p_i (i >= 1, largest i)
/// inside the mesh such that every vertex of the regions of p_0 .. p_{i-1} lies within
/// (1 + `tolerance`) d(p_i) of p_i, d the distance to the surface, and every node p_q (q > i, not a
/// junction) farther than d(p_i) from p_i has (1 + `tolerance`) d(p_q) <= d(p_i). Those nodes are
/// merged into p_i: their vertices join its region and p_i keeps its position, so every input vertex
/// stays in exactly one node; only a terminal branch goes, so neither the cycles nor the components change, and a
/// junction keeps two edges or more. A component of two nodes keeps both. Each round takes paths
/// that share no node, terminals in index order (indices are canonical); rounds repeat until nothing
/// merges. `Oracle` provides `is_inside(p)` and `distance_to_surface(p)` (Inside_oracle.h). Returns
/// the number of ends merged and adds the number of nodes they had to `nodes_removed`.
template <class Oracle>
std::size_t merge_ends_inside_inner_balls(Index_skeleton& skeleton, const Oracle& oracle, const Positions& points,
                                          double tolerance, std::size_t& nodes_removed)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > adjacency = node_neighbors(skeleton);
  std::vector<char> alive(m, 1);
  const Node_ball_radii<Oracle> ball_radius(skeleton, oracle);
  std::size_t merged = 0;
  std::vector<char> touched(m, 0);
  for(bool changed = true; changed;)
  {
    changed = false;
    std::fill(touched.begin(), touched.end(), 0);
    for(std::size_t t = 0; t < m; ++t)
    {
      if(!alive[t] || adjacency[t].size() != 1 || touched[t])
        continue;
      std::vector<int> path(1, static_cast<int>(t));
      const int end = follow_regular_nodes(adjacency, static_cast<int>(t), adjacency[t][0], path);
      path.push_back(end);
      bool free_path = true;
      for(int k : path)
        free_path = free_path && !touched[static_cast<std::size_t>(k)];
      if(!free_path)
        continue;
      const std::size_t K = path.size() - 1;
      const bool end_is_junction = adjacency[static_cast<std::size_t>(end)].size() >= 3;
      std::size_t chosen = 0;
      for(std::size_t i = K; i >= 1 && chosen == 0; --i)
      {
        const std::size_t c = static_cast<std::size_t>(path[i]);
        const double radius = ball_radius(c);
        if(!(radius > 0.))
          continue;
        const double bound = (1. + tolerance) * radius;
        const Eigen::RowVector3d pc = skeleton.positions.row(static_cast<Eigen::Index>(c));
        bool covered = true;
        for(std::size_t q = 0; q < i && covered; ++q)
          for(int v : skeleton.regions[static_cast<std::size_t>(path[q])])
            if((points.row(v) - pc).norm() > bound)
            {
              covered = false;
              break;
            }
        // a bulb, not a tube: every node beyond the ball is thinner by the tolerance (on a capsule
        // the ball at a cap's centre holds the cap, but the tube behind it is as thick)
        for(std::size_t q = i + 1; q <= K && covered; ++q)
        {
          const std::size_t b = static_cast<std::size_t>(path[q]);
          if(q == K && end_is_junction)
            break;
          if((skeleton.positions.row(static_cast<Eigen::Index>(b)) - pc).norm() > radius
             && ball_radius(b) * (1. + tolerance) > radius)
            covered = false;
        }
        if(covered)
          chosen = i;
      }
      if(chosen == 0)
        continue;
      if(chosen == K && !end_is_junction && K + 1 == 2)
        continue; // two nodes alone: keep the component's two ends
      merge_path_into(skeleton, adjacency, alive, path, chosen, static_cast<std::size_t>(path[chosen]), nodes_removed);
      for(int k : path)
        touched[static_cast<std::size_t>(k)] = 1;
      ++merged;
      changed = true;
    }
  }
  if(merged > 0)
    remove_dead_nodes(skeleton, alive, adjacency);
  return merged;
}

/// How far a round component's vertices may spread in distance from their best-fit sphere's centre,
/// relative to its radius, after two rounds of one-ring averaging (see
/// `collapse_round_components()`).
constexpr double round_component_spread = 0.05;

/// Our addition, last of the merges: a component of the skeleton that is a tree and whose surface is
/// round (a sphere, a cell body, a pebble) becomes one node, at the centre of the sphere that fits its
/// vertices best.
///
/// Why: the medial axis of a sphere is its centre, but the contraction of a sphere's mesh runs to a
/// line or a small blob in a direction that its triangulation decides, and the surgery leaves a line
/// of nodes there. The round-end rule (above) shortens that line where a node lies near the centre;
/// on a coarse or noisy sphere (an icosphere of 162 vertices) none does, and the line's direction
/// follows the noise: up to a quarter of the diagonal between a sphere and its noisy copy.
///
/// How: the sphere through the component's vertices in the least-squares sense (the algebraic fit
/// |v|^2 = 2 c.v + k, solved in coordinates centred on the vertices' mean); the distances r_i = |v_i - c|,
/// averaged twice over each vertex's one ring (noise along the normals is independent from vertex to
/// vertex, the shape's own variation is not, so the averaging removes the first and keeps the
/// second); the component is round if their standard deviation is below `spread` times their mean
/// and c lies inside, and if the faces lie on the sphere too: the area-weighted mean distance of the
/// faces' centroids from c at least 1 - 2 `spread` times the vertices' (the 8 corners of a box lie
/// on a sphere, its faces do not: CGAL's `beam.off`, a 1 x 1 x 5 box, would have become one node; a
/// face of the 162-vertex icosphere lies 1% inside the sphere).
///
/// The bound `spread` = 0.05 lies between the spreads of the averaged distances of noisy spheres
/// (0.044 at most) and of the least round other shapes (a 1.2 : 1 : 1 spheroid 0.060, `dragknob.off`
/// 0.066, the 16 quality meshes 0.24 and more). A component with a cycle (a skeleton of a torus) is
/// no ball and is left alone. The merged node keeps all the component's vertices, so every input
/// vertex stays in exactly one node. Returns the number of components collapsed and adds the nodes
/// removed to `nodes_removed`.
template <class Oracle>
std::size_t collapse_round_components(Index_skeleton& skeleton, const Positions& points, const std::vector<Triangle>& faces,
                                      const Vertex_adjacency& adjacency, const Oracle& oracle, double spread,
                                      std::size_t& nodes_removed)
{
  const std::size_t m = skeleton.number_of_nodes();
  std::vector<std::vector<int> > neighbours = node_neighbors(skeleton);
  std::vector<int> component(m, -1);
  std::vector<char> alive(m, 1);
  std::vector<double> radial, averaged; // by vertex, allocated for the first component that needs them
  std::vector<char> in_component;
  const auto spread_of = [](const std::vector<double>& r, const std::vector<int>& vertices, double& mean_radius) {
    double total = 0., squares = 0.;
    for(int v : vertices)
    {
      total += r[static_cast<std::size_t>(v)];
      squares += r[static_cast<std::size_t>(v)] * r[static_cast<std::size_t>(v)];
    }
    const double n = static_cast<double>(vertices.size());
    mean_radius = total / n;
    return std::sqrt(std::max(0., squares / n - mean_radius * mean_radius));
  };
  std::size_t collapsed = 0;
  for(std::size_t s = 0; s < m; ++s)
  {
    if(component[s] >= 0)
      continue;
    std::vector<int> nodes(1, static_cast<int>(s));
    component[s] = static_cast<int>(s);
    std::size_t edge_ends = 0;
    for(std::size_t q = 0; q < nodes.size(); ++q)
      for(int w : neighbours[static_cast<std::size_t>(nodes[q])])
      {
        ++edge_ends;
        if(component[static_cast<std::size_t>(w)] < 0)
        {
          component[static_cast<std::size_t>(w)] = static_cast<int>(s);
          nodes.push_back(w);
        }
      }
    if(nodes.size() < 2 || edge_ends / 2 != nodes.size() - 1) // one node already, or a cycle
      continue;
    std::vector<int> vertices;
    for(int k : nodes)
      vertices.insert(vertices.end(), skeleton.regions[static_cast<std::size_t>(k)].begin(),
                      skeleton.regions[static_cast<std::size_t>(k)].end());
    if(vertices.size() < 4)
      continue;
    // the algebraic sphere fit, centred and scaled for its conditioning
    Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
    for(int v : vertices)
      mean += points.row(v);
    mean /= static_cast<double>(vertices.size());
    double scale = 0.;
    for(int v : vertices)
      scale = std::max(scale, (points.row(v) - mean).norm());
    if(!(scale > 0.))
      continue;
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for(int v : vertices)
    {
      const Eigen::RowVector3d x = (points.row(v) - mean) / scale;
      const Eigen::Vector4d row(2. * x(0), 2. * x(1), 2. * x(2), 1.);
      normal += row * row.transpose();
      rhs += row * x.squaredNorm();
    }
    const Eigen::LDLT<Eigen::Matrix4d> fit(normal);
    if(fit.info() != Eigen::Success || !fit.isPositive())
      continue;
    const Eigen::Vector4d solution = fit.solve(rhs);
    const Eigen::RowVector3d centre = mean + scale * Eigen::RowVector3d(solution(0), solution(1), solution(2));
    if(!centre.allFinite())
      continue;
    if(radial.empty())
    {
      radial.assign(static_cast<std::size_t>(points.rows()), 0.);
      averaged.assign(radial.size(), 0.);
      in_component.assign(radial.size(), 0);
    }
    for(int v : vertices)
      radial[static_cast<std::size_t>(v)] = (points.row(v) - centre).norm();
    // the averaging lowers the spread of noise, not of shape: a component whose raw spread is four
    // times the bound (every mesh of the quality table: 0.24 or more) is no ball, and is not averaged
    double mean_radius = 0.;
    if(!(spread_of(radial, vertices, mean_radius) < 4. * spread * mean_radius))
      continue;
    for(int round = 0; round < 2; ++round)
    {
      for(int v : vertices)
        averaged[static_cast<std::size_t>(v)] =
          one_ring_mean(adjacency, v, [&](int w) { return radial[static_cast<std::size_t>(w)]; });
      for(int v : vertices)
        radial[static_cast<std::size_t>(v)] = averaged[static_cast<std::size_t>(v)];
    }
    const double deviation = spread_of(radial, vertices, mean_radius);
    if(!(mean_radius > 0.) || !(deviation < spread * mean_radius))
      continue;
    // the faces must lie on the sphere too, not only the vertices: a box's 8 corners lie on one
    for(int v : vertices)
      in_component[static_cast<std::size_t>(v)] = 1;
    double area = 0., area_radius = 0.;
    for(const Triangle& t : faces)
    {
      if(!in_component[static_cast<std::size_t>(t[0])])
        continue;
      const Eigen::RowVector3d a = points.row(t[0]), b = points.row(t[1]), c = points.row(t[2]);
      const double face_area = 0.5 * (b - a).cross(c - a).norm();
      area += face_area;
      area_radius += face_area * ((a + b + c) / 3. - centre).norm();
    }
    for(int v : vertices)
      in_component[static_cast<std::size_t>(v)] = 0;
    if(!(area > 0.) || !(area_radius / area >= (1. - 2. * spread) * mean_radius) || !oracle.is_inside(centre))
      continue;
    // one node: the component's first, at the centre, with every vertex
    const std::size_t keep = static_cast<std::size_t>(*std::min_element(nodes.begin(), nodes.end()));
    std::sort(vertices.begin(), vertices.end());
    skeleton.regions[keep] = vertices;
    skeleton.positions.row(static_cast<Eigen::Index>(keep)) = centre;
    for(int k : nodes)
    {
      neighbours[static_cast<std::size_t>(k)].clear();
      if(static_cast<std::size_t>(k) != keep)
      {
        skeleton.regions[static_cast<std::size_t>(k)].clear();
        alive[static_cast<std::size_t>(k)] = 0;
        ++nodes_removed;
      }
    }
    ++collapsed;
  }
  if(collapsed > 0)
    remove_dead_nodes(skeleton, alive, neighbours);
  return collapsed;
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_BRANCH_MERGING_H

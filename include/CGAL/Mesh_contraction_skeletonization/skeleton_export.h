// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Exports of the skeleton and the bone skeleton: SWC, BVH, skinning weights and binary glTF
//
// What the users of the skeleton's structure (skeleton_structure.h) open it with: neuron and plant
// tools read SWC (the skeleton graph with radii), animation tools read BVH (the bone skeleton's
// hierarchy) and glTF 2.0 (the mesh skinned on the bone skeleton, Au et al. 2008, Section 8.2).
//
// The rig, in one place (BVH and glTF): one rig joint per bone, at the bone's head, as motion-capture
// BVH files and Blender's glTF exports have it. Rig joint 0 is the root joint, at the root's
// position; rig joint j > 0 is the bone that `Bone_skeleton` calls joint j's bone, from parent(j) to
// j, placed at its head, the position of parent(j); its rig parent is rig joint parent(j) (the bone
// that ends at parent(j), or the root rig joint). A node's rotation turns everything below it about
// the node's position, so rotating rig joint j turns exactly the segment parent(j) -> j, and what
// hangs below j, about parent(j); the bones that leave one joint (an animal's legs at the hips) are
// siblings that turn each on its own. One node per skeleton joint instead would make the bones that
// leave a joint turn about one node, together. A vertex of joint j's bone is weighted to rig joint j,
// the root's own vertices to rig joint 0: the joint ids of `Skinning_weights` are the `Bone_skeleton`
// joint ids, the rig joint ids, the glTF skin's joint indices and the j of the BVH's `bone_<j>`. The tail of
// a bone without children (a limb's tip) is in the BVH as an `End Site` and in glTF in the bone's
// vertices only (glTF has no tail).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_SKELETON_EXPORT_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_SKELETON_EXPORT_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>
#include <CGAL/Mesh_contraction_skeletonization/skeleton_structure.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <locale>
#include <map>
#include <ostream>
#include <queue>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

namespace Mesh_contraction_internal {

// A stream that writes numbers the same way whatever the global locale (no "1,5"), so that every
// reader parses the files.
inline std::ostringstream classic_stream(int significant_digits)
{
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(significant_digits);
  return s;
}

inline bool is_finite(const std::array<double, 3>& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

inline Mesh_contraction_skeletonization_error export_error(const std::string& function, const std::string& message)
{
  return Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::INVALID_PARAMETER,
                                                function + ": " + message);
}

// The invariants of `bone_skeleton()`'s result that the writers rely on: a root 0 without parent,
// parents before children, finite positions.
template <class Point>
void check_bone_skeleton(const Bone_skeleton<Point>& bones, const std::string& function)
{
  if(bones.joints.empty())
    throw export_error(function, "the bone skeleton has no joint");
  if(bones.root != 0 || bones.joints[0].parent != -1)
    throw export_error(function, "the bone skeleton's root is not joint 0 without parent");
  for(std::size_t j = 0; j < bones.joints.size(); ++j)
  {
    if(j > 0 && !(bones.joints[j].parent >= 0 && std::size_t(bones.joints[j].parent) < j))
      throw export_error(function, "joint " + std::to_string(j) + " has parent " + std::to_string(bones.joints[j].parent)
                                     + " (parents come before their children)");
    if(!is_finite(coordinates(bones.joints[j].position)))
      throw export_error(function, "joint " + std::to_string(j) + " has a non-finite position");
  }
}

template <class Point>
std::vector<std::vector<std::size_t> > bone_children(const Bone_skeleton<Point>& bones)
{
  std::vector<std::vector<std::size_t> > children(bones.joints.size());
  for(std::size_t j = 1; j < bones.joints.size(); ++j)
    children[std::size_t(bones.joints[j].parent)].push_back(j);
  return children;
}

// The rig (see the file's comment): rig joint j's head, the position of parent(j) (the root's own
// position for rig joint 0), and its translation from its rig parent's head (the root's position for
// rig joint 0, which has no rig parent). The rig parent of rig joint j is parent(j), as in `bones`.
struct Bone_rig
{
  std::vector<std::array<double, 3> > position; // of each skeleton joint
  std::vector<std::array<double, 3> > head;     // of each rig joint
  std::vector<std::array<double, 3> > translation;
};

template <class Point>
Bone_rig bone_rig(const Bone_skeleton<Point>& bones)
{
  Bone_rig rig;
  const std::size_t joint_count = bones.joints.size();
  rig.position.resize(joint_count);
  for(std::size_t j = 0; j < joint_count; ++j)
    rig.position[j] = coordinates(bones.joints[j].position);
  rig.head.resize(joint_count);
  for(std::size_t j = 0; j < joint_count; ++j)
    rig.head[j] = rig.position[j == 0 ? 0 : std::size_t(bones.joints[j].parent)];
  rig.translation.resize(joint_count);
  rig.translation[0] = rig.head[0];
  for(std::size_t j = 1; j < joint_count; ++j)
  {
    const std::array<double, 3>&p = rig.head[std::size_t(bones.joints[j].parent)], &q = rig.head[j];
    rig.translation[j] = {{q[0] - p[0], q[1] - p[1], q[2] - p[2]}};
  }
  return rig;
}

inline std::string rig_joint_name(std::size_t j)
{
  return j == 0 ? std::string("root") : "bone_" + std::to_string(j);
}

// The edge graph of a polygon soup, each edge both ways with its length (an edge shared by two
// polygons appears twice, which the shortest paths do not mind).
struct Mesh_edge_graph
{
  std::vector<std::vector<std::pair<std::size_t, double> > > neighbours;
};

// Shortest paths along the edges (Dijkstra) from the vertices whose `distance` is 0, the others
// being infinite: an edge from u to v costs `step(u)` times its length, and v is reached only while
// `within(v, d)`; `reached(v, u)` is called each time v's distance improves, from u.
template <class Step, class Within, class Reached>
void shortest_paths_along_edges(const Mesh_edge_graph& graph, std::vector<double>& distance, const Step& step,
                                const Within& within, const Reached& reached)
{
  typedef std::pair<double, std::size_t> Queued; // (distance, vertex), nearest first
  std::priority_queue<Queued, std::vector<Queued>, std::greater<Queued> > queue;
  for(std::size_t i = 0; i < distance.size(); ++i)
    if(distance[i] == 0.)
      queue.emplace(0., i);
  while(!queue.empty())
  {
    const Queued top = queue.top();
    queue.pop();
    if(top.first > distance[top.second])
      continue;
    const double factor = step(top.second);
    for(const auto& edge : graph.neighbours[top.second])
    {
      const double d = top.first + factor * edge.second;
      if(d < distance[edge.first] && within(edge.first, d))
      {
        reached(edge.first, top.second);
        distance[edge.first] = d;
        queue.emplace(d, edge.first);
      }
    }
  }
}

template <class Point>
Mesh_edge_graph mesh_edge_graph(const std::vector<Point>& points, const std::vector<std::vector<std::size_t> >& polygons,
                                const std::string& function)
{
  Mesh_edge_graph g;
  g.neighbours.resize(points.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const std::vector<std::size_t>& polygon = polygons[f];
    for(std::size_t i = 0; i < polygon.size(); ++i)
    {
      const std::size_t a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      if(a >= points.size() || b >= points.size())
        throw export_error(function, "polygon " + std::to_string(f) + " has vertex " + std::to_string((std::max)(a, b))
                                       + " (there are " + std::to_string(points.size()) + " points)");
      if(a == b)
        continue;
      const double length = distance(coordinates(points[a]), coordinates(points[b]));
      g.neighbours[a].emplace_back(b, length);
      g.neighbours[b].emplace_back(a, length);
    }
  }
  return g;
}

// Distance from p to the segment [a, b] (to a when a == b).
inline double distance_to_segment(const std::array<double, 3>& p, const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double t = uu > 0. ? (std::max)(0., (std::min)(1., (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / uu)) : 0.;
  const std::array<double, 3> q{{a[0] + t * u[0], a[1] + t * u[1], a[2] + t * u[2]}};
  return distance(p, q);
}

// 1 at t = 0, 0 from t = 1 on, with zero slope at both ends (1 - smoothstep), so that a weight
// fades in and out without a kink.
inline double blend_falloff(double t)
{
  return t >= 1. ? 0. : 1. - t * t * (3. - 2. * t);
}

// --- Little-endian binary output for GLB (independent of the host's byte order)
inline void append_u32(std::string& bytes, std::uint32_t v)
{
  for(int k = 0; k < 4; ++k)
    bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
}

inline void append_u16(std::string& bytes, std::uint16_t v)
{
  bytes.push_back(static_cast<char>(v & 0xFFu));
  bytes.push_back(static_cast<char>((v >> 8) & 0xFFu));
}

inline void append_float(std::string& bytes, float v)
{
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  append_u32(bytes, u);
}

} // namespace Mesh_contraction_internal

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Writes `skeleton` to `out` in the standard SWC format (one sample a line:
/// `id type x y z radius parent`, ids from 1, parent -1 at a root), which neuron tools (NEURON,
/// MorphIO and NeuroM, Vaa3D, the TREES toolbox) read.
///
/// SWC holds a forest, the skeleton is a graph: the samples are the nodes in the order of a
/// breadth-first search from `root` (neighbours in the graph's order), then of one from the smallest
/// node of each other component, each node's parent being the node that the search reached it from.
/// An edge that the search did not use (one per independent cycle) cannot be written as a parent:
/// each is a comment line `# cycle edge A B` (the SWC ids of its ends, A < B) in the header, so that
/// readers that skip comments read a tree and readers that want the graph get it back.
///
/// Types: 1 (soma) at `root`, so that neuron tools show the root as a one-point soma of the node's
/// radius; 3 (dendrite) at every other node. Not 0 (undefined): MorphIO, and NeuroM through it,
/// reject a sample of type 0. The radius column is the node's `radius`. Numbers are written with 10
/// significant digits in the classic locale.
///
/// \tparam Skeleton as for `skeleton_branches()`: nodes with `point` and `radius`.
/// \param out the stream to write to
/// \param skeleton the skeleton (pruned or not)
/// \param root the node written first, with type 1: `skeleton_root()` or one the user picks
/// \pre `skeleton` has no self-loop (those are not written).
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `root` is not a node, or
///         (`NON_FINITE_POINT`) if a node's point or radius is not finite.
template <class Skeleton>
void write_skeleton_SWC(std::ostream& out, const Skeleton& skeleton, std::size_t root)
{
  namespace I = Mesh_contraction_internal;
  const std::size_t n = boost::num_vertices(skeleton), none = (std::numeric_limits<std::size_t>::max)();
  if(root >= n)
    throw I::export_error("write_skeleton_SWC", "the root " + std::to_string(root) + " is not a node (the skeleton has "
                                                  + std::to_string(n) + " nodes)");
  // === Spanning forest by breadth-first search, root first
  std::vector<std::size_t> order, parent(n, none);
  order.reserve(n);
  std::vector<char> reached(n, 0);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> tree_edge_count; // parallel edges: one is the tree's
  const auto search_from = [&](std::size_t start) {
    reached[start] = 1;
    std::size_t head = order.size();
    order.push_back(start);
    while(head < order.size())
    {
      const std::size_t k = order[head++];
      for(auto a : CGAL::make_range(boost::adjacent_vertices(k, skeleton)))
      {
        const std::size_t m = static_cast<std::size_t>(a);
        if(reached[m])
          continue;
        reached[m] = 1;
        parent[m] = k;
        order.push_back(m);
        ++tree_edge_count[std::minmax(k, m)];
      }
    }
  };
  search_from(root);
  for(std::size_t k = 0; k < n; ++k)
    if(!reached[k])
      search_from(k);
  std::vector<std::size_t> swc_id(n);
  for(std::size_t i = 0; i < n; ++i)
    swc_id[order[i]] = i + 1;
  std::vector<std::pair<std::size_t, std::size_t> > cycle_edges;
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
  {
    const std::size_t a = static_cast<std::size_t>(boost::source(e, skeleton)), b = static_cast<std::size_t>(boost::target(e, skeleton));
    if(a == b)
      continue;
    const auto tree_edge = tree_edge_count.find(std::minmax(a, b));
    if(tree_edge != tree_edge_count.end() && tree_edge->second > 0)
      --tree_edge->second;
    else
      cycle_edges.push_back(std::minmax(swc_id[a], swc_id[b]));
  }
  std::sort(cycle_edges.begin(), cycle_edges.end());
  // === Header, cycle edges, samples
  std::ostringstream s = I::classic_stream(10);
  s << "# SWC of a curve skeleton (CGAL Mesh_contraction_skeletonization)\n"
    << "# id type x y z radius parent\n"
    << "# root: sample 1 (skeleton node " << root << "), type 1 (soma); other samples type 3\n"
    << "# " << cycle_edges.size() << " cycle edges, not in the parent column:\n";
  for(const auto& e : cycle_edges)
    s << "# cycle edge " << e.first << ' ' << e.second << '\n';
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = order[i];
    const std::array<double, 3> p = I::coordinates(skeleton[k].point);
    const double radius = skeleton[k].radius;
    if(!I::is_finite(p) || !std::isfinite(radius))
      throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::NON_FINITE_POINT,
                                                   "write_skeleton_SWC: node " + std::to_string(k)
                                                     + " has a non-finite point or radius");
    s << i + 1 << ' ' << (k == root ? 1 : 3) << ' ' << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << radius << ' ';
    if(parent[k] == none)
      s << -1;
    else
      s << swc_id[parent[k]];
    s << '\n';
  }
  out << s.str();
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Writes the rig of `bones` in its rest pose to `out` as BVH (Biovision hierarchy), which Blender,
/// three.js, MotionBuilder and most animation tools import.
///
/// **The rig: one BVH joint per bone, at the bone's head**, as in motion-capture files. BVH joint 0,
/// `ROOT root`, is the root joint; BVH joint j > 0, `JOINT bone_<j>`, is the bone that ends at
/// joint j of `bones` (from parent(j) to j), placed at its head, the position of parent(j), and
/// nested in BVH joint parent(j). Rotating BVH joint j turns that bone and everything below joint j
/// about parent(j), on its own: the bones that leave the same joint (the legs at the hips) are
/// sibling BVH joints at that joint's position, which turn independently, where one BVH joint per
/// skeleton joint would turn them together. BVH joint `bone_<j>` is rig joint j, the joint id j of
/// `bones` and of `skinning_weights()` (`root`: 0); the file nests the joints depth first, so that
/// its order is not the order of the ids.
///
/// - Children are nested in the order of their ids. The root has 6 channels (`Xposition Yposition
///   Zposition Zrotation Xrotation Yrotation`), the other joints 3 (`Zrotation Xrotation Yrotation`).
/// - `OFFSET` of BVH joint j > 0: its head minus its parent's head, i.e. the position of parent(j)
///   minus that of parent(parent(j)), 0 for the bones that leave the root. The root's `OFFSET` is 0
///   and its position is in the position channels of the motion: readers disagree on whether those
///   channels are absolute (Blender subtracts the rest offset) or added to the offset (three.js),
///   and with a zero root offset both read the root at its position, as in motion-capture files.
/// - A BVH joint without children (a bone that ends at a leaf of `bones`) ends with an `End Site`
///   at the bone's tail: offset the position of j minus that of parent(j), so that the tip of every
///   limb is in the file and readers that make a bone from each joint to its children or its end
///   site (Blender) get the limb's last bone at its length. A root without children has an `End Site`
///   of offset 0.
/// - `MOTION`: one frame (`Frame Time` 1/30 s) of the rest pose: the root's position, then zeros.
///
/// Numbers are written with 10 significant digits in the classic locale.
///
/// \tparam Point as for `Bone_skeleton`: x(), y(), z() convertible with `CGAL::to_double()`.
/// \param out the stream to write to
/// \param bones the bone skeleton, from `bone_skeleton()`
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `bones` has no joint, its
///         root is not joint 0 without parent, a parent comes after its child, or a position is not
///         finite.
template <class Point>
void write_bone_skeleton_BVH(std::ostream& out, const Bone_skeleton<Point>& bones)
{
  namespace I = Mesh_contraction_internal;
  I::check_bone_skeleton(bones, "write_bone_skeleton_BVH");
  const std::vector<std::vector<std::size_t> > children = I::bone_children(bones);
  const I::Bone_rig rig = I::bone_rig(bones);
  const std::vector<std::array<double, 3> >& xyz = rig.position;
  std::ostringstream s = I::classic_stream(10);
  const auto indent = [&](std::size_t depth) { s << std::string(depth, '\t'); };
  const auto offset = [&](std::size_t depth, const std::array<double, 3>& v) {
    indent(depth);
    s << "OFFSET " << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
  };
  // Depth first with an explicit stack: a bone skeleton kept at every node can be deeper than the
  // call stack allows. Each entry: a joint and the next child to write.
  s << "HIERARCHY\n";
  std::vector<std::pair<std::size_t, std::size_t> > stack{{0, 0}};
  std::vector<std::size_t> written; // rig joints in the order of their channels
  while(!stack.empty())
  {
    const std::size_t j = stack.back().first, next_child = stack.back().second, depth = stack.size() - 1;
    if(next_child == 0) // first visit: the rig joint's header
    {
      written.push_back(j);
      indent(depth);
      s << (j == 0 ? "ROOT " : "JOINT ") << I::rig_joint_name(j) << '\n';
      indent(depth);
      s << "{\n";
      offset(depth + 1, j == 0 ? std::array<double, 3>{{0., 0., 0.}} : rig.translation[j]);
      indent(depth + 1);
      s << (j == 0 ? "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                   : "CHANNELS 3 Zrotation Xrotation Yrotation\n");
    }
    if(next_child < children[j].size())
    {
      ++stack.back().second;
      stack.emplace_back(children[j][next_child], 0);
      continue;
    }
    if(children[j].empty()) // the bone's tail, joint j, from its head, parent(j)
    {
      std::array<double, 3> tip{{0., 0., 0.}};
      if(j != 0)
      {
        const std::array<double, 3>&p = rig.head[j], &q = xyz[j];
        tip = {{q[0] - p[0], q[1] - p[1], q[2] - p[2]}};
      }
      indent(depth + 1);
      s << "End Site\n";
      indent(depth + 1);
      s << "{\n";
      offset(depth + 2, tip);
      indent(depth + 1);
      s << "}\n";
    }
    indent(depth);
    s << "}\n";
    stack.pop_back();
  }
  s << "MOTION\nFrames: 1\nFrame Time: 0.0333333\n";
  for(std::size_t i = 0; i < written.size(); ++i)
  {
    if(written[i] == 0)
      s << xyz[0][0] << ' ' << xyz[0][1] << ' ' << xyz[0][2] << " 0 0 0";
    else
      s << " 0 0 0";
  }
  s << '\n';
  out << s.str();
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Per-vertex skinning weights, as glTF's `JOINTS_0` and `WEIGHTS_0` attributes hold them: up to four
/// joints a vertex. Made by `skinning_weights()`, written by `write_skinned_mesh_glTF()`.
struct Skinning_weights
{
  /// Per vertex, up to 4 joint ids: `Bone_skeleton` joint ids, id j > 0 standing for joint j's bone
  /// (the rig joint at the bone's head, see `write_bone_skeleton_BVH()`), 0 for the root; they are
  /// the glTF skin's joint indices. An unused slot has joint 0 and weight 0.
  std::vector<std::array<std::uint16_t, 4> > joints;
  /// Per vertex, the weights of `joints`: in [0, 1], decreasing, summing to 1.
  std::vector<std::array<float, 4> > weights;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Skinning weights of a polygon mesh on a bone skeleton, from the mapping of its vertices to bones.
///
/// - **Which rig joint moves a bone's vertices.** The rig of `write_bone_skeleton_BVH()` and
///   `write_skinned_mesh_glTF()` has one joint per bone, at the bone's head: rig joint j > 0 is
///   joint j's bone, from parent(j) to j, and turns about parent(j); rig joint 0 is the root. A
///   vertex of joint j's bone (`joint_of_vertex[i]` = j) gets rig joint j, the root's own vertices
///   rig joint 0: the weights' joint ids are the ids of `joint_of_vertex`. So the bones that leave
///   the same joint (the legs at the hips) move each with its own rig joint, independently; on a
///   bent tube rooted at one end, the first segment goes with rig joint 1 (about the end) and the
///   second with rig joint 2 (about the bend).
/// - **Unmapped vertices** (`joint_of_vertex[i]` is `std::numeric_limits<std::size_t>::max()`) take
///   the bone of the nearest mapped vertex along the mesh's edges, or the root's where none is
///   connected.
/// - **Blending across bone boundaries**, so that a bend does not crease or tear the surface: a vertex
///   i keeps weight 1 for its own bone's joint and gets weight \f$ f(d_J(i) / h(i)) \f$ for each
///   other joint J within geodesic distance \f$ d_J(i) < h(i) \f$ of the vertices of J's bone
///   (shortest paths along the mesh's edges, measured from the boundary between the two bones'
///   vertex sets: the middle of the edges that leave J's vertices), where
///   \f$ f(t) = 1 - 3t^2 + 2t^3 \f$ fades from 1 to 0 with zero slope at both ends. The band's half-width \f$ h(i) \f$ is `blend_width` times the radius of the vertex's
///   bone, at least the mean length of the vertex's edges: the blend scales with the limb's
///   thickness, not with the mesh's resolution. A bone's radius is the median distance of its
///   vertices to its segment (to the root's position for the root's own vertices): the median and
///   not each vertex's distance, because a skeleton cuts the corner at a bend, where the distance
///   of the vertices on the bend's outside to the bone drops. On the two ends of an edge that
///   crosses a boundary the two bones' joints weigh about 1/2 each, at a bend as between two bones
///   that leave the same joint; a vertex farther than \f$ h \f$ from every other bone's vertices is
///   weighted to its bone's joint alone. The 4 largest weights are kept
///   (ties: the smaller joint id), normalised to sum 1 and sorted in decreasing order.
///
/// \tparam Point as for `Bone_skeleton`: x(), y(), z() convertible with `CGAL::to_double()`.
/// \param points the mesh's vertex positions
/// \param polygons the mesh's faces, as indices into `points`
/// \param bones the bone skeleton, from `bone_skeleton()`
/// \param joint_of_vertex for each vertex, the joint whose bone it belongs to
///        (`Bone_skeleton::joint_of_node` of its node, as `bone_of_each_vertex()` gives it), or
///        `std::numeric_limits<std::size_t>::max()`
/// \param blend_width the half-width of the blend band in units of the bone's radius, \f$ \ge 0 \f$;
///        0: each vertex weighted to one joint. The default, 1, blends over about one limb diameter
///        around each joint.
/// \returns one entry per vertex; the joint ids are `Bone_skeleton` joint ids (j: joint j's bone),
///          which are the rig joints of `write_bone_skeleton_BVH()` (`bone_<j>`, `root` for 0) and
///          the skin's joint indices of `write_skinned_mesh_glTF()`.
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `joint_of_vertex` does
///         not have one entry per point or names a joint that does not exist, a polygon names a
///         vertex that does not exist, `blend_width` is negative or not finite, `bones` has more than
///         65536 joints or is not as `bone_skeleton()` makes it (see `write_bone_skeleton_BVH()`).
template <class Point>
Skinning_weights skinning_weights(const std::vector<Point>& points, const std::vector<std::vector<std::size_t> >& polygons,
                                  const Bone_skeleton<Point>& bones, const std::vector<std::size_t>& joint_of_vertex,
                                  double blend_width = 1.)
{
  namespace I = Mesh_contraction_internal;
  const std::string function = "skinning_weights";
  I::check_bone_skeleton(bones, function);
  const std::size_t n = points.size(), joint_count = bones.joints.size(), none = (std::numeric_limits<std::size_t>::max)();
  if(joint_count > 65536)
    throw I::export_error(function, std::to_string(joint_count) + " joints: glTF's joint ids are 16-bit (at most 65536 joints)");
  if(joint_of_vertex.size() != n)
    throw I::export_error(function, "joint_of_vertex has " + std::to_string(joint_of_vertex.size()) + " entries for "
                                      + std::to_string(n) + " points");
  for(std::size_t i = 0; i < n; ++i)
    if(joint_of_vertex[i] != none && joint_of_vertex[i] >= joint_count)
      throw I::export_error(function, "vertex " + std::to_string(i) + " is on joint " + std::to_string(joint_of_vertex[i])
                                        + " (there are " + std::to_string(joint_count) + " joints)");
  if(!(blend_width >= 0. && std::isfinite(blend_width)))
    throw I::export_error(function, "the blend width " + std::to_string(blend_width) + " is not a finite number >= 0");
  const I::Mesh_edge_graph graph = I::mesh_edge_graph(points, polygons, function);
  std::vector<std::array<double, 3> > xyz(n);
  for(std::size_t i = 0; i < n; ++i)
    xyz[i] = I::coordinates(points[i]);
  const double infinity = std::numeric_limits<double>::infinity();

  // === Every vertex gets a bone: its own, else the nearest mapped vertex's along the edges, else the
  // root's. A vertex moves with its bone's rig joint (rig joint 0, the root, for the root's own).
  std::vector<std::size_t> bone = joint_of_vertex;
  {
    std::vector<double> distance(n, infinity);
    for(std::size_t i = 0; i < n; ++i)
      if(bone[i] != none)
        distance[i] = 0.;
    I::shortest_paths_along_edges(
      graph, distance, [](std::size_t) { return 1.; }, [](std::size_t, double) { return true; },
      [&](std::size_t v, std::size_t from) { bone[v] = bone[from]; });
    for(std::size_t& b : bone)
      if(b == none)
        b = 0;
  }

  // === The band's half-width: blend_width times the bone's radius, at least the mean edge length
  std::vector<std::vector<double> > distances_to_bone(joint_count);
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t head = bone[i] == 0 ? 0 : std::size_t(bones.joints[bone[i]].parent);
    const std::array<double, 3> start = I::coordinates(bones.joints[head].position),
                                end = I::coordinates(bones.joints[bone[i]].position);
    distances_to_bone[bone[i]].push_back(I::distance_to_segment(xyz[i], start, end));
  }
  std::vector<double> bone_radius(joint_count, 0.);
  for(std::size_t j = 0; j < joint_count; ++j)
    if(!distances_to_bone[j].empty())
    {
      std::vector<double>& d = distances_to_bone[j];
      std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
      bone_radius[j] = d[d.size() / 2];
    }
  std::vector<double> band(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
  {
    double mean_edge = 0.;
    for(const auto& edge : graph.neighbours[i])
      mean_edge += edge.second / double(graph.neighbours[i].size());
    band[i] = blend_width * (std::max)(bone_radius[bone[i]], mean_edge);
  }

  // === For each rig joint, the vertices of other bones within their band from its bone's vertices
  // (from the boundary between the two vertex sets)
  std::vector<std::vector<std::size_t> > vertices_of_joint(joint_count);
  for(std::size_t i = 0; i < n; ++i)
    vertices_of_joint[bone[i]].push_back(i);
  std::vector<std::vector<std::pair<double, std::size_t> > > candidates(n); // (weight, joint)
  for(std::size_t i = 0; i < n; ++i)
    candidates[i].emplace_back(1., bone[i]);
  std::vector<double> distance(n, infinity);
  std::vector<std::size_t> touched;
  for(std::size_t joint = 0; joint < joint_count && blend_width > 0.; ++joint)
  {
    if(vertices_of_joint[joint].empty())
      continue;
    for(std::size_t i : vertices_of_joint[joint])
    {
      distance[i] = 0.;
      touched.push_back(i);
    }
    I::shortest_paths_along_edges(
      graph, distance,
      // the boundary is at the middle of the edges that leave the joint's vertices
      [&](std::size_t u) { return bone[u] == joint ? 0.5 : 1.; },
      // beyond its band a vertex neither takes this joint nor passes it on
      [&](std::size_t v, double d) { return d < band[v]; },
      [&](std::size_t v, std::size_t) {
        if(distance[v] == infinity)
          touched.push_back(v);
      });
    for(std::size_t v : touched)
    {
      if(bone[v] != joint)
        candidates[v].emplace_back(I::blend_falloff(distance[v] / band[v]), joint);
      distance[v] = infinity;
    }
    touched.clear();
  }

  // === The 4 largest, normalised, decreasing
  Skinning_weights result;
  result.joints.resize(n);
  result.weights.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    std::vector<std::pair<double, std::size_t> >& c = candidates[i];
    std::sort(c.begin(), c.end(), [](const std::pair<double, std::size_t>& a, const std::pair<double, std::size_t>& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    while(!c.empty() && !(c.back().first > 0.))
      c.pop_back();
    c.resize((std::min)(c.size(), std::size_t(4)));
    double sum = 0.;
    for(const auto& w : c)
      sum += w.first;
    std::array<std::uint16_t, 4> joints{{0, 0, 0, 0}};
    std::array<float, 4> weights{{0.f, 0.f, 0.f, 0.f}};
    float others = 0.f;
    for(std::size_t k = 1; k < c.size(); ++k)
    {
      joints[k] = static_cast<std::uint16_t>(c[k].second);
      weights[k] = static_cast<float>(c[k].first / sum);
      others += weights[k];
    }
    // the first weight takes what rounding to float left, so that the sum is 1 in float too
    joints[0] = static_cast<std::uint16_t>(c[0].second);
    weights[0] = 1.f - others;
    result.joints[i] = joints;
    result.weights[i] = weights;
  }
  return result;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Writes a binary glTF 2.0 file (GLB) of the mesh skinned on the bone skeleton, which Blender,
/// three.js, Babylon.js and the Khronos sample viewer open, and which the Khronos glTF validator
/// accepts without error or warning (tested).
///
/// - **Mesh**: one primitive of triangles (each polygon fan-triangulated from its first vertex;
///   triangles with a repeated vertex and polygons of fewer than 3 vertices are left out),
///   `POSITION` (float, with its min and max), `JOINTS_0` (unsigned short vec4) and `WEIGHTS_0`
///   (float vec4) from `weights`, indices as unsigned int. No normals: viewers compute flat ones, as
///   the glTF specification requires.
/// - **Nodes: the rig, one node per bone at the bone's head** (as Blender's glTF exports have it,
///   and as `write_bone_skeleton_BVH()` writes it). Node 0 (name `root`) is the root joint, with
///   translation the root's position. Node j > 0 (name `bone_<j>`) is the bone that ends at joint j
///   of `bones`, from parent(j) to j: its head is the position of parent(j), it is a child of node
///   parent(j), and its translation is its head minus its parent node's head (0 for the bones that
///   leave the root). No rotation. Rotating node j turns exactly that bone, and what hangs below
///   joint j, about parent(j): the bones that leave the same joint are sibling nodes at that joint,
///   which a viewer or a rigger poses each on its own (with one node per skeleton joint they would
///   turn about one node, together). glTF has no bone tails: a limb's tip is in its vertices. Node J
///   (J joints) holds the mesh and the skin (name `mesh`, no transform, as a skinned mesh's node
///   must be). The scene's roots: node 0 and node J.
/// - **Skin**: its joints are nodes 0 .. J-1 in order, so that a joint id of `weights` (a vertex of
///   joint j's bone is weighted to j) is a skin joint index; `skeleton` is node 0; the inverse bind
///   matrices are the translations by minus each node's head, in the scene's frame (the rest pose
///   has no rotation).
///
/// \tparam Point as for `Bone_skeleton`: x(), y(), z() convertible with `CGAL::to_double()`.
/// \param out the stream to write to (open it in binary mode)
/// \param points the mesh's vertex positions
/// \param polygons the mesh's faces, as indices into `points`
/// \param bones the bone skeleton, from `bone_skeleton()`
/// \param weights per vertex, from `skinning_weights()` for these points and `bones`
/// \throws Mesh_contraction_skeletonization_error (`INVALID_PARAMETER`) if `points` is empty, no
///         polygon makes a triangle, a polygon names a vertex that does not exist, `weights` does not
///         have one entry per point or names a joint that does not exist, `bones` has more than
///         65536 joints or is not as `bone_skeleton()` makes it; (`NON_FINITE_POINT`) if a point is
///         not finite.
template <class Point>
void write_skinned_mesh_glTF(std::ostream& out, const std::vector<Point>& points, const std::vector<std::vector<std::size_t> >& polygons,
                             const Bone_skeleton<Point>& bones, const Skinning_weights& weights)
{
  namespace I = Mesh_contraction_internal;
  const std::string function = "write_skinned_mesh_glTF";
  I::check_bone_skeleton(bones, function);
  const std::size_t n = points.size(), joint_count = bones.joints.size();
  if(n == 0)
    throw I::export_error(function, "the mesh has no point");
  if(joint_count > 65536)
    throw I::export_error(function, std::to_string(joint_count) + " joints: glTF's joint ids are 16-bit (at most 65536 joints)");
  if(weights.joints.size() != n || weights.weights.size() != n)
    throw I::export_error(function, "the weights have " + std::to_string(weights.joints.size()) + " joint and "
                                      + std::to_string(weights.weights.size()) + " weight entries for " + std::to_string(n)
                                      + " points");
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t k = 0; k < 4; ++k)
    {
      if(weights.joints[i][k] >= joint_count)
        throw I::export_error(function, "vertex " + std::to_string(i) + " is weighted to joint " + std::to_string(weights.joints[i][k])
                                          + " (there are " + std::to_string(joint_count) + " joints)");
      if(!(weights.weights[i][k] >= 0.f && weights.weights[i][k] <= 1.f))
        throw I::export_error(function, "vertex " + std::to_string(i) + " has a weight outside [0, 1]");
    }
  // === Triangles
  std::vector<std::uint32_t> indices;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const std::vector<std::size_t>& polygon = polygons[f];
    for(std::size_t v : polygon)
      if(v >= n)
        throw I::export_error(function, "polygon " + std::to_string(f) + " has vertex " + std::to_string(v) + " (there are "
                                          + std::to_string(n) + " points)");
    for(std::size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      const std::size_t a = polygon[0], b = polygon[k], c = polygon[k + 1];
      if(a == b || b == c || a == c)
        continue; // the validator flags degenerate triangles, and they draw nothing
      for(std::size_t v : {a, b, c})
        indices.push_back(static_cast<std::uint32_t>(v));
    }
  }
  if(indices.empty())
    throw I::export_error(function, "no polygon makes a triangle");

  // === Binary buffer: positions, indices, joints, weights, inverse bind matrices (all 4-byte aligned)
  std::string bin;
  std::array<float, 3> low{{0.f, 0.f, 0.f}}, high{{0.f, 0.f, 0.f}};
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::array<double, 3> p = I::coordinates(points[i]);
    if(!I::is_finite(p))
      throw Mesh_contraction_skeletonization_error(Mesh_contraction_skeletonization_error::NON_FINITE_POINT,
                                                   function + ": point " + std::to_string(i) + " is not finite");
    for(std::size_t k = 0; k < 3; ++k)
    {
      const float x = static_cast<float>(p[k]);
      low[k] = (i == 0) ? x : (std::min)(low[k], x);
      high[k] = (i == 0) ? x : (std::max)(high[k], x);
      I::append_float(bin, x);
    }
  }
  const std::size_t positions_offset = 0, indices_offset = bin.size();
  for(std::uint32_t v : indices)
    I::append_u32(bin, v);
  const std::size_t joints_offset = bin.size();
  for(const auto& j : weights.joints)
    for(std::uint16_t id : j)
      I::append_u16(bin, id);
  const std::size_t weights_offset = bin.size();
  for(const auto& w : weights.weights)
    for(float x : w)
      I::append_float(bin, x);
  const std::size_t matrices_offset = bin.size();
  const I::Bone_rig rig = I::bone_rig(bones);
  for(std::size_t j = 0; j < joint_count; ++j)
  {
    const std::array<double, 3>& head = rig.head[j];
    const float matrix[16] = {1.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, // column-major
                              static_cast<float>(-head[0]), static_cast<float>(-head[1]), static_cast<float>(-head[2]), 1.f};
    for(float x : matrix)
      I::append_float(bin, x);
  }
  const std::size_t bin_length = bin.size();

  // === JSON
  std::ostringstream json = I::classic_stream(9); // 9 digits: a float read back is the same float
  const auto triple = [&](const std::array<double, 3>& v) { json << '[' << v[0] << ',' << v[1] << ',' << v[2] << ']'; };
  const auto view = [&](std::size_t offset, std::size_t length, const char* target) {
    json << "{\"buffer\":0,\"byteOffset\":" << offset << ",\"byteLength\":" << length << target << '}';
  };
  json << "{\"asset\":{\"version\":\"2.0\",\"generator\":\"CGAL Mesh_contraction_skeletonization\"},"
       << "\"buffers\":[{\"byteLength\":" << bin_length << "}],\"bufferViews\":[";
  view(positions_offset, indices_offset - positions_offset, ",\"target\":34962");
  json << ',';
  view(indices_offset, joints_offset - indices_offset, ",\"target\":34963");
  json << ',';
  view(joints_offset, weights_offset - joints_offset, ",\"target\":34962");
  json << ',';
  view(weights_offset, matrices_offset - weights_offset, ",\"target\":34962");
  json << ',';
  view(matrices_offset, bin_length - matrices_offset, "");
  json << "],\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" << n << ",\"type\":\"VEC3\",\"min\":";
  triple({{double(low[0]), double(low[1]), double(low[2])}});
  json << ",\"max\":";
  triple({{double(high[0]), double(high[1]), double(high[2])}});
  json << "},{\"bufferView\":1,\"componentType\":5125,\"count\":" << indices.size() << ",\"type\":\"SCALAR\"}"
       << ",{\"bufferView\":2,\"componentType\":5123,\"count\":" << n << ",\"type\":\"VEC4\"}"
       << ",{\"bufferView\":3,\"componentType\":5126,\"count\":" << n << ",\"type\":\"VEC4\"}"
       << ",{\"bufferView\":4,\"componentType\":5126,\"count\":" << joint_count << ",\"type\":\"MAT4\"}],"
       << "\"meshes\":[{\"name\":\"mesh\",\"primitives\":[{\"attributes\":{\"POSITION\":0,\"JOINTS_0\":2,\"WEIGHTS_0\":3},"
       << "\"indices\":1,\"mode\":4}]}],\"nodes\":[";
  const std::vector<std::vector<std::size_t> > children = I::bone_children(bones);
  for(std::size_t j = 0; j < joint_count; ++j)
  {
    json << "{\"name\":\"" << I::rig_joint_name(j) << "\",\"translation\":";
    triple(rig.translation[j]);
    if(!children[j].empty())
    {
      json << ",\"children\":[";
      for(std::size_t k = 0; k < children[j].size(); ++k)
        json << (k ? "," : "") << children[j][k];
      json << ']';
    }
    json << "},";
  }
  json << "{\"name\":\"mesh\",\"mesh\":0,\"skin\":0}],"
       << "\"skins\":[{\"name\":\"bone_skeleton\",\"inverseBindMatrices\":4,\"skeleton\":0,\"joints\":[";
  for(std::size_t j = 0; j < joint_count; ++j)
    json << (j ? "," : "") << j;
  json << "]}],\"scenes\":[{\"nodes\":[0," << joint_count << "]}],\"scene\":0}";
  std::string json_text = json.str();
  json_text.resize((json_text.size() + 3) / 4 * 4, ' '); // chunks are 4-byte aligned: JSON pads with spaces
  bin.resize((bin.size() + 3) / 4 * 4, '\0');

  // === GLB: header, JSON chunk, BIN chunk
  std::string glb;
  I::append_u32(glb, 0x46546C67u); // "glTF"
  I::append_u32(glb, 2u);
  I::append_u32(glb, static_cast<std::uint32_t>(12 + 8 + json_text.size() + 8 + bin.size()));
  I::append_u32(glb, static_cast<std::uint32_t>(json_text.size()));
  I::append_u32(glb, 0x4E4F534Au); // "JSON"
  glb += json_text;
  I::append_u32(glb, static_cast<std::uint32_t>(bin.size()));
  I::append_u32(glb, 0x004E4942u); // "BIN\0"
  glb += bin;
  out.write(glb.data(), static_cast<std::streamsize>(glb.size()));
}

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_SKELETON_EXPORT_H

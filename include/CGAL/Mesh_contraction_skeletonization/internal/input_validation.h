// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Input validation: the checks behind the class's documented preconditions
//
// The contraction needs a well-defined Laplacian at every vertex (paper, Section 7, "Limitations"):
// a closed, 2-manifold triangle mesh with finite coordinates. Each violation a user's data can
// cause becomes a Mesh_contraction_skeletonization_error naming the first offending element, so that
// bad input never reaches the solver (where it would crash, hang or give NaN).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INPUT_VALIDATION_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INPUT_VALIDATION_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/Indexed_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/box_diagonal.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/functional/hash.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Mesh_contraction_internal {

/// Number of boundary cycles (holes) of `tm`.
template <class TriangleMesh>
std::size_t number_of_boundary_loops(const TriangleMesh& tm)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::unordered_set<halfedge_descriptor, boost::hash<halfedge_descriptor> > visited;
  std::size_t loops = 0;
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!is_border(h, tm) || visited.count(h))
      continue;
    ++loops;
    halfedge_descriptor g = h;
    do
    {
      visited.insert(g);
      g = next(g, tm);
    } while(g != h && !visited.count(g));
  }
  return loops;
}

// Vertex descriptor -> a non-negative number (position in vertices(tm) here). Descriptors that are
// integers (Surface_mesh's indices) use an array, which saves most of the validation's time (a hash
// map takes 0.14-0.23 s at 416k vertices); others (Polyhedron_3's handles, OpenMesh) a hash map.
template <class VertexDescriptor, bool is_integer = std::is_convertible<VertexDescriptor, std::size_t>::value>
class Vertex_numbering
{
public:
  void reserve(std::size_t n) { index_.reserve(n); }
  void add(VertexDescriptor v, int i) { index_.emplace(v, i); }
  int at(VertexDescriptor v) const { return index_.at(v); }
  int find(VertexDescriptor v) const
  {
    const auto it = index_.find(v);
    return it == index_.end() ? -1 : it->second;
  }

private:
  std::unordered_map<VertexDescriptor, int, boost::hash<VertexDescriptor> > index_;
};

template <class VertexDescriptor>
class Vertex_numbering<VertexDescriptor, true>
{
public:
  void reserve(std::size_t n) { index_.reserve(n); }
  void add(VertexDescriptor v, int i)
  {
    const std::size_t k = static_cast<std::size_t>(v);
    if(k >= index_.size())
      index_.resize(k + 1, -1);
    index_[k] = i;
  }
  int at(VertexDescriptor v) const
  {
    const std::size_t k = static_cast<std::size_t>(v);
    if(k >= index_.size() || index_[k] < 0)
      throw std::out_of_range("Vertex_numbering: a face refers to a vertex that vertices() does not list");
    return index_[k];
  }
  int find(VertexDescriptor v) const
  {
    const std::size_t k = static_cast<std::size_t>(v);
    return k < index_.size() ? index_[k] : -1;
  }

private:
  std::vector<int> index_;
};

inline std::array<double, 3> coordinates_of(const std::array<double, 3>& p) { return p; }
template <class Point>
std::array<double, 3> coordinates_of(const Point& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// Coordinates the pipeline can compute with: every step squares lengths (distances, areas, the
/// normal equations), so a coordinate above 1e150 in magnitude overflows and a mesh less than 1e-150
/// across underflows. On an octahedron scaled by s the skeleton is the scaled one from s = 1e-160 to
/// 1e153; at 1e155 a squared distance overflows and CGAL's exact predicates, given an infinity, stop
/// the program (SIGFPE from GMP); at 1e-200 every node lands on 0. The bounds leave a margin on both
/// sides. Only the vertices of `faces` count (an unused vertex is ignored by
/// the pipeline). Throws COORDINATE_OUT_OF_RANGE, naming the value and what to do.
inline void check_coordinate_range(double largest, const std::array<double, 3>& low, const std::array<double, 3>& high)
{
  typedef Mesh_contraction_skeletonization_error Error;
  const double largest_coordinate = 1e150, smallest_diagonal = 1e-150;
  std::ostringstream value;
  value.precision(3);
  if(largest > largest_coordinate)
  {
    value << largest;
    throw Error(Error::COORDINATE_OUT_OF_RANGE, "a vertex coordinate has magnitude " + value.str()
                                                  + ", above 1e150: squared lengths would overflow (rescale the mesh)");
  }
  const double diagonal = box_diagonal(low, high);
  if(!(diagonal >= smallest_diagonal))
  {
    value << diagonal;
    throw Error(Error::COORDINATE_OUT_OF_RANGE, "the mesh is " + value.str()
                                                  + " across (bounding-box diagonal), less than 1e-150: squared lengths would underflow (rescale the mesh)");
  }
}

/// The same check over the points `xyz` (each a point with `x()`, `y()`, `z()` or an array) that
/// `is_used(i)` selects.
template <class PointRange, class IsUsed>
void check_coordinate_range(const PointRange& xyz, const IsUsed& is_used)
{
  double largest = 0.;
  std::array<double, 3> low, high;
  low.fill(std::numeric_limits<double>::infinity());
  high.fill(-std::numeric_limits<double>::infinity());
  for(std::size_t v = 0; v < xyz.size(); ++v)
  {
    if(!is_used(v))
      continue;
    const std::array<double, 3> c = coordinates_of(xyz[v]);
    for(std::size_t i = 0; i < 3; ++i)
    {
      largest = (std::max)(largest, std::abs(c[i]));
      low[i] = (std::min)(low[i], c[i]);
      high[i] = (std::max)(high[i], c[i]);
    }
  }
  check_coordinate_range(largest, low, high);
}

inline void check_coordinate_range(const std::vector<std::array<double, 3> >& xyz, const std::vector<Triangle>& faces)
{
  std::vector<char> used(xyz.size(), 0);
  for(const Triangle& t : faces)
    for(int v : t)
      used[static_cast<std::size_t>(v)] = 1;
  check_coordinate_range(xyz, [&used](std::size_t v) { return used[v] != 0; });
}

/// Copies positions and faces of `tm` into arrays (vertex i of the arrays is `vertex_list[i]`) and
/// throws a Mesh_contraction_skeletonization_error for the first violated precondition.
template <class TriangleMesh, class VertexPointMap, class Traits>
void extract_and_validate(const TriangleMesh& tm, VertexPointMap vpm, const Traits& traits,
                          std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_list,
                          std::vector<std::array<double, 3> >& xyz, std::vector<Triangle>& faces_out)
{
  typedef Mesh_contraction_skeletonization_error Error;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

  vertex_list.clear();
  xyz.clear();
  faces_out.clear();
  Vertex_numbering<vertex_descriptor> index;
  index.reserve(static_cast<std::size_t>(num_vertices(tm)));
  for(vertex_descriptor v : vertices(tm))
  {
    const auto& p = get(vpm, v);
    const std::array<double, 3> c = {CGAL::to_double(traits.compute_x_3_object()(p)),
                                     CGAL::to_double(traits.compute_y_3_object()(p)),
                                     CGAL::to_double(traits.compute_z_3_object()(p))};
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
      throw Error(Error::NON_FINITE_POINT, "vertex " + std::to_string(vertex_list.size())
                                             + " has a non-finite coordinate (NaN or infinity)");
    index.add(v, static_cast<int>(vertex_list.size()));
    vertex_list.push_back(v);
    xyz.push_back(c);
  }

  std::size_t face_number = 0;
  for(face_descriptor f : faces(tm))
  {
    Triangle t;
    std::size_t count = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      if(count < 3)
        t[count] = index.at(target(h, tm));
      ++count;
    }
    if(count != 3)
      throw Error(Error::NOT_TRIANGLE_MESH, "face " + std::to_string(face_number) + " has " + std::to_string(count)
                                              + " vertices; only triangle meshes are supported (triangulate first)");
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Error(Error::NON_MANIFOLD, "face " + std::to_string(face_number) + " uses the same vertex twice");
    faces_out.push_back(t);
    ++face_number;
  }
  if(faces_out.empty())
    throw Error(Error::EMPTY_MESH, "the mesh has no faces");
  check_coordinate_range(xyz, faces_out);

  const std::size_t holes = number_of_boundary_loops(tm);
  if(holes > 0)
    throw Error(Error::OPEN_MESH, "the mesh is not closed: it has " + std::to_string(holes)
                                    + " boundary loop" + (holes > 1 ? "s" : "") + " (fill the holes first)");

  // A vertex is manifold when one umbrella (the halfedges around it, walked with next/opposite)
  // holds every halfedge that points to it. One pass over the halfedges counts them; PMP's
  // is_non_manifold_vertex() answers the same question but costs O(n) per vertex.
  std::vector<std::size_t> incoming(vertex_list.size(), 0);
  for(halfedge_descriptor h : halfedges(tm))
    ++incoming[static_cast<std::size_t>(index.at(target(h, tm)))];
  for(std::size_t i = 0; i < vertex_list.size(); ++i)
  {
    const halfedge_descriptor h = halfedge(vertex_list[i], tm);
    if(h == boost::graph_traits<TriangleMesh>::null_halfedge())
      continue; // isolated vertex: no face references it, the pipeline ignores it
    std::size_t umbrella = 0;
    for(halfedge_descriptor g : halfedges_around_target(h, tm))
    {
      (void)g;
      ++umbrella;
    }
    if(umbrella != incoming[i])
      throw Error(Error::NON_MANIFOLD, "vertex " + std::to_string(i) + " is not manifold");
  }
}

} // namespace Mesh_contraction_internal
} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_INTERNAL_INPUT_VALIDATION_H

// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Repairing a polygon soup into a closed triangle mesh, with the map back to the soup's vertices
//
// The contraction needs a closed 2-manifold triangle mesh (paper, Section 7, "Limitations"). Files
// in the wild have NaN coordinates, polygons, duplicated vertices, unreferenced vertices, non-manifold
// vertices, inconsistent orientations, zero-area faces and holes. This header takes the file as a
// polygon soup (so that nothing is lost or reordered before we can record it), repairs what CGAL can
// repair safely, and keeps, for every vertex of the soup, the mesh vertex that stands for it. Every
// problem it cannot repair becomes a `Mesh_contraction_skeletonization_error` whose message names the
// input and the first offending element. Reading the files is not the library's business: CGAL's
// `CGAL::IO::read_polygon_soup()` reads them (the command-line tool has its own stricter reader,
// tools/include/mcs/read_triangle_mesh.h).

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_REPAIR_TRIANGLE_MESH_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_REPAIR_TRIANGLE_MESH_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/box_diagonal.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {

// === Named parameters of the repair
namespace internal_np {
enum mcs_fill_holes_t { mcs_fill_holes };
} // namespace internal_np

namespace parameters {

/// \ingroup PkgMeshContractionSkeletonizationRef
/// Named parameter of `repair_triangle_mesh()`: close every boundary loop with
/// `CGAL::Polygon_mesh_processing::triangulate_and_refine_hole()` instead of rejecting an open mesh. Default: `false`. Like the package's other named parameters it takes the
/// rest of the chain as optional second argument, e.g. `fill_holes(true, repair_polygon_soup(false))`.
template <class T = bool, class Tag = internal_np::all_default_t, class Base = internal_np::No_property>
Named_function_parameters<bool, internal_np::mcs_fill_holes_t, Named_function_parameters<T, Tag, Base> >
fill_holes(bool value, const Named_function_parameters<T, Tag, Base>& rest = Named_function_parameters<T, Tag, Base>())
{
  return Named_function_parameters<bool, internal_np::mcs_fill_holes_t, Named_function_parameters<T, Tag, Base> >(value, rest);
}

} // namespace parameters

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// What `repair_triangle_mesh()` did, and the map between the vertices of the file (the polygon
/// soup) and the vertices of the repaired mesh.
///
/// Mesh vertex indices are the indices of the `Surface_mesh` returned (it has no garbage, so
/// vertex `m` is `Surface_mesh::Vertex_index(m)`). What an input vertex maps to:
/// - a vertex kept as it is: its own mesh vertex;
/// - a duplicate (same coordinates as an earlier vertex of the file, both on boundary edges of the
///   file's polygons): the mesh vertex of that earlier vertex (both are the same point of the
///   surface). Vertices at the same position that are not on a boundary edge are distinct vertices
///   of a closed surface that touches itself, and are kept apart;
/// - a vertex that the removal of zero-area faces collapsed away: the nearest remaining mesh vertex;
/// - an unreferenced vertex (no face uses it): `npos` (it is not part of the surface; a caller that
///   needs a skeleton node for it can take the node nearest to its position, as the tool does);
/// - a non-manifold vertex split into several mesh vertices: the first of them (the others map back
///   to it in `mesh_to_input`).
/// Mesh vertices added by hole filling map to `npos` in `mesh_to_input`.
struct Triangle_mesh_repair_report
{
  /// Marks "no vertex".
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Number of vertices in the file.
  std::size_t number_of_input_vertices = 0;
  /// Number of faces (polygons) in the file.
  std::size_t number_of_input_faces = 0;

  /// For each input vertex, the mesh vertex that stands for it, or `npos` (see above).
  std::vector<std::size_t> input_to_mesh;
  /// For each mesh vertex, the input vertex it comes from, or `npos` for a vertex added by hole filling.
  std::vector<std::size_t> mesh_to_input;

  std::size_t merged_duplicate_vertices = 0;   ///< input vertices merged into an earlier one
  std::size_t unreferenced_vertices = 0;       ///< input vertices that no face uses
  std::size_t dropped_degenerate_polygons = 0; ///< polygons with fewer than 3 distinct vertices
  std::size_t dropped_duplicate_polygons = 0;  ///< polygons with the same vertices as an earlier one
  std::size_t split_non_manifold_vertices = 0; ///< vertex copies made to make the surface manifold
  std::size_t reoriented_polygons = 0;         ///< polygons reversed for a consistent orientation
  std::size_t triangulated_polygons = 0;       ///< polygons with more than 3 vertices, triangulated
  std::size_t removed_zero_area_faces = 0;     ///< zero-area faces repaired (removed or flipped away)
  std::size_t kept_zero_area_faces = 0;        ///< zero-area faces left (the repair was not safe)
  std::size_t boundary_loops = 0;              ///< boundary loops found (before filling)
  std::size_t filled_holes = 0;                ///< boundary loops closed (with `fill_holes(true)`)
  std::size_t hole_vertices = 0;               ///< vertices added by hole filling

  /// One human-readable line per repair that changed something.
  std::vector<std::string> notices;
};

namespace Mesh_contraction_internal {

// The end of the error for an open mesh without `fill_holes(true)`; the command-line tool replaces
// it with its own option's name.
constexpr const char* open_mesh_hint = " (the named parameter fill_holes(true) closes them)";

typedef Mesh_contraction_skeletonization_error Error;

template <class Point>
bool is_finite_point(const Point& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y()))
         && std::isfinite(CGAL::to_double(p.z()));
}

// For each of the n vertices of a polygon soup: is it on an edge that exactly one polygon uses?
template <class PolygonRange>
std::vector<char> vertices_on_boundary_edges(const PolygonRange& polygons, std::size_t n)
{
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<std::size_t> p;
  for(const auto& polygon : polygons)
  {
    p.assign(polygon.begin(), polygon.end());
    for(std::size_t k = 0; k < p.size(); ++k)
    {
      const std::size_t a = p[k], b = p[(k + 1) % p.size()];
      if(a != b)
        edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<char> on_boundary(n, 0);
  for(std::size_t k = 0; k < edges.size();)
  {
    std::size_t end = k + 1;
    while(end < edges.size() && edges[end] == edges[k])
      ++end;
    if(end - k == 1)
      on_boundary[edges[k].first] = on_boundary[edges[k].second] = 1;
    k = end;
  }
  return on_boundary;
}

// Checks that a soup just read is usable at all: not empty, finite, indices in range. A file without
// faces is a point set, which only the wrap (make_skeletonizable_mesh.h) can take.
template <class PointRange, class PolygonRange>
void check_polygon_soup(const std::string& name, const PointRange& points, const PolygonRange& polygons,
                        bool faces_required = true)
{
  if(points.empty())
    throw Error(Error::EMPTY_MESH, name + ": no vertices");
  if(polygons.empty() && faces_required)
    throw Error(Error::EMPTY_MESH, name + ": no faces");
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!is_finite_point(points[v]))
      throw Error(Error::NON_FINITE_POINT,
                  name + ": vertex " + std::to_string(v) + " has a non-finite coordinate (NaN or infinity)");
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw Error(Error::EMPTY_MESH, name + ": face " + std::to_string(f) + " uses vertex " + std::to_string(v)
                                         + " but there are only " + std::to_string(points.size()) + " vertices");
}

// Adds the polygons of a soup to `tm`, which holds their vertices, by writing the halfedge arrays
// directly, if every edge is shared by exactly two polygons that run through it in opposite
// directions (a closed, consistently oriented surface; a pinched vertex is still possible and is
// the caller's check). Otherwise returns false and leaves `tm` untouched. Polygon k has the corners
// corners[begin[k]] .. corners[begin[k + 1] - 1], which index `vertex_of_corner_point`.
// Why: Surface_mesh::add_face() (through Euler::add_face) allocates and searches per face: 0.56 s
// of the read at 832k faces, against ~0.1 s here, on the path that every clean input takes.
template <class Point>
bool add_faces_of_closed_soup(const std::vector<std::size_t>& corners, const std::vector<std::size_t>& begin,
                              const std::vector<std::size_t>& vertex_of_corner_point, Surface_mesh<Point>& tm)
{
  typedef typename Surface_mesh<Point>::Vertex_index Vertex_index;
  typedef typename Surface_mesh<Point>::Halfedge_index Halfedge_index;
  typedef typename Surface_mesh<Point>::Face_index Face_index;
  typedef std::uint32_t Index; // Surface_mesh's indices are 32 bits wide too
  const std::size_t nh = corners.size(), nv = tm.number_of_vertices();
  if(nh >= std::numeric_limits<Index>::max() / 2 || tm.number_of_halfedges() != 0 || tm.number_of_faces() != 0)
    return false;
  // halfedge k runs from corner k to the next corner of its polygon
  std::vector<Index> vertex(nh), next(nh);
  for(std::size_t f = 0; f + 1 < begin.size(); ++f)
    for(std::size_t k = begin[f]; k < begin[f + 1]; ++k)
    {
      vertex[k] = static_cast<Index>(vertex_of_corner_point[corners[k]]);
      next[k] = static_cast<Index>(k + 1 < begin[f + 1] ? k + 1 : begin[f]);
    }
  // the halfedges leaving each vertex, with their targets (a counting sort): the opposite of a -> b
  // is found by a contiguous scan of b's list
  std::vector<Index> first(nv + 1, 0), leaving(nh), leaving_target(nh);
  for(std::size_t k = 0; k < nh; ++k)
    ++first[vertex[k] + 1];
  for(std::size_t v = 0; v < nv; ++v)
    first[v + 1] += first[v];
  {
    std::vector<Index> fill(first.begin(), first.end() - 1);
    for(std::size_t k = 0; k < nh; ++k)
    {
      const Index slot = fill[vertex[k]]++;
      leaving[slot] = static_cast<Index>(k);
      leaving_target[slot] = vertex[next[k]];
    }
  }
  // exactly one halfedge b -> a for each a -> b: then each edge has two sides in opposite directions.
  // Edge e gets the Surface_mesh halfedges 2e (the side met first) and 2e + 1.
  const Index none = std::numeric_limits<Index>::max();
  std::vector<Index> halfedge_of(nh, none);
  Index halfedges = 0;
  for(std::size_t k = 0; k < nh; ++k)
  {
    const Index a = vertex[k], b = vertex[next[k]];
    std::size_t found = 0;
    Index opposite = none;
    for(Index i = first[b]; i < first[b + 1]; ++i)
      if(leaving_target[i] == a)
      {
        opposite = leaving[i];
        ++found;
      }
    if(found != 1)
      return false;
    if(halfedge_of[k] == none)
    {
      halfedge_of[k] = halfedges++;
      halfedge_of[opposite] = halfedges++;
    }
  }
  const std::size_t faces = begin.size() - 1;
  tm.resize(static_cast<typename Surface_mesh<Point>::size_type>(nv), static_cast<typename Surface_mesh<Point>::size_type>(nh / 2),
            static_cast<typename Surface_mesh<Point>::size_type>(faces));
  for(std::size_t f = 0; f < faces; ++f)
  {
    const Face_index face(static_cast<typename Surface_mesh<Point>::size_type>(f));
    tm.set_halfedge(face, Halfedge_index(halfedge_of[begin[f]]));
    for(std::size_t k = begin[f]; k < begin[f + 1]; ++k)
    {
      const Halfedge_index h(halfedge_of[k]);
      const Vertex_index target(static_cast<typename Surface_mesh<Point>::size_type>(vertex[next[k]]));
      tm.set_face(h, face);
      tm.set_target(h, target);
      tm.set_next(h, Halfedge_index(halfedge_of[next[k]]));
      tm.set_halfedge(target, h);
    }
  }
  return true;
}

// True if `tm` is a closed triangle mesh whose connectivity can be walked safely. Every index is
// checked against the arrays before it is followed: PMP::remove_degenerate_faces() (CGAL 5.5) can
// leave a face whose cycle runs through removed or out-of-range halfedges on a pair of faces with
// the same three vertices (found by our fuzzer), and Surface_mesh::is_valid() does not see it.
template <class Point>
bool is_walkable_closed_triangle_mesh(const Surface_mesh<Point>& tm)
{
  typedef typename Surface_mesh<Point>::Halfedge_index Halfedge_index;
  typedef typename Surface_mesh<Point>::Vertex_index Vertex_index;
  typedef typename Surface_mesh<Point>::Face_index Face_index;
  const auto live_halfedge = [&tm](Halfedge_index h) { return tm.has_valid_index(h) && !tm.is_removed(h); };
  const auto live_vertex = [&tm](Vertex_index v) { return tm.has_valid_index(v) && !tm.is_removed(v); };
  const auto live_face = [&tm](Face_index f) { return tm.has_valid_index(f) && !tm.is_removed(f); };
  for(Halfedge_index h : tm.halfedges())
  {
    if(!live_face(tm.face(h)) || !live_vertex(tm.target(h)) || !live_halfedge(tm.opposite(h)))
      return false;
    Halfedge_index g = h;
    for(int step = 0; step < 3; ++step)
    {
      g = tm.next(g);
      if(!live_halfedge(g) || tm.face(g) != tm.face(h))
        return false;
    }
    if(g != h)
      return false;
  }
  for(Face_index f : tm.faces())
    if(!live_halfedge(tm.halfedge(f)) || tm.face(tm.halfedge(f)) != f)
      return false;
  for(Vertex_index v : tm.vertices())
  {
    const Halfedge_index h = tm.halfedge(v);
    if(h != Surface_mesh<Point>::null_halfedge() && (!live_halfedge(h) || tm.target(h) != v))
      return false;
  }
  return tm.number_of_faces() > 0;
}

} // namespace Mesh_contraction_internal

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Turns a checked polygon soup into a closed 2-manifold triangle mesh ready for
/// `Mesh_contraction_skeletonization`, repairing what can be repaired safely, in this order:
/// 1. merge vertices with identical coordinates that are on boundary edges (edges of one polygon
///    only: a triangle soup, a seam); drop polygons left with fewer than 3 distinct
///    vertices and polygons that repeat an earlier one;
/// 2. orient the soup consistently and split non-manifold vertices
///    (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`);
/// 3. build the mesh from the referenced vertices only (unreferenced vertices are left out);
/// 4. triangulate faces with more than 3 vertices (`triangulate_faces()`);
/// 5. count boundary loops: an error, or, with `fill_holes(true)`, each is closed by
///    `triangulate_and_refine_hole()`;
/// 6. remove zero-area faces with `remove_degenerate_faces()` when the result is still a closed
///    triangle mesh, else keep them (the contraction guards degenerate triangles) with a notice; a
///    mesh with an edge of length 0 keeps them too (CGAL 5.5's removal can corrupt such a mesh).
///
/// \tparam Point a CGAL point type
/// \param points the vertices (e.g. from `CGAL::IO::read_polygon_soup()`); not modified
/// \param polygons the faces; not modified
/// \param tm receives the mesh (cleared first), without garbage
/// \param report receives the counts, the notices and the vertex maps (see `Triangle_mesh_repair_report`)
/// \param name names the input in error messages (e.g. the file name)
/// \param np optional named parameters:
///   `repair_polygon_soup` (Boolean, default `true`): with `false`, steps 1, 2 and 6 are skipped and
///   a soup that is not already a valid mesh is an error;
///   `fill_holes` (Boolean, default `false`): step 5 closes holes instead of throwing.
/// \throws Mesh_contraction_skeletonization_error (kind `OPEN_MESH`, `NON_MANIFOLD`, `EMPTY_MESH`,
///         `NON_FINITE_POINT`) naming the problem.
template <class Point, class PolygonRange, class NamedParameters = parameters::Default_named_parameters>
void repair_triangle_mesh(const std::vector<Point>& points, const PolygonRange& polygons,
                          Surface_mesh<Point>& tm, Triangle_mesh_repair_report& report,
                          const std::string& name = "input",
                          const NamedParameters& np = parameters::default_values())
{
  typedef Mesh_contraction_skeletonization_error Error;
  typedef Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  typedef typename Mesh::Halfedge_index Halfedge_index;
  typedef typename Mesh::Edge_index Edge_index;
  typedef typename Mesh::Face_index Face_index;
  const std::size_t npos = Triangle_mesh_repair_report::npos;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace PMP = CGAL::Polygon_mesh_processing;

  const bool repair = choose_parameter(get_parameter(np, internal_np::repair_polygon_soup), true);
  const bool fill = choose_parameter(get_parameter(np, internal_np::mcs_fill_holes), false);

  Mesh_contraction_internal::check_polygon_soup(name, points, polygons);
  report = Triangle_mesh_repair_report();
  report.number_of_input_vertices = points.size();
  report.number_of_input_faces = polygons.size();
  auto notice = [&report](std::size_t count, const std::string& text) {
    if(count > 0)
      report.notices.push_back(std::to_string(count) + " " + text);
  };

  // --- 1. merge duplicates. representative[i]: the first input vertex with the coordinates of i.
  // Sorting indices (stable, lexicographic on x, y, z) instead of a std::map: same answer, ~10x faster.
  const std::size_t n = points.size();
  std::vector<std::size_t> representative(n);
  for(std::size_t i = 0; i < n; ++i)
    representative[i] = i;
  if(repair)
  {
    // With double coordinates, plain comparisons: the kernel's filtered predicates cost 10x more.
    typedef typename Kernel_traits<Point>::Kernel::FT FT;
    auto less = [&points](std::size_t a, std::size_t b) {
      if constexpr(std::is_floating_point<FT>::value)
        return std::make_tuple(points[a].x(), points[a].y(), points[a].z()) < std::make_tuple(points[b].x(), points[b].y(), points[b].z());
      else
        return points[a] < points[b];
    };
    std::vector<std::size_t> order(representative);
    std::stable_sort(order.begin(), order.end(), less);
    bool has_duplicates = false;
    for(std::size_t k = 1; k < n && !has_duplicates; ++k)
      has_duplicates = !less(order[k - 1], order[k]);
    if(has_duplicates)
    {
      // Only vertices on a boundary edge of the file's polygons are merged: a triangle soup (STL) or
      // a seam needs the merge to become closed, but two distinct vertices of a closed surface may
      // share a position (CGAL's diplodocus.off has two such pairs, where the surface touches
      // itself); merging those would make edges with four faces, and the repair would then open
      // the surface it had to keep.
      const std::vector<char> on_boundary = Mesh_contraction_internal::vertices_on_boundary_edges(polygons, n);
      std::size_t group_representative = npos;
      for(std::size_t k = 0; k < n; ++k)
      {
        if(k == 0 || less(order[k - 1], order[k]))
          group_representative = npos; // a new position starts
        const std::size_t v = order[k];
        if(!on_boundary[v])
          continue;
        if(group_representative == npos)
          group_representative = v;
        else
        {
          representative[v] = group_representative;
          ++report.merged_duplicate_vertices;
        }
      }
    }
  }
  std::vector<Point> soup_points(points.begin(), points.end());
  // The cleaned soup, flat (one allocation instead of one per polygon): polygon k has the corners
  // soup_corners[soup_begin[k]] .. soup_corners[soup_begin[k + 1] - 1].
  std::vector<std::size_t> soup_corners, soup_begin;
  {
    // Each polygon (vertices replaced by their representatives, repeats removed) and its sorted
    // vertex list, flat. Duplicates: sort the polygons by a hash of the sorted list, compare the
    // lists within runs of equal hashes, keep the first polygon of each set of equal ones.
    std::vector<std::size_t> cleaned, keys, begin_of{0};
    std::size_t input_corners = 0;
    for(const auto& polygon : polygons)
      input_corners += polygon.size();
    cleaned.reserve(input_corners);
    keys.reserve(input_corners);
    begin_of.reserve(polygons.size() + 1);
    std::vector<std::size_t> p;
    for(const auto& polygon : polygons)
    {
      p.clear();
      for(std::size_t v : polygon)
      {
        const std::size_t r = representative[v];
        if(p.empty() || p.back() != r)
          p.push_back(r);
      }
      while(p.size() > 1 && p.front() == p.back())
        p.pop_back();
      const std::size_t key_start = keys.size();
      keys.insert(keys.end(), p.begin(), p.end());
      std::sort(keys.begin() + static_cast<std::ptrdiff_t>(key_start), keys.end());
      if(std::adjacent_find(keys.begin() + static_cast<std::ptrdiff_t>(key_start), keys.end()) != keys.end() || p.size() < 3)
      {
        if(!repair)
          throw Error(Error::NON_MANIFOLD, name + ": face " + std::to_string(begin_of.size() - 1) + " uses a vertex twice");
        keys.resize(key_start);
        ++report.dropped_degenerate_polygons;
        continue;
      }
      cleaned.insert(cleaned.end(), p.begin(), p.end());
      begin_of.push_back(keys.size());
    }
    const std::size_t kept = begin_of.size() - 1;
    auto key_of = [&](std::size_t f) {
      return std::make_pair(keys.begin() + static_cast<std::ptrdiff_t>(begin_of[f]),
                            keys.begin() + static_cast<std::ptrdiff_t>(begin_of[f + 1]));
    };
    std::vector<char> duplicate(kept, 0);
    if(repair)
    {
      std::vector<std::pair<std::uint64_t, std::size_t> > by_hash(kept);
      for(std::size_t f = 0; f < kept; ++f)
      {
        std::uint64_t h = 0x9e3779b97f4a7c15ull;
        const auto k = key_of(f);
        for(auto it = k.first; it != k.second; ++it)
          h = (h ^ static_cast<std::uint64_t>(*it)) * 0x100000001b3ull + (h >> 29);
        by_hash[f] = std::make_pair(h, f);
      }
      std::sort(by_hash.begin(), by_hash.end());
      for(std::size_t r = 0; r < kept;)
      {
        std::size_t end = r + 1;
        while(end < kept && by_hash[end].first == by_hash[r].first)
          ++end;
        for(std::size_t x = r + 1; x < end; ++x) // in increasing polygon order within the run
          for(std::size_t y = r; y < x; ++y)
          {
            const auto kx = key_of(by_hash[x].second), ky = key_of(by_hash[y].second);
            if(!duplicate[by_hash[y].second] && std::equal(kx.first, kx.second, ky.first, ky.second))
            {
              duplicate[by_hash[x].second] = 1;
              ++report.dropped_duplicate_polygons;
              break;
            }
          }
        r = end;
      }
    }
    if(report.dropped_duplicate_polygons == 0)
    {
      soup_corners = std::move(cleaned);
      soup_begin = std::move(begin_of);
    }
    else
    {
      soup_begin.push_back(0);
      for(std::size_t f = 0; f < kept; ++f)
        if(!duplicate[f])
        {
          soup_corners.insert(soup_corners.end(), cleaned.begin() + static_cast<std::ptrdiff_t>(begin_of[f]),
                              cleaned.begin() + static_cast<std::ptrdiff_t>(begin_of[f + 1]));
          soup_begin.push_back(soup_corners.size());
        }
    }
  }
  notice(report.merged_duplicate_vertices, "duplicate vertices merged into the earlier vertex at the same position");
  notice(report.dropped_degenerate_polygons, "degenerate faces (fewer than 3 distinct vertices) dropped");
  notice(report.dropped_duplicate_polygons, "duplicate faces dropped");
  if(soup_begin.size() < 2)
    throw Error(Error::EMPTY_MESH, name + ": no face is left after removing degenerate faces");

  // --- 2. build the mesh from the referenced points, in soup order. Usually the soup already is an
  // oriented 2-manifold: every face is accepted and no vertex is pinched. Otherwise the soup goes
  // through PMP's orienter (which reverses faces and splits non-manifold vertices) and the mesh is
  // built again. (Checking the soup with PMP first, as the first version did, took 1.4 s at 832k
  // faces; the orienter alone another 1.4 s.)
  std::vector<std::size_t> copy_of(n); // the input vertex that point j of the soup stands for
  for(std::size_t i = 0; i < n; ++i)
    copy_of[i] = i;
  std::vector<std::size_t> mesh_of_point;
  auto build_mesh = [&]() {
    tm.clear();
    report.mesh_to_input.clear();
    tm.reserve(static_cast<typename Mesh::size_type>(soup_points.size()), static_cast<typename Mesh::size_type>(soup_corners.size() / 2),
               static_cast<typename Mesh::size_type>(soup_begin.size() - 1));
    mesh_of_point.assign(soup_points.size(), npos);
    for(std::size_t v : soup_corners)
      mesh_of_point[v] = 0;
    for(std::size_t j = 0; j < soup_points.size(); ++j)
      if(mesh_of_point[j] == 0)
      {
        mesh_of_point[j] = static_cast<std::size_t>(tm.add_vertex(soup_points[j]));
        report.mesh_to_input.push_back(copy_of[j]);
      }
    if(Mesh_contraction_internal::add_faces_of_closed_soup(soup_corners, soup_begin, mesh_of_point, tm))
      return true;
    // with a boundary or a non-manifold edge: face by face (add_face() refuses what would break the
    // halfedge structure)
    std::vector<Vertex_index> f;
    for(std::size_t k = 0; k + 1 < soup_begin.size(); ++k)
    {
      f.clear();
      for(std::size_t c = soup_begin[k]; c < soup_begin[k + 1]; ++c)
        f.push_back(Vertex_index(static_cast<typename Mesh::size_type>(mesh_of_point[soup_corners[c]])));
      if(tm.add_face(f) == Mesh::null_face())
        return false;
    }
    return true;
  };
  // PMP's orienter and manifold check work on nested vectors (only when the direct build fails)
  auto unflatten_soup = [&]() {
    std::vector<std::vector<std::size_t> > soup;
    soup.reserve(soup_begin.size() - 1);
    for(std::size_t k = 0; k + 1 < soup_begin.size(); ++k)
      soup.emplace_back(soup_corners.begin() + static_cast<std::ptrdiff_t>(soup_begin[k]),
                        soup_corners.begin() + static_cast<std::ptrdiff_t>(soup_begin[k + 1]));
    return soup;
  };
  auto flatten_soup = [&](const std::vector<std::vector<std::size_t> >& soup) {
    soup_corners.clear();
    soup_begin.assign(1, 0);
    for(const auto& polygon : soup)
    {
      soup_corners.insert(soup_corners.end(), polygon.begin(), polygon.end());
      soup_begin.push_back(soup_corners.size());
    }
  };
  auto has_pinched_vertex = [&tm]() {
    std::vector<Halfedge_index> pinched;
    PMP::non_manifold_vertices(tm, std::back_inserter(pinched));
    return !pinched.empty();
  };
  if(!build_mesh() || has_pinched_vertex())
  {
    std::vector<std::vector<std::size_t> > soup = unflatten_soup();
    if(repair)
    {
      struct Visitor : public PMP::Default_orientation_visitor
      {
        std::vector<std::size_t>* copy_of;
        std::size_t* reversed;
        void duplicated_vertex(std::size_t original, std::size_t copy)
        {
          if(copy_of->size() <= copy)
            copy_of->resize(copy + 1, Triangle_mesh_repair_report::npos);
          (*copy_of)[copy] = (*copy_of)[original];
        }
        void polygon_orientation_reversed(std::size_t) { ++*reversed; }
      } visitor;
      visitor.copy_of = &copy_of;
      visitor.reversed = &report.reoriented_polygons;
      PMP::orient_polygon_soup(soup_points, soup, parameters::visitor(visitor));
      report.split_non_manifold_vertices = soup_points.size() - n;
      copy_of.resize(soup_points.size(), npos);
      notice(report.split_non_manifold_vertices, "non-manifold vertices split into separate copies");
      notice(report.reoriented_polygons, "faces reversed for a consistent orientation");
    }
    if(!PMP::is_polygon_soup_a_polygon_mesh(soup))
      throw Error(Error::NON_MANIFOLD, name + (repair ? ": non-manifold or non-orientable surface that cannot be repaired"
                                                      : ": non-manifold or inconsistently oriented surface"));
    if(repair)
      flatten_soup(soup);
    if(!build_mesh())
      throw Error(Error::NON_MANIFOLD, name + ": the faces do not form a 2-manifold surface");
  }
  report.input_to_mesh.assign(n, npos);
  for(std::size_t i = 0; i < n; ++i)
    if(mesh_of_point[representative[i]] != npos)
      report.input_to_mesh[i] = mesh_of_point[representative[i]];
    else
      ++report.unreferenced_vertices;
  notice(report.unreferenced_vertices, "unreferenced vertices (used by no face) left out of the mesh");

  // --- 4. triangulate polygons.
  // Quads are split along a diagonal; larger polygons by PMP's hole-filling triangulation (the one
  // step 5 uses), not by its default 2D constrained Delaunay triangulation in the polygon's plane:
  // that one never returned on a non-planar, self-overlapping octagon (found by our fuzzer).
  // CGAL 5.5's triangulate_faces() can report success and leave an invalid halfedge structure
  // (found by our fuzzer: a pentagon with two coincident neighbouring corners; the walk along the
  // border below then followed a null halfedge out of bounds), so the result is checked: a valid
  // structure with triangles only.
  auto all_triangles = [&tm](const auto& faces) {
    for(Face_index f : faces)
      if(tm.degree(f) != 3)
        return false;
    return true;
  };
  auto triangulate_polygons = [&tm, &all_triangles]() {
    return PMP::triangulate_faces(tm, parameters::use_delaunay_triangulation(false)) && tm.is_valid(false)
           && all_triangles(tm.faces());
  };
  for(Face_index f : tm.faces())
    if(tm.degree(f) > 3)
      ++report.triangulated_polygons;
  if(report.triangulated_polygons > 0)
  {
    if(!triangulate_polygons())
      throw Error(Error::NOT_TRIANGLE_MESH, name + ": a face with more than 3 vertices could not be triangulated");
    notice(report.triangulated_polygons, "faces with more than 3 vertices triangulated");
  }

  // --- 5. holes.
  std::vector<Halfedge_index> loops;
  {
    std::vector<bool> visited(tm.number_of_halfedges(), false);
    for(Halfedge_index h : tm.halfedges())
    {
      if(!tm.is_border(h) || visited[h])
        continue;
      loops.push_back(h);
      Halfedge_index g = h;
      do
      {
        visited[g] = true;
        g = tm.next(g);
      } while(g != h && !visited[g]);
    }
  }
  report.boundary_loops = loops.size();
  if(!loops.empty() && !fill)
    throw Error(Error::OPEN_MESH, name + ": the mesh is not closed: it has " + std::to_string(loops.size())
                                    + " boundary loop" + (loops.size() > 1 ? "s" : "")
                                    + Mesh_contraction_internal::open_mesh_hint);
  const auto hole_filling_failed = [&]() {
    return Error(Error::OPEN_MESH, name + ": hole filling failed on one of the " + std::to_string(loops.size())
                                     + " boundary loops");
  };
  for(Halfedge_index h : loops)
  {
    std::vector<Face_index> patch;
    std::vector<Vertex_index> added;
    try
    {
      PMP::triangulate_and_refine_hole(tm, h, std::back_inserter(patch), std::back_inserter(added));
    }
    catch(const std::exception&)
    {
      throw hole_filling_failed(); // a CGAL precondition, in builds that check them
    }
    if(patch.empty() || !tm.is_valid(false))
      throw hole_filling_failed();
    ++report.filled_holes;
    report.hole_vertices += added.size();
    // The next hole needs a triangle mesh (a precondition of triangulate_and_refine_hole(), found by
    // fuzzing the OBJ input), but a hole whose border has coincident points can be closed by one
    // polygon (see below): triangulate it now.
    if(!all_triangles(patch) && !triangulate_polygons())
      throw hole_filling_failed();
  }
  report.mesh_to_input.resize(tm.number_of_vertices(), npos);
  if(report.filled_holes > 0)
  {
    std::size_t still_open = 0;
    for(Halfedge_index h : tm.halfedges())
      if(tm.is_border(h))
        ++still_open;
    if(still_open > 0)
      throw Error(Error::OPEN_MESH, name + ": hole filling left " + std::to_string(still_open) + " boundary edges");
    // A hole whose border has coincident points can be closed by one face of the whole loop instead
    // of triangles (found by our fuzzer); the next steps need triangles, so it is triangulated now.
    if(!all_triangles(tm.faces()) && !triangulate_polygons())
      throw Error(Error::OPEN_MESH, name + ": hole filling left a face that is not a triangle");
    report.notices.push_back(std::to_string(report.filled_holes) + " holes filled with "
                             + std::to_string(report.hole_vertices) + " new vertices");
  }

  // --- 6. zero-area faces.
  std::size_t zero_area = 0;
  for(Face_index f : tm.faces())
  {
    const Halfedge_index h = tm.halfedge(f);
    if(CGAL::collinear(tm.point(tm.source(h)), tm.point(tm.target(h)), tm.point(tm.target(tm.next(h)))))
      ++zero_area;
  }
  if(zero_area > 0 && repair)
  {
    // CGAL 5.5's remove_degenerate_faces() first collapses the edges of length 0, and on some meshes
    // that collapse leaves an invalid halfedge structure: with assertions it throws (caught below),
    // without them (release builds) it reads out of bounds and crashes (found by our fuzzer: a cube
    // with two pairs of coincident corners joined by edges and a filled hole). So a mesh with an
    // edge of length 0 keeps its zero-area faces, as when the removal fails.
    bool zero_length_edge = false;
    for(Edge_index e : tm.edges())
    {
      const Halfedge_index h = tm.halfedge(e);
      zero_length_edge = zero_length_edge || tm.point(tm.source(h)) == tm.point(tm.target(h));
    }
    Mesh repaired = tm;
    bool ok = false;
    if(!zero_length_edge)
    {
      try
      {
        ok = PMP::remove_degenerate_faces(repaired)
             && Mesh_contraction_internal::is_walkable_closed_triangle_mesh(repaired) && repaired.is_valid(false)
             // the vertex maps below are indexed by the input's vertices: the removal must add none
             && repaired.number_of_vertices() + repaired.number_of_removed_vertices() <= tm.number_of_vertices();
      }
      catch(const std::exception&)
      {
        ok = false;
      }
    }
    if(ok)
    {
      // The removal collapses edges: vertices disappear, the others keep their indices until the
      // garbage is collected. It can also leave a vertex without faces (found by our fuzzer: such a
      // vertex belonged to no skeleton node). A removed or isolated vertex maps to the nearest
      // vertex that keeps faces (a k-d tree: the removed ones can be many on a scan).
      // (the faces are what counts: the removal can leave a vertex unremoved with a stale halfedge)
      std::vector<char> on_a_face(repaired.number_of_vertices() + repaired.number_of_removed_vertices(), 0);
      for(Face_index f : repaired.faces())
        for(Vertex_index v : vertices_around_face(repaired.halfedge(f), repaired))
          on_a_face[v] = 1;
      auto keeps_faces = [&on_a_face](Vertex_index v) { return on_a_face[v] != 0; };
      std::vector<std::size_t> survivor(tm.number_of_vertices(), npos);
      std::vector<Point> kept_points;
      std::vector<Vertex_index> kept;
      for(Vertex_index v : repaired.vertices())
        if(keeps_faces(v))
        {
          kept.push_back(v);
          kept_points.push_back(repaired.point(v));
        }
      typedef typename Kernel_traits<Point>::Kernel Kernel;
      typedef typename Pointer_property_map<Point>::const_type Kept_point_map;
      typedef Search_traits_adapter<std::size_t, Kept_point_map, Search_traits_3<Kernel> > Search_traits;
      typedef Orthogonal_k_neighbor_search<Search_traits> Neighbor_search;
      typedef typename Neighbor_search::Tree Tree;
      const Kept_point_map kept_point_map(kept_points.data());
      std::vector<std::size_t> kept_indices(kept.size());
      for(std::size_t k = 0; k < kept.size(); ++k)
        kept_indices[k] = k;
      Tree tree(kept_indices.begin(), kept_indices.end(), typename Tree::Splitter(), Search_traits(kept_point_map));
      for(Vertex_index v : tm.vertices())
      {
        if(keeps_faces(v))
        {
          survivor[v] = v;
          continue;
        }
        Neighbor_search search(tree, tm.point(v), 1, 0, true, typename Neighbor_search::Distance(kept_point_map));
        survivor[v] = kept[search.begin()->first];
      }
      std::vector<std::size_t> compact(tm.number_of_vertices(), npos);
      Mesh result;
      std::vector<std::size_t> mesh_to_input;
      for(Vertex_index v : kept)
      {
        compact[v] = static_cast<std::size_t>(result.add_vertex(repaired.point(v)));
        mesh_to_input.push_back(report.mesh_to_input[v]);
      }
      for(Face_index f : repaired.faces())
      {
        std::vector<Vertex_index> fv;
        for(Vertex_index v : vertices_around_face(repaired.halfedge(f), repaired))
          fv.push_back(Vertex_index(static_cast<typename Mesh::size_type>(compact[v])));
        // a halfedge structure can hold what add_face() refuses (a vertex pinched by the removal)
        if(result.add_face(fv) == Mesh::null_face())
          ok = false;
      }
      if(ok)
      {
        for(std::size_t& m : report.input_to_mesh)
          if(m != npos)
            m = compact[survivor[m]];
        report.mesh_to_input = mesh_to_input;
        const std::size_t removed_vertices = tm.number_of_vertices() - result.number_of_vertices();
        report.removed_zero_area_faces = zero_area;
        tm = result;
        report.notices.push_back(std::to_string(zero_area) + " zero-area faces repaired by edge flips or collapses ("
                                 + std::to_string(removed_vertices)
                                 + " vertices removed, each mapped to the nearest kept vertex)");
      }
    }
    if(!ok)
    {
      report.kept_zero_area_faces = zero_area;
      notice(zero_area, zero_length_edge ? "zero-area faces kept (the mesh has edges of length 0, which the removal cannot handle)"
                                         : "zero-area faces kept (removing them would break the surface)");
    }
  }
  else if(zero_area > 0)
    report.kept_zero_area_faces = zero_area;

  // --- 7. every component must enclose a volume. A flat closed surface (e.g. two triangles glued
  // back to back, or a filled hole that closes a planar patch) has no interior: the volume ratio of
  // the contraction is undefined and "inside the mesh" is meaningless (CGAL's ray casting
  // Side_of_triangle_mesh was seen never to return on one, found by our fuzzer).
  {
    std::vector<std::size_t> component(tm.number_of_vertices());
    for(std::size_t i = 0; i < component.size(); ++i)
      component[i] = i;
    std::function<std::size_t(std::size_t)> find = [&](std::size_t i) {
      while(component[i] != i)
        i = component[i] = component[component[i]];
      return i;
    };
    for(Halfedge_index h : tm.halfedges())
      component[find(tm.source(h))] = find(tm.target(h));
    // The bounding box of each component first, then its volume in coordinates centred on the box
    // and divided by its diagonal: scale-free, so that a mesh at 1e150 or 1e-150 (whose cubed
    // coordinates overflow or underflow) is measured like the same mesh at 1, and a component far
    // from the origin loses no digits to cancellation.
    std::map<std::size_t, std::array<double, 7> > stats; // volume, bounding box
    for(Vertex_index v : tm.vertices())
    {
      if(tm.is_isolated(v)) // in no face: no component of the surface
        continue;
      const Point& p = tm.point(v);
      const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
      auto it = stats.find(find(v));
      if(it == stats.end())
        it = stats.emplace(find(v), std::array<double, 7>{0., x, y, z, x, y, z}).first;
      std::array<double, 7>& st = it->second;
      st[1] = (std::min)(st[1], x), st[2] = (std::min)(st[2], y), st[3] = (std::min)(st[3], z);
      st[4] = (std::max)(st[4], x), st[5] = (std::max)(st[5], y), st[6] = (std::max)(st[6], z);
    }
    std::map<std::size_t, std::array<double, 4> > frames; // centre, diagonal
    for(const auto& entry : stats)
    {
      const std::array<double, 7>& st = entry.second;
      const double diagonal = Mesh_contraction_internal::box_diagonal({st[1], st[2], st[3]}, {st[4], st[5], st[6]});
      frames[entry.first] = {0.5 * st[1] + 0.5 * st[4], 0.5 * st[2] + 0.5 * st[5], 0.5 * st[3] + 0.5 * st[6], diagonal};
    }
    for(Face_index f : tm.faces())
    {
      const Halfedge_index h = tm.halfedge(f);
      const std::size_t c = find(tm.source(h));
      const std::array<double, 4>& frame = frames[c];
      if(!(frame[3] > 0.) || !std::isfinite(frame[3]))
        continue;
      const auto unit = [&](Vertex_index v) {
        const Point& p = tm.point(v);
        return std::array<double, 3>{(CGAL::to_double(p.x()) - frame[0]) / frame[3], (CGAL::to_double(p.y()) - frame[1]) / frame[3],
                                     (CGAL::to_double(p.z()) - frame[2]) / frame[3]};
      };
      const std::array<double, 3> a = unit(tm.source(h)), b = unit(tm.target(h)), d = unit(tm.target(tm.next(h)));
      stats[c][0] += (a[0] * (b[1] * d[2] - b[2] * d[1]) + a[1] * (b[2] * d[0] - b[0] * d[2]) + a[2] * (b[0] * d[1] - b[1] * d[0])) / 6.;
    }
    for(const auto& entry : stats)
    {
      // the volume is in units of the diagonal cubed: 1e-9 of it is far below any real shape, far
      // above rounding
      if(!(std::abs(entry.second[0]) > 1e-9))
        throw Error(Error::EMPTY_MESH, name + ": a connected component (with vertex "
                                         + std::to_string(report.mesh_to_input[entry.first] != npos ? report.mesh_to_input[entry.first] : entry.first)
                                         + ") encloses no volume (it is flat)");
    }
  }

  // Validate what the contraction needs; each check names the first offender.
  // One linear pass: PMP::is_non_manifold_vertex() walks all halfedges for each vertex, which made
  // this check quadratic (hours at 416k vertices).
  std::vector<Halfedge_index> non_manifold;
  PMP::non_manifold_vertices(tm, std::back_inserter(non_manifold));
  if(!non_manifold.empty())
  {
    const Vertex_index v = target(non_manifold.front(), tm);
    throw Error(Error::NON_MANIFOLD, name + ": vertex " + std::to_string(report.mesh_to_input[v])
                                       + " is not manifold and could not be repaired");
  }
}

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_REPAIR_TRIANGLE_MESH_H

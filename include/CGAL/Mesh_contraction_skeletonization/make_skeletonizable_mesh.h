// Copyright (c) 2026 The Mesh_contraction_skeletonization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// === Any input to a closed mesh: the route in front of the pipeline
//
// The contraction needs a closed 2-manifold (paper, Section 7, "Limitations"; Section 9 names
// non-manifold meshes, surfaces with boundaries and point sets as future work). Real files are
// rarely that. This header picks, for each input, the cheapest route that gives one:
// 1. as given: `repair_triangle_mesh()` (repair_triangle_mesh.h) makes a closed 2-manifold out of
//    it with safe repairs, and its shells are apart;
// 2. holes filled: the same with every boundary loop closed, where that is all it lacks;
// 3. shells united: where the shells of that mesh cross or nest, they become one surface by PMP's
//    corefinement, exact, with the input's own vertices outside the other shells;
// 4. wrapped: everything else (non-manifold edges, shells that intersect themselves or nearly
//    touch, soups no repair closes, point clouds) goes through CGAL's 3D alpha wrapping, which
//    returns a watertight, 2-manifold, intersection-free surface that encloses the input at a
//    distance `offset`.
// Every input vertex (or point) is then given one vertex of the mesh returned, so that each of them
// lands in exactly one skeleton node.

#ifndef CGAL_MESH_CONTRACTION_SKELETONIZATION_MAKE_SKELETONIZABLE_MESH_H
#define CGAL_MESH_CONTRACTION_SKELETONIZATION_MAKE_SKELETONIZABLE_MESH_H

#include <CGAL/Mesh_contraction_skeletonization/Mesh_contraction_skeletonization_error.h>
#include <CGAL/Mesh_contraction_skeletonization/repair_triangle_mesh.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/box_diagonal.h>
#include <CGAL/Mesh_contraction_skeletonization/internal/input_validation.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/linear_least_squares_fitting_3.h>
#include <CGAL/remove_outliers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

namespace CGAL {

/// \ingroup PkgMeshContractionSkeletonizationRef
/// When `make_skeletonizable_mesh()` wraps its input.
enum class Input_wrap_mode {
  AUTOMATIC, ///< only where neither the repair, nor the hole filling, nor the union of crossing shells gives a closed 2-manifold whose shells are apart
  ALWAYS,    ///< every input, closed or not
  NEVER      ///< never: what `repair_triangle_mesh()` cannot close is an error (a point set too)
};

/// \ingroup PkgMeshContractionSkeletonizationRef
/// What `make_skeletonizable_mesh()` does to an input. Every length is a fraction of the
/// diagonal of the input's bounding box, so the same options fit a shape at any scale.
struct Skeletonizable_mesh_options
{
  /// When to wrap.
  Input_wrap_mode wrap = Input_wrap_mode::AUTOMATIC;
  /// The wrap's alpha: the radius of the ball that carves the space around the input. Gaps and
  /// holes narrower than about alpha are closed over; parts thinner than it are kept, thickened to
  /// at least `offset`. 0: automatic, `default_relative_alpha` of the diagonal, and for a point
  /// set at least `point_spacing_factor` times its average point spacing (a smaller ball falls
  /// between the points and wraps each point alone).
  double relative_alpha = 0.;
  /// The wrap's offset: the distance at which the wrap surface follows the input. 0: automatic,
  /// alpha / `default_alpha_to_offset`.
  double relative_offset = 0.;
  /// Point sets: drop outliers first (`CGAL::remove_outliers()`: points whose mean distance to
  /// their 12 nearest neighbours exceeds alpha), so that a stray point does not become a part.
  bool remove_outliers = true;
  /// Passed on to `repair_triangle_mesh()` for the route as given: close holes even with
  /// `Input_wrap_mode::NEVER` (the automatic route tries that by itself when the mesh is open).
  bool fill_holes = false;
  /// The safe repairs of `repair_triangle_mesh()`. `false` asks for the input exactly as it is: a
  /// closed 2-manifold or an error, so `AUTOMATIC` then neither fills holes nor wraps (`ALWAYS`
  /// still wraps).
  bool repair = true;

  /// 1/100 of the diagonal: on CGAL's 16 quality meshes the wrap (6,300 vertices, 1.6 s on average)
  /// gives a skeleton within 1.16% of the direct one on average; 1/50 is three times faster but
  /// closes the elephant's tunnels, 1/200 four times slower for little gain. RESULTS.md ("Input
  /// routes") tabulates the trade-off.
  static constexpr double default_relative_alpha = 0.01;
  /// The automatic alpha of a point set is at least this many average point spacings (6 nearest
  /// neighbours): at 2 the wrap of CGAL's sphere_20k.xyz falls between the points; 3 leaves a margin
  /// for uneven sampling and noise.
  static constexpr double point_spacing_factor = 3.;
  /// offset = alpha / 10: a tenth of the carving ball keeps the wrap close to the input with fewer
  /// points than CGAL's example ratio (1/30): on the armadillo at alpha 1/50, half the vertices in
  /// 0.6 of the time.
  static constexpr double default_alpha_to_offset = 10.;
};

/// \ingroup PkgMeshContractionSkeletonizationRef
/// Which route `make_skeletonizable_mesh()` took.
enum class Input_route {
  AS_GIVEN,     ///< the input, repaired by `repair_triangle_mesh()`
  HOLES_FILLED, ///< the same, with its boundary loops closed
  SHELLS_UNITED, ///< the same, its crossing or nested shells united into one surface (PMP's corefinement)
  WRAPPED       ///< the alpha wrap of the input
};

/// \ingroup PkgMeshContractionSkeletonizationRef
/// What `make_skeletonizable_mesh()` did; the vertex maps are in its `Triangle_mesh_repair_report`.
struct Input_wrap_report
{
  /// The route taken.
  Input_route route = Input_route::AS_GIVEN;
  /// Why the input was wrapped or its shells united (empty on the other routes): the problem the
  /// direct route met.
  std::string reason;
  /// The wrap's alpha, in the input's units (0 when it did not run).
  double alpha = 0.;
  /// The wrap's offset, in the input's units (0 when it did not run).
  double offset = 0.;
  /// Vertices of the wrap that were kept, or of the union.
  std::size_t vertices = 0;
  /// Faces of the wrap that were kept, or of the union.
  std::size_t faces = 0;
  /// Seconds spent on the route (the repair, the union or the wrap, and the mapping); 0 on the
  /// routes without a union or a wrap.
  double seconds = 0.;
  /// Points dropped as outliers before the wrap (point sets only); they are still mapped.
  std::size_t removed_outliers = 0;
  /// Wrap components smaller than alpha across (stray points or triangles) left out of the mesh;
  /// the input vertices near them are mapped to the nearest kept part.
  std::size_t dropped_components = 0;
  /// Inward-facing wrap components (the lining of a part's inside, where the wrap got in between
  /// the points or through a hole wider than alpha) left out: the solid is kept.
  std::size_t dropped_cavities = 0;
  /// Largest distance from an input vertex to the wrap vertex that stands for it, in input units.
  double largest_mapping_distance = 0.;
};

namespace Mesh_contraction_internal {

// Two shells of a closed mesh that are not apart.
struct Shell_overlap
{
  std::string sentence; // which shells, in words; "" if the shells are apart
  bool crossing = false; // they cross or nest (else: they come closer than the gap asked for)
};

// Which shells of a closed mesh cross, nest or come closer than `gap`: such shells are one object
// (a character's eyes in its head, clothes over a body, the two sides of a cut whose holes were
// filled), which the direct route would cut into one skeleton per shell. Only shells whose boxes
// come within `gap` are compared; a mesh of one shell is not copied.
template <class Mesh>
Shell_overlap overlapping_shells(const Mesh& tm, double gap)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor Vertex;
  typedef typename Kernel_traits<typename Mesh::Point>::Kernel K;
  typedef AABB_tree<AABB_traits<K, AABB_face_graph_triangle_primitive<Mesh> > > Tree;
  {
    std::vector<std::size_t> component(num_faces(tm));
    if(PMP::connected_components(tm, boost::make_iterator_property_map(component.begin(), get(boost::face_index, tm))) < 2)
      return Shell_overlap();
  }
  std::vector<Mesh> shells;
  PMP::split_connected_components(tm, shells);
  if(shells.size() < 2)
    return Shell_overlap();
  std::vector<Bbox_3> boxes;
  for(const Mesh& shell : shells)
  {
    const Bbox_3 b = PMP::bbox(shell);
    boxes.push_back(Bbox_3(b.xmin() - gap, b.ymin() - gap, b.zmin() - gap, b.xmax() + gap, b.ymax() + gap, b.zmax() + gap));
  }
  const auto sentence = [&](std::size_t i, std::size_t j, const std::string& what) {
    Shell_overlap overlap;
    overlap.sentence = "its " + std::to_string(shells.size()) + " shells " + what + " (shells " + std::to_string(i)
                       + " and " + std::to_string(j) + ")";
    overlap.crossing = what == "cross or nest";
    return overlap;
  };
  for(std::size_t i = 0; i < shells.size(); ++i)
    for(std::size_t j = i + 1; j < shells.size(); ++j)
    {
      if(!do_overlap(boxes[i], boxes[j]))
        continue;
      if(PMP::do_intersect(shells[i], shells[j], parameters::do_overlap_test_of_bounded_sides(true)))
        return sentence(i, j, "cross or nest");
      // the vertices of the smaller shell against the faces of the other
      const Mesh& small = shells[i].number_of_vertices() < shells[j].number_of_vertices() ? shells[i] : shells[j];
      const Mesh& large = &small == &shells[i] ? shells[j] : shells[i];
      Tree tree(faces(large).first, faces(large).second, large);
      tree.accelerate_distance_queries();
      for(Vertex v : vertices(small))
        if(CGAL::to_double(tree.squared_distance(small.point(v))) < gap * gap)
          return sentence(i, j, "come closer than the wrap's alpha");
    }
  return Shell_overlap();
}

// The union of the shells of a closed mesh (PMP's corefinement, exact), in place: shells that
// cross or nest become one surface with the input's own vertices wherever they are outside the
// other shells, so no gap is bridged and no tunnel added, as a wrap would. Pairs are united in a
// balanced order (each union refines both meshes: a running union would be refined again at every
// step). Returns "" or why the corefinement cannot help (`tm` is then unchanged): a shell that
// intersects itself, a failed union, a result that is not a closed 2-manifold.
template <class Mesh>
std::string unite_shells(Mesh& tm)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Mesh> parts;
  PMP::split_connected_components(tm, parts);
  for(std::size_t i = 0; i < parts.size(); ++i)
  {
    if(PMP::does_self_intersect(parts[i]))
      return "shell " + std::to_string(i) + " intersects itself";
    // a shell that faces inwards (a mirrored copy) would be united as the space around it
    if(!PMP::is_outward_oriented(parts[i]))
      PMP::reverse_face_orientations(parts[i]);
  }
  try
  {
    while(parts.size() > 1)
    {
      std::vector<Mesh> united;
      for(std::size_t i = 0; i + 1 < parts.size(); i += 2)
      {
        united.emplace_back();
        if(!PMP::corefine_and_compute_union(parts[i], parts[i + 1], united.back()))
          return "their union is not a closed 2-manifold";
      }
      if(parts.size() % 2 == 1)
        united.push_back(parts.back());
      parts.swap(united);
    }
  }
  catch(const std::exception&)
  {
    return "their union failed";
  }
  Mesh& result = parts.front();
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> pinched;
  PMP::non_manifold_vertices(result, std::back_inserter(pinched));
  if(result.is_empty() || !is_closed(result) || !is_triangle_mesh(result) || !pinched.empty())
    return "their union is not a closed 2-manifold";
  result.collect_garbage();
  tm = result;
  return std::string();
}

// Every point to the vertex of `tm` nearest to it among the corners of the face of `tm` nearest to
// it; the largest distance so found.
template <class Point>
double map_points_to_nearest_vertices(const std::vector<Point>& points, const Surface_mesh<Point>& tm,
                                      std::vector<std::size_t>& input_to_mesh)
{
  typedef Surface_mesh<Point> Mesh;
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef AABB_tree<AABB_traits<K, AABB_face_graph_triangle_primitive<Mesh> > > Tree;
  Tree tree(faces(tm).first, faces(tm).second, tm);
  tree.accelerate_distance_queries();
  input_to_mesh.resize(points.size());
  double largest = 0.;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const typename Mesh::Face_index f = tree.closest_point_and_primitive(points[i]).second;
    typename Mesh::Vertex_index best;
    double best_distance = std::numeric_limits<double>::infinity();
    for(typename Mesh::Vertex_index v : vertices_around_face(tm.halfedge(f), tm))
    {
      const double d = CGAL::to_double(squared_distance(points[i], tm.point(v)));
      if(d < best_distance)
        best_distance = d, best = v;
    }
    input_to_mesh[i] = static_cast<std::size_t>(best);
    largest = (std::max)(largest, std::sqrt(best_distance));
  }
  return largest;
}

// The report of a mesh made anew from the input (a union, a wrap): every input vertex to the mesh
// vertex nearest to it, no mesh vertex from the input; the notices so far kept.
template <class Point>
double remap_report(const std::vector<Point>& points, std::size_t number_of_input_faces, const Surface_mesh<Point>& tm,
                    Triangle_mesh_repair_report& report)
{
  Triangle_mesh_repair_report remapped;
  remapped.notices = report.notices;
  remapped.boundary_loops = report.boundary_loops;
  remapped.filled_holes = report.filled_holes;
  remapped.hole_vertices = report.hole_vertices;
  report = remapped;
  report.number_of_input_vertices = points.size();
  report.number_of_input_faces = number_of_input_faces;
  report.mesh_to_input.assign(tm.number_of_vertices(), Triangle_mesh_repair_report::npos);
  return map_points_to_nearest_vertices(points, tm, report.input_to_mesh);
}

// Largest distance of the points to their least-squares plane, and the box diagonal.
template <class Point>
std::pair<double, double> flatness_and_diagonal(const std::vector<Point>& points)
{
  typedef typename Kernel_traits<Point>::Kernel K;
  const Bbox_3 box = bbox_3(points.begin(), points.end());
  const double diagonal = box_diagonal({box.xmin(), box.ymin(), box.zmin()}, {box.xmax(), box.ymax(), box.zmax()});
  typename K::Plane_3 plane;
  typename K::Point_3 centroid;
  linear_least_squares_fitting_3(points.begin(), points.end(), plane, centroid, Dimension_tag<0>());
  double thickness = 0.;
  for(const Point& p : points)
    thickness = (std::max)(thickness, std::sqrt(CGAL::to_double(squared_distance(plane, p))));
  return {thickness, diagonal};
}

} // namespace Mesh_contraction_internal

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// Turns any input, a closed mesh, an open, non-manifold or multi-shell mesh, a triangle soup or a
/// point set, into a closed 2-manifold triangle mesh for `Mesh_contraction_skeletonization`, and
/// gives every input vertex (or point) the mesh vertex that stands for it.
///
/// The route (see `Input_route`), with `options.wrap` `AUTOMATIC`:
/// 1. a soup with faces is repaired by `repair_triangle_mesh()`; if that gives a closed 2-manifold
///    whose shells neither cross nor nest (`PMP::do_intersect()` with bounded sides) nor come closer
///    than alpha (a vertex of one within alpha of the other), it is returned: a closed input pays
///    for no wrap;
/// 2. if the repair found the mesh open, it is tried again with its holes filled
///    (`triangulate_and_refine_hole()`): a mesh with holes is otherwise sound, and the fill keeps
///    the input's own vertices and resolution;
/// 3. if the shells of that closed mesh cross or nest (a character's eyes, clothes, a tree built of
///    one capsule per branch), they are united by `PMP::corefine_and_compute_union()`: the union
///    keeps the input's surface exactly wherever it is outside the other shells, so it bridges no
///    gap and adds no tunnel, which the wrap can; each input vertex is then mapped as after the wrap;
/// 4. anything else is wrapped by `CGAL::alpha_wrap_3()`: the closed mesh of step 1 or 2 where
///    there is one (shells that intersect themselves, or come closer than alpha: their holes are
///    already closed, so the wrap cannot enter them), else the input's triangles (polygons fanned; degenerate ones left out), else, for a
///    point set, its points after `CGAL::remove_outliers()`. Wrap components smaller than alpha
///    across are left out. Each input vertex is then mapped to the wrap vertex nearest to it among
///    the corners of the wrap face nearest to it: the wrap follows the input at `offset`, far below
///    the gaps that the wrap keeps open (wider than about alpha), so a vertex is never given to a
///    part across such a gap.
/// A flat input (every point within the wrap's offset of one plane) has no volume and no curve
/// skeleton; it is an error rather than the skeleton of a slab as thin as the wrap's offset.
///
/// \tparam Point a CGAL point type
/// \param points the input's vertices; not modified
/// \param polygons the input's faces (indices into `points`), empty for a point set; not modified
/// \param tm receives the closed triangle mesh (cleared first), without garbage
/// \param report receives the vertex maps: `input_to_mesh[i]` is the vertex of `tm` for input vertex
///        `i`, or `npos` for a vertex no face uses (on the routes without the wrap; see
///        `Triangle_mesh_repair_report`); after the union or the wrap every input vertex has one,
///        and `mesh_to_input` is `npos` everywhere
/// \param name names the input in error messages
/// \param options the route and the wrap's size
/// \returns what was done
/// \throws Mesh_contraction_skeletonization_error for an empty or non-finite input, a flat one, an
///         invalid option (`INVALID_PARAMETER`), and with `Input_wrap_mode::NEVER` whatever
///         `repair_triangle_mesh()` throws.
template <class Point, class PolygonRange>
Input_wrap_report make_skeletonizable_mesh(const std::vector<Point>& points, const PolygonRange& polygons,
                                           Surface_mesh<Point>& tm, Triangle_mesh_repair_report& report,
                                           const std::string& name = "input",
                                           const Skeletonizable_mesh_options& options = Skeletonizable_mesh_options())
{
  typedef Mesh_contraction_skeletonization_error Error;
  typedef Surface_mesh<Point> Mesh;
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef typename Mesh::Vertex_index Vertex_index;
  typedef typename Mesh::Face_index Face_index;
  namespace PMP = CGAL::Polygon_mesh_processing;
  const auto start = std::chrono::steady_clock::now();

  for(const double value : {options.relative_alpha, options.relative_offset})
    if(!(value >= 0.) || !(value < 1.))
      throw Error(Error::INVALID_PARAMETER, "the wrap's relative alpha and offset must be in [0, 1), got "
                                              + std::to_string(value));
  Mesh_contraction_internal::check_polygon_soup(name, points, polygons, false);
  const bool point_set = polygons.empty();
  const Input_wrap_mode mode = options.repair ? options.wrap
                                              : options.wrap == Input_wrap_mode::ALWAYS ? Input_wrap_mode::ALWAYS
                                                                                       : Input_wrap_mode::NEVER;
  if(point_set && mode == Input_wrap_mode::NEVER)
    throw Error(Error::EMPTY_MESH, name + ": no faces (a point set needs the wrap, which is turned off)");

  Input_wrap_report result;
  bool have_closed_mesh = false; // tm holds a closed mesh (routes 1 to 3) that the wrap may take
  if(!point_set && mode != Input_wrap_mode::ALWAYS)
  {
    // The repair, then the shells: apart, the mesh is done; crossing or nested, their union.
    auto repaired_mesh_is_done = [&](bool fill) {
      repair_triangle_mesh(points, polygons, tm, report, name,
                           parameters::fill_holes(fill).repair_polygon_soup(options.repair));
      have_closed_mesh = true;
      result.route = report.filled_holes > 0 ? Input_route::HOLES_FILLED : Input_route::AS_GIVEN;
      if(mode == Input_wrap_mode::NEVER)
        return true;
      const Bbox_3 box = Polygon_mesh_processing::bbox(tm);
      const double diagonal = Mesh_contraction_internal::box_diagonal({box.xmin(), box.ymin(), box.zmin()}, {box.xmax(), box.ymax(), box.zmax()});
      const double gap = diagonal * (options.relative_alpha > 0. ? options.relative_alpha : Skeletonizable_mesh_options::default_relative_alpha);
      const Mesh_contraction_internal::Shell_overlap overlap = Mesh_contraction_internal::overlapping_shells(tm, gap);
      result.reason = overlap.sentence;
      if(overlap.sentence.empty())
        return true;
      if(!overlap.crossing)
        return false;
      const std::string not_united = Mesh_contraction_internal::unite_shells(tm);
      if(!not_united.empty())
      {
        result.reason += " and " + not_united;
        return false;
      }
      // what the union left must be apart too (shells that only come close are not united)
      const Mesh_contraction_internal::Shell_overlap left = Mesh_contraction_internal::overlapping_shells(tm, gap);
      if(!left.sentence.empty())
      {
        result.reason += " and, united, " + left.sentence;
        return false;
      }
      result.route = Input_route::SHELLS_UNITED;
      result.largest_mapping_distance = Mesh_contraction_internal::remap_report(points, polygons.size(), tm, report);
      report.notices.push_back(overlap.sentence + ": united into one surface, every input vertex mapped to the nearest vertex of the union");
      result.vertices = tm.number_of_vertices();
      result.faces = tm.number_of_faces();
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return true;
    };
    try
    {
      if(repaired_mesh_is_done(options.fill_holes))
        return result;
    }
    catch(const Error& e)
    {
      if(mode == Input_wrap_mode::NEVER || e.kind() == Error::INVALID_PARAMETER)
        throw;
      // the repair's message without the input's name, which the caller's message has already
      const auto problem = [&name](const Error& error) {
        const std::string what = error.what();
        return what.compare(0, name.size() + 2, name + ": ") == 0 ? what.substr(name.size() + 2) : what;
      };
      result.reason = problem(e);
      if(e.kind() == Error::OPEN_MESH && !options.fill_holes)
      {
        try
        {
          if(repaired_mesh_is_done(true))
            return result;
        }
        catch(const Error& fill_error)
        {
          // the fill failed too: the wrap takes the input as it is
          result.reason = "it is open and " + problem(fill_error);
        }
      }
    }
  }
  else
    result.reason = point_set ? "a point set" : "the wrap was asked for";

  // === The wrap.
  result.route = Input_route::WRAPPED;
  {
    std::vector<char> used(points.size(), point_set ? 1 : 0);
    for(const auto& polygon : polygons)
      for(std::size_t v : polygon)
        used[v] = 1;
    Mesh_contraction_internal::check_coordinate_range(points, [&used](std::size_t v) { return used[v] != 0; });
  }
  const std::pair<double, double> flatness = Mesh_contraction_internal::flatness_and_diagonal(points);
  const double diagonal = flatness.second;
  double relative_alpha = options.relative_alpha > 0. ? options.relative_alpha : Skeletonizable_mesh_options::default_relative_alpha;
  std::vector<Point> wrap_points;
  if(point_set)
  {
    wrap_points = points;
    if(options.relative_alpha == 0. && points.size() > 6)
      relative_alpha = (std::max)(relative_alpha, Skeletonizable_mesh_options::point_spacing_factor
                                                    * compute_average_spacing<Sequential_tag>(points, 6) / diagonal);
  }
  result.alpha = relative_alpha * diagonal;
  result.offset = options.relative_offset > 0. ? options.relative_offset * diagonal
                                               : result.alpha / Skeletonizable_mesh_options::default_alpha_to_offset;
  if(!(flatness.first > result.offset))
  {
    std::ostringstream message;
    message.precision(3);
    message << name << ": the input is flat (every point lies within " << flatness.first / diagonal
            << " diagonals of one plane): it encloses no volume and has no curve skeleton";
    throw Error(Error::EMPTY_MESH, message.str());
  }

  Mesh wrap;
  if(point_set)
  {
    if(options.remove_outliers && wrap_points.size() > 12)
    {
      const auto kept_end = CGAL::remove_outliers<Sequential_tag>(
        wrap_points, 12, parameters::threshold_percent(100.).threshold_distance(result.alpha));
      result.removed_outliers = static_cast<std::size_t>(wrap_points.end() - kept_end);
      wrap_points.erase(kept_end, wrap_points.end());
    }
    alpha_wrap_3(wrap_points, result.alpha, result.offset, wrap);
  }
  else if(have_closed_mesh)
    alpha_wrap_3(tm, result.alpha, result.offset, wrap);
  else
  {
    std::vector<std::array<std::size_t, 3> > triangles;
    for(const auto& polygon : polygons)
    {
      const std::vector<std::size_t> p(polygon.begin(), polygon.end());
      for(std::size_t k = 1; k + 1 < p.size(); ++k)
        if(!collinear(points[p[0]], points[p[k]], points[p[k + 1]]))
          triangles.push_back({p[0], p[k], p[k + 1]});
    }
    if(triangles.empty())
      alpha_wrap_3(points, result.alpha, result.offset, wrap);
    else
      alpha_wrap_3(points, triangles, result.alpha, result.offset, wrap);
  }

  // Components the skeleton must not see: those smaller than alpha across (stray points or
  // triangles, below what the wrap resolves) and cavities (inward-facing components: where the
  // ball got between the points of a cloud, or through a hole, into the inside of a closed part,
  // the wrap also lines that inside; the solid is what has a curve skeleton).
  {
    typename Mesh::template Property_map<Face_index, std::size_t> component =
      wrap.template add_property_map<Face_index, std::size_t>("f:mcs_component", 0).first;
    const std::size_t count = PMP::connected_components(wrap, component);
    std::vector<Bbox_3> boxes(count);
    for(Face_index f : wrap.faces())
      for(Vertex_index v : vertices_around_face(wrap.halfedge(f), wrap))
        boxes[component[f]] += wrap.point(v).bbox();
    std::vector<double> volume(count, 0.); // signed, about each box's centre
    for(Face_index f : wrap.faces())
    {
      const Bbox_3& b = boxes[component[f]];
      const typename K::Vector_3 centre(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax()));
      std::array<typename K::Vector_3, 3> corner;
      std::size_t c = 0;
      for(Vertex_index v : vertices_around_face(wrap.halfedge(f), wrap))
        corner[c++] = wrap.point(v) - ORIGIN - centre;
      volume[component[f]] += CGAL::to_double(determinant(corner[0], corner[1], corner[2])) / 6.;
    }
    std::vector<std::size_t> dropped;
    for(std::size_t c = 0; c < count; ++c)
    {
      const Bbox_3& b = boxes[c];
      const double across = Mesh_contraction_internal::box_diagonal({b.xmin(), b.ymin(), b.zmin()}, {b.xmax(), b.ymax(), b.zmax()});
      if(across < result.alpha)
        ++result.dropped_components, dropped.push_back(c);
      else if(volume[c] < 0.)
        ++result.dropped_cavities, dropped.push_back(c);
    }
    if(dropped.size() == count) // nothing would be left: keep what the wrap gave
      dropped.clear(), result.dropped_components = result.dropped_cavities = 0;
    if(!dropped.empty())
      PMP::remove_connected_components(wrap, dropped, component);
    wrap.remove_property_map(component);
    wrap.collect_garbage();
  }
  if(wrap.is_empty() || !is_closed(wrap) || !is_triangle_mesh(wrap))
    throw Error(Error::EMPTY_MESH, name + ": the alpha wrap gave no closed surface");

  // === Every input vertex to one wrap vertex.
  result.largest_mapping_distance = Mesh_contraction_internal::remap_report(points, polygons.size(), wrap, report);
  tm = wrap;
  result.vertices = tm.number_of_vertices();
  result.faces = tm.number_of_faces();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream notice;
  notice.precision(3);
  notice << "wrapped (" << result.reason << "): alpha " << result.alpha << ", offset " << result.offset << ", "
         << result.vertices << " vertices";
  if(result.removed_outliers > 0)
    notice << ", " << result.removed_outliers << " outliers left out of the wrap";
  if(result.dropped_components > 0)
    notice << ", " << result.dropped_components << " parts smaller than alpha left out";
  if(result.dropped_cavities > 0)
    notice << ", " << result.dropped_cavities << " inner linings left out";
  notice << "; every input vertex mapped to the nearest wrap vertex";
  report.notices.push_back(notice.str());
  return result;
}

/// \ingroup PkgMeshContractionSkeletonizationRef
///
/// The skeleton node of every input vertex, in the input's order: the node whose region holds the
/// mesh vertex that `report.input_to_mesh` gives it, or, for a vertex that has none (no face uses
/// it), the node nearest to its position. So every input vertex is in exactly one node.
/// \param skeleton a skeleton of the mesh that `make_skeletonizable_mesh()` or
///        `repair_triangle_mesh()` returned with `report`, whose nodes have `vertices` and `point`
/// \param report the vertex maps of that call
/// \param points the input's vertices
template <class Skeleton, class Point>
std::vector<std::size_t> nodes_of_input_vertices(const Skeleton& skeleton, const Triangle_mesh_repair_report& report,
                                                 const std::vector<Point>& points)
{
  const std::size_t npos = Triangle_mesh_repair_report::npos;
  const std::size_t number_of_nodes = boost::num_vertices(skeleton);
  std::vector<std::size_t> node_of_mesh(report.mesh_to_input.size(), npos);
  for(std::size_t k = 0; k < number_of_nodes; ++k)
    for(const auto v : skeleton[k].vertices)
    {
      const std::size_t m = static_cast<std::size_t>(v);
      if(m >= node_of_mesh.size())
        node_of_mesh.resize(m + 1, npos);
      node_of_mesh[m] = k;
    }
  std::vector<std::size_t> node_of_input(points.size(), npos);
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const std::size_t m = i < report.input_to_mesh.size() ? report.input_to_mesh[i] : npos;
    if(m != npos && m < node_of_mesh.size())
      node_of_input[i] = node_of_mesh[m];
    if(node_of_input[i] != npos)
      continue;
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < number_of_nodes; ++k)
    {
      const double d = CGAL::to_double(squared_distance(points[i], skeleton[k].point));
      if(d < best)
        best = d, node_of_input[i] = k;
    }
  }
  return node_of_input;
}

} // namespace CGAL

#endif // CGAL_MESH_CONTRACTION_SKELETONIZATION_MAKE_SKELETONIZABLE_MESH_H
